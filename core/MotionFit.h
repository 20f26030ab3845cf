#pragma once
// Fitting a capture's clinical joint angles with few-key curves (motion -> curves, docs/curves.md "Fitting
// real captures"): each chosen DOF over a frame range (clip, seconds) or over one gait cycle normalised to
// 0-100 %, within a tolerance, keys at the extrema so peak values are exact.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "core/ClinicalAngles.h"
#include "core/CurveSet.h"

namespace kinema::core {

/// How a capture is fitted.
struct MotionFitOptions {
    double toleranceDeg = 0.5;  ///< maximum |curve - angle| at every fitted frame, degrees
    /// Columns (angleColumn) to fit; empty: every available column. Unavailable ones are skipped.
    std::vector<int> columns;
    std::size_t firstFrame = 0;                                       ///< first frame fitted
    std::size_t lastFrame = std::numeric_limits<std::size_t>::max();  ///< one past the last (clamped)
    /// true: [firstFrame, lastFrame) is one gait cycle (heel strike to the next heel strike of the left
    /// side) and times are normalised to 0-100 % (periodic curves); false: clip, times in seconds from
    /// frame 0 of the motion (so baking back onto the motion lands on the same frames).
    bool gaitCycle = false;
    std::vector<double> eventTimes;  ///< extra keys kept (gait events), % or s
    bool keysAtExtrema = true;       ///< keys at the turning points (exact peaks)
    std::string sourceFile;          ///< recorded in each curve's origin
};

/// Fits each chosen column of `series` and returns a set with one "left"/"right" entry per column (origin
/// fitted, fit statistics). Throws kinema::Error when the frame range holds fewer than 2 frames (3 for a
/// gait cycle), the tolerance is not positive, or a column index is out of range.
CurveSet fitClinicalAngles(const ClinicalAngleSeries& series, const MotionFitOptions& options = {});

}  // namespace kinema::core
