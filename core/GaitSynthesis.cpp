#include "core/GaitSynthesis.h"

#include <algorithm>
#include <cmath>

#include "core/CurveBake.h"
#include "core/DefaultSkeleton.h"
#include "core/Error.h"
#include "core/SegmentFrames.h"
#include "core/Translate.h"

namespace kinema::core {
namespace {

double cyclePercentAt(double seconds, const BakeOptions& o) {
    return o.startPercent + 100.0 * seconds / o.cycleSeconds;
}

}  // namespace

SynthesizedGait synthesizeGait(const CurveSet& set, int cycles, double frameRate, double cycleSeconds) {
    if (set.timeBase() != TimeBase::GaitCyclePercent)
        throw Error(
            core::translate("kinema::core::GaitSynthesis",
                            "a demo gait must be a gait-cycle curve set (timeBase gaitCyclePercent)"));
    SynthesizedGait gait;
    gait.skeleton = makeDefaultSkeleton();
    const SegmentCalibration cal = calibrateSegments(gait.skeleton, findJointRoles(gait.skeleton));
    BakeOptions options;
    options.cycles = cycles;
    options.frameRate = frameRate;
    options.cycleSeconds = cycleSeconds;
    // The base: the rest pose with the pelvis tilted forward (anterior tilt, as in standing and walking) and
    // the lumbar spine extended by as much, so the trunk stays upright. Hip angles are measured from the
    // pelvis, so without this tilt the thighs would swing too far forward and the pelvis bob too much.
    const Skeleton& s = gait.skeleton;
    if (!(frameRate > 0.0) || cycles < 1)
        throw Error(core::translate("kinema::core::GaitSynthesis",
                                    "a demo needs at least one cycle and a positive frame rate"));
    const std::size_t frames =
        static_cast<std::size_t>(std::lround(cycles * options.cycleSeconds * frameRate));
    Motion base(std::max<std::size_t>(frames, 1), static_cast<std::size_t>(s.channelCount()),
                1.0 / frameRate);
    std::vector<double> row = restPoseRow(s);
    auto setX = [&](const char* joint, double deg) {
        const int j = s.find(joint);
        if (j < 0) return;
        for (int k = 0; k < s.joint(j).rotationCount; ++k)
            if (s.joint(j).rotationAxes[static_cast<std::size_t>(k)] == Axis::X)
                row[static_cast<std::size_t>(s.joint(j).rotationColumn[static_cast<std::size_t>(k)])] = deg;
    };
    setX("Hips", kPelvicTiltDeg);
    setX("Spine", -kPelvicTiltDeg);
    for (std::size_t f = 0; f < base.frameCount(); ++f) std::copy(row.begin(), row.end(), base.frame(f));
    gait.motion = bakeCurveSet(s, cal, set, options, &base);
    // Feet touch the floor in their stance phase only: left 0-60 %, right 50-110 % of the cycle.
    WalkingRootOptions walk;
    const double frameTime = gait.motion.frameTimeSeconds();
    walk.contact = [&](std::size_t f) {
        const double p = std::fmod(cyclePercentAt(static_cast<double>(f) * frameTime, options), 100.0);
        return std::array<bool, 2>{p < kStancePercent, std::fmod(p + 50.0, 100.0) < kStancePercent};
    };
    applyWalkingRoot(gait.skeleton, cal, gait.motion, walk);
    return gait;
}

std::vector<GaitEvent> synthesizedGaitEvents(std::size_t frames, double frameRate, double cycleSeconds) {
    std::vector<GaitEvent> events;
    if (!(frameRate > 0.0) || !(cycleSeconds > 0.0) || frames == 0) return events;
    const double cycleFrames = cycleSeconds * frameRate;
    const double last = static_cast<double>(frames - 1);
    for (int k = -1; static_cast<double>(k) * cycleFrames <= last; ++k)
        for (auto [side, offset] : {std::pair{Side::Left, 0.0}, std::pair{Side::Right, 50.0}})
            for (auto [kind, at] : {std::pair{GaitEventKind::FootStrike, 0.0}, std::pair{GaitEventKind::FootOff, kStancePercent}}) {
                const double frame = (static_cast<double>(k) + (offset + at) / 100.0) * cycleFrames;
                if (frame >= 0.0 && frame <= last) events.push_back({side, kind, frame, 1.0, false});
            }
    std::sort(events.begin(), events.end(), [](const GaitEvent& a, const GaitEvent& b) { return a.frame < b.frame; });
    return events;
}

}  // namespace kinema::core
