#include "io/DemoGaits.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "core/CurveBake.h"
#include "core/DefaultSkeleton.h"
#include "core/Error.h"
#include "core/SegmentFrames.h"
#include "io/CurveSetFile.h"

namespace kinema::io {
namespace {

std::vector<std::string> demoNames() {
    const std::filesystem::path dir = builtInDemoDir();
    std::error_code ec;
    std::vector<std::string> names;
    if (std::filesystem::is_directory(dir, ec))
        for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
            if (entry.path().extension() == ".cset") names.push_back(entry.path().stem().string());
    if (names.empty())
        throw IoError("the built-in demo gaits are missing: no .cset file in " + dir.string() +
                      " (reinstall Kinema's resources/demos, or point KINEMA_DEMOS_DIR at them)");
    std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
        if ((a == "normal") != (b == "normal")) return a == "normal";
        return a < b;
    });
    return names;
}

std::string memberString(const core::CurveSet& set, const char* name) {
    if (set.extraJson().empty()) return {};
    const nlohmann::json extra = nlohmann::json::parse(set.extraJson(), nullptr, false);
    if (extra.is_object() && extra.contains(name) && extra[name].is_string())
        return extra[name].get<std::string>();
    return {};
}

/// Stance lasts 0-60 % of the cycle (toe off at 60 %).
constexpr double kStancePercent = 60.0;
/// Anterior pelvic tilt of the demos, degrees (about 10 in adults).
constexpr double kPelvicTiltDeg = 10.0;

double cyclePercentAt(double seconds, const core::BakeOptions& o) {
    return o.startPercent + 100.0 * seconds / o.cycleSeconds;
}

}  // namespace

std::filesystem::path builtInDemoDir() {
    if (const char* env = std::getenv("KINEMA_DEMOS_DIR"); env && *env) return env;
    return std::filesystem::path(KINEMA_RESOURCE_DIR) / "demos";
}

std::vector<DemoGaitInfo> demoGaits() {
    std::vector<DemoGaitInfo> out;
    for (const std::string& name : demoNames()) {
        const core::CurveSet set = readCurveSet(builtInDemoDir() / (name + ".cset"));
        std::string title = memberString(set, "title");
        out.push_back({name, title.empty() ? name : title, set.description()});
    }
    return out;
}

core::CurveSet loadDemoCurveSet(const std::string& name) {
    const std::vector<std::string> names = demoNames();
    if (std::find(names.begin(), names.end(), name) == names.end()) {
        std::string known;
        for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
        throw Error("unknown demo gait \"" + name + "\" (known: " + known +
                    "; kinema demo --list describes them)");
    }
    return readCurveSet(builtInDemoDir() / (name + ".cset"));
}

std::optional<double> cycleSecondsOf(const core::CurveSet& set) {
    if (set.extraJson().empty()) return std::nullopt;
    const nlohmann::json extra = nlohmann::json::parse(set.extraJson(), nullptr, false);
    if (!extra.is_object() || !extra.contains("cycleSeconds") || !extra["cycleSeconds"].is_number())
        return std::nullopt;
    const double s = extra["cycleSeconds"].get<double>();
    if (!(std::isfinite(s) && s > 0.0)) return std::nullopt;
    return s;
}

BvhDocument bakeGaitOnDefaultSkeleton(const core::CurveSet& set, int cycles, double frameRate) {
    if (set.timeBase() != core::TimeBase::GaitCyclePercent)
        throw Error("a demo gait must be a gait-cycle curve set (timeBase gaitCyclePercent)");
    BvhDocument doc;
    doc.skeleton = core::makeDefaultSkeleton();
    const core::SegmentCalibration cal =
        core::calibrateSegments(doc.skeleton, core::findJointRoles(doc.skeleton));
    core::BakeOptions options;
    options.cycles = cycles;
    options.frameRate = frameRate;
    options.cycleSeconds = cycleSecondsOf(set).value_or(kDefaultCycleSeconds);
    // The base: the rest pose with the pelvis tilted forward (anterior tilt, as in standing and walking) and
    // the lumbar spine extended by as much, so the trunk stays upright. Hip angles are measured from the
    // pelvis, so without this tilt the thighs would swing too far forward and the pelvis bob too much.
    const core::Skeleton& s = doc.skeleton;
    if (!(frameRate > 0.0) || cycles < 1)
        throw Error("a demo needs at least one cycle and a positive frame rate");
    const std::size_t frames =
        static_cast<std::size_t>(std::lround(cycles * options.cycleSeconds * frameRate));
    core::Motion base(std::max<std::size_t>(frames, 1), static_cast<std::size_t>(s.channelCount()),
                      1.0 / frameRate);
    std::vector<double> row = core::restPoseRow(s);
    auto setX = [&](const char* joint, double deg) {
        const int j = s.find(joint);
        if (j < 0) return;
        for (int k = 0; k < s.joint(j).rotationCount; ++k)
            if (s.joint(j).rotationAxes[static_cast<std::size_t>(k)] == core::Axis::X)
                row[static_cast<std::size_t>(s.joint(j).rotationColumn[static_cast<std::size_t>(k)])] = deg;
    };
    setX("Hips", kPelvicTiltDeg);
    setX("Spine", -kPelvicTiltDeg);
    for (std::size_t f = 0; f < base.frameCount(); ++f) std::copy(row.begin(), row.end(), base.frame(f));
    doc.motion = core::bakeCurveSet(s, cal, set, options, &base);
    // Feet touch the floor in their stance phase only: left 0-60 %, right 50-110 % of the cycle.
    core::WalkingRootOptions walk;
    const double frameTime = doc.motion.frameTimeSeconds();
    walk.contact = [&](std::size_t f) {
        const double p = std::fmod(cyclePercentAt(static_cast<double>(f) * frameTime, options), 100.0);
        return std::array<bool, 2>{p < kStancePercent, std::fmod(p + 50.0, 100.0) < kStancePercent};
    };
    core::applyWalkingRoot(doc.skeleton, cal, doc.motion, walk);
    doc.declaredFrames = doc.motion.frameCount();
    return doc;
}

BvhDocument bakeDemoGait(const std::string& name, int cycles, double frameRate) {
    return bakeGaitOnDefaultSkeleton(loadDemoCurveSet(name), cycles, frameRate);
}

}  // namespace kinema::io
