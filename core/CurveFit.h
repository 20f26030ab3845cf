#pragma once
// Fitting a curve to sampled joint angles (BVH → curves): keys at the start, at the data's turning points
// and at given events; least squares for key values and slopes; keys added at the worst sample until
// the tolerance is met, then removed cheapest first while it still is.

#include <cstddef>
#include <vector>

#include "core/Curve.h"

namespace kinema::core {

/// How a fit is run.
struct FitOptions {
    double toleranceDeg = 0.5;          ///< maximum allowed |curve − sample| in degrees
    std::vector<double> eventTimes;     ///< extra keys that are kept (gait events), % or s
    bool keysAtExtrema = true;          ///< put keys at turning points (value = sample, Auto-Clamped slope 0)
    double extremaThresholdDeg = -1.0;  ///< a turning point must reverse by this much; < 0: toleranceDeg
    bool removeKeys = true;             ///< try removing keys after the tolerance is met
    std::size_t maxKeys = 200;          ///< never more keys than this
};

/// How well a curve matches samples.
struct FitStatistics {
    double rmsDeg = 0.0;          ///< root mean square of curve − sample
    double maxErrorDeg = 0.0;     ///< largest |curve − sample|
    double maxErrorTime = 0.0;    ///< where it occurs (% or s)
    std::size_t keyCount = 0;     ///< keys of the curve
    std::size_t sampleCount = 0;  ///< samples compared
};

/// A fitted curve and its statistics.
struct FitResult {
    Curve curve;
    FitStatistics statistics;
};

/// Fits a Hermite-mode curve to samples (times in % of the gait cycle for GaitCyclePercent, wrapped into
/// [0, 100]; seconds for ClipSeconds; values in degrees). Samples need not be sorted. Extremum keys are
/// Auto-Clamped (Flat where the neighbouring keys would not give slope 0), the others Aligned.
/// Throws kinema::Error for fewer than 2 samples, mismatched sizes or non-finite data.
FitResult fitCurve(const std::vector<double>& times, const std::vector<double>& valuesDeg, TimeBase timeBase,
                   const FitOptions& options = {});

/// Compares a curve with samples (sizes must match).
FitStatistics measureFit(const Curve& curve, const std::vector<double>& times,
                         const std::vector<double>& valuesDeg);

/// Indices of turning points of a series: local extrema that reverse by at least thresholdDeg on both
/// sides (a zig-zag filter, so noise smaller than the threshold adds none). Periodic series wrap;
/// in a clip the first and last samples are never reported. Sorted by index.
std::vector<std::size_t> turningPoints(const std::vector<double>& valuesDeg, double thresholdDeg,
                                       bool periodic);

}  // namespace kinema::core
