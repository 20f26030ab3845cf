#pragma once
// Gait cycles from events, every variable normalised to 0-100 % of the cycle, mean and SD per side, and
// the spatio-temporal parameters in SI units (docs/gait.md).

#include <cstddef>
#include <string>
#include <vector>

#include "core/ForwardKinematics.h"
#include "core/Gait.h"
#include "core/SegmentFrames.h"
#include "core/Skeleton.h"

namespace kinema::core {

/// The cycles of both sides (sorted by start) from `events` (sorted): a cycle runs from a foot strike to
/// the next foot strike of the same foot with exactly one foot off of that foot between; cycles that
/// overlap an excluded span are dropped. The other foot's events inside the cycle are attached.
std::vector<GaitCycle> cyclesFromEvents(const std::vector<GaitEvent>& events,
                                        const std::vector<GaitSpan>& excluded);

/// One cycle of a series sampled at every frame (value of frame f at values[f * stride]), linearly
/// interpolated at 0, 1, ..., 100 % of the cycle. NaN where the series is NaN.
CycleCurve normaliseCycle(const double* values, std::size_t stride, std::size_t frameCount, const GaitCycle& cycle);

/// Mean and sample SD at every point of a set of normalised cycles (SD 0 for a single cycle).
struct CycleStatistics {
    CycleCurve mean{}, sd{};
    std::size_t count = 0;
};
CycleStatistics cycleStatistics(const std::vector<CycleCurve>& cycles);

/// A spatio-temporal parameter, per side and for both together.
struct GaitParameter {
    std::string id;     ///< "cadence", "stride_time", "step_time", "stride_length", "step_length",
                        ///< "walking_speed", "stance", "swing", "single_support", "double_support",
                        ///< "step_width", "foot_off"
    std::string label;  ///< "Cadence"
    std::string unit;   ///< "steps/min", "s", "m", "m/s", "%"
    double left = 0.0, right = 0.0, both = 0.0;  ///< NaN where it cannot be computed
    /// Left/right symmetry index, percent: 100 * (left - right) / (0.5 * (left + right)); NaN without both.
    double symmetryIndexPct() const;
};

/// The parameters of the cycles (means over cycles). Lengths in metres (file units * metresPerUnit), along
/// the walking direction; step width across it; `vertical` is the world up of the file.
std::vector<GaitParameter> spatioTemporalParameters(const Skeleton& skeleton, const PoseCache& poses,
                                                    const SegmentCalibration& calibration,
                                                    const std::vector<GaitCycle>& cycles,
                                                    double frameTimeSeconds, double metresPerUnit);

}  // namespace kinema::core
