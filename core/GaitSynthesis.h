#pragma once
// A walking figure from a gait-cycle curve set: the set baked onto Kinema's own default skeleton with an
// anteriorly tilted pelvis, walking forward with its stance feet on the floor (the demo gaits, and any
// edited gait set). No files: io/DemoGaits reads the sets and calls this.

#include <vector>

#include "core/CurveSet.h"
#include "core/Gait.h"
#include "core/Motion.h"
#include "core/Skeleton.h"

namespace kinema::core {

/// Stance lasts 0-60 % of the cycle (toe off at 60 %); the right side is half a cycle later.
inline constexpr double kStancePercent = 60.0;
/// Anterior pelvic tilt of the synthesized figure, degrees (about 10 in adults).
inline constexpr double kPelvicTiltDeg = 10.0;

/// Kinema's default skeleton and its motion.
struct SynthesizedGait {
    Skeleton skeleton;
    Motion motion;
};

/// `cycles` cycles of `set` (timeBase gaitCyclePercent) at `frameRate` frames per second, one cycle
/// lasting `cycleSeconds`, walking along the skeleton's forward direction (speed from the stance foot,
/// pelvis height from ground contact). Throws kinema::Error for a clip set, cycles < 1 or a non-positive
/// frame rate.
SynthesizedGait synthesizeGait(const CurveSet& set, int cycles, double frameRate, double cycleSeconds);

/// The gait events of a synthesized gait, by construction: the left foot strikes at 0 % of every cycle and
/// comes off at kStancePercent, the right half a cycle later, over `frames` frames at `frameRate` with
/// cycles of `cycleSeconds` (fractional frames; only those inside the motion). The figure's trailing toe
/// slides forward in double support (its pose comes from the curves, not from contact), so a detector
/// reading the feet finds its foot off a little earlier: these are the events the curve set means.
std::vector<GaitEvent> synthesizedGaitEvents(std::size_t frames, double frameRate, double cycleSeconds);

}  // namespace kinema::core
