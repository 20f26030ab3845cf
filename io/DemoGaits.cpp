#include "io/DemoGaits.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "core/Error.h"
#include "core/GaitSynthesis.h"
#include "core/Translate.h"
#include "io/CurveSetFile.h"
#include "io/ResourcePaths.h"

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
        throw IoError(core::format(
            core::translate("kinema::io::DemoGaits",
                            "the built-in demo gaits are missing: no .cset file in %1 (reinstall Kinema's "
                            "resources/demos, or point KINEMA_DEMOS_DIR at them)"),
            {dir.string()}));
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

}  // namespace

std::filesystem::path builtInDemoDir() {
    return resourceSubdir("demos", "KINEMA_DEMOS_DIR");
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
        throw Error(core::format(
            core::translate("kinema::io::DemoGaits",
                            "unknown demo gait \"%1\" (known: %2; kinema demo --list describes them)"),
            {name, known}));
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
    core::SynthesizedGait gait =
        core::synthesizeGait(set, cycles, frameRate, cycleSecondsOf(set).value_or(kDefaultCycleSeconds));
    BvhDocument doc;
    doc.skeleton = std::move(gait.skeleton);
    doc.motion = std::move(gait.motion);
    doc.declaredFrames = doc.motion.frameCount();
    return doc;
}

BvhDocument bakeDemoGait(const std::string& name, int cycles, double frameRate) {
    return bakeGaitOnDefaultSkeleton(loadDemoCurveSet(name), cycles, frameRate);
}

}  // namespace kinema::io
