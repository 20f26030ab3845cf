#pragma once
// Deviation analysis: clinical angles over a frame range against a norm set, per joint x side x DOF.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "core/ClinicalAngles.h"
#include "core/NormSet.h"

namespace kinema::core {

/// Within the normal range; outside by at most the borderline margin; outside by more.
enum class Severity : std::uint8_t { Within = 0, Borderline = 1, Outside = 2 };
/// "within", "borderline", "outside".
std::string_view toString(Severity severity);

/// A value (a DOF's at a frame, a joint's worst DOF, a table cell) against the norm set: a Severity, or
/// not analysed. The one vocabulary of the table, the 3D figure's colours, the chart and the reports.
enum class RangeState : std::uint8_t {
    NotAnalysed,  ///< no bound for the DOF, NaN, or the joint carries no clinical angle
    Within,       ///< inside the normal range
    Borderline,   ///< outside by at most the norm set's borderline margin
    Outside,      ///< outside by more
};
/// The state of a judged value.
constexpr RangeState toRangeState(Severity severity) {
    switch (severity) {
        case Severity::Within: return RangeState::Within;
        case Severity::Borderline: return RangeState::Borderline;
        case Severity::Outside: return RangeState::Outside;
    }
    return RangeState::NotAnalysed;
}

/// Options of analyzeDeviations.
struct DeviationOptions {
    std::size_t firstFrame = 0;                                       ///< first frame analysed
    std::size_t lastFrame = std::numeric_limits<std::size_t>::max();  ///< one past the last (clamped)
    /// A DOF whose worst exceedance is > 0 and <= this (degrees) is Borderline, above it Outside.
    double borderlineMarginDeg = 5.0;
};

/// A run of consecutive frames outside the normal range.
struct DeviationEpisode {
    std::size_t startFrame = 0;      ///< first frame outside
    std::size_t endFrame = 0;        ///< last frame outside (inclusive)
    std::size_t peakFrame = 0;       ///< frame of the largest exceedance in the run
    double peakValueDeg = 0.0;       ///< the angle there
    double peakExceedanceDeg = 0.0;  ///< how far beyond the limit, degrees (> 0)
};

/// Result for one joint x side x DOF.
struct DeviationRow {
    DofId dof;
    std::size_t frameCount = 0;  ///< frames analysed
    double minDeg = 0.0, maxDeg = 0.0, rangeDeg = 0.0;
    std::size_t minFrame = 0, maxFrame = 0;
    NormLimit normal;     ///< the norm set's bounds as given
    NormLimit effective;  ///< the bounds used (tolerance applied to a (0, 0) entry)
    std::size_t framesOutside = 0;
    double framesOutsidePct = 0.0;    ///< 100 * framesOutside / frameCount
    double worstExceedanceDeg = 0.0;  ///< 0 when always within
    std::size_t worstFrame = 0;
    double worstTimeSeconds = 0.0;
    std::vector<DeviationEpisode> episodes;
    Severity severity = Severity::Within;
};

/// The worst DOF of one joint-side.
struct JointSummary {
    ClinicalJoint joint = ClinicalJoint::Hip;
    Side side = Side::Left;
    int worstSlot = 0;
    Severity severity = Severity::Within;
    double worstExceedanceDeg = 0.0;
    double framesOutsidePct = 0.0;  ///< of the worst DOF
};

/// Left-right asymmetry of one DOF (left minus right).
struct Asymmetry {
    ClinicalJoint joint = ClinicalJoint::Hip;
    int slot = 0;
    double rangeLeftDeg = 0.0, rangeRightDeg = 0.0, rangeDiffDeg = 0.0;
    double peakLeftDeg = 0.0, peakRightDeg = 0.0, peakDiffDeg = 0.0;  ///< peak = observed maximum
};

/// The asymmetry of one DOF from its left and right rows (left minus right).
Asymmetry asymmetryOf(const DeviationRow& left, const DeviationRow& right);

/// Everything the analysis found.
struct DeviationReport {
    std::size_t firstFrame = 0, lastFrame = 0;  ///< analysed frames [first, last)
    double frameTimeSeconds = 0.0;
    double borderlineMarginDeg = 0.0;
    double zeroToleranceDeg = 0.0;
    std::vector<DeviationRow> rows;        ///< DOFs with a norm (at least one bound), joint-major
    std::vector<DeviationRow> unassessed;  ///< available DOFs the norm set has no bound for
    std::vector<JointSummary> summaries;   ///< one per available joint-side with a norm
    std::vector<Asymmetry> asymmetries;    ///< DOFs available on both sides
};

/// Compares `series` with `norms` over the frame range of `options`. Throws kinema::Error when the range
/// is empty.
DeviationReport analyzeDeviations(const ClinicalAngleSeries& series, const NormSet& norms,
                                  const DeviationOptions& options = {});

/// Number of leading frames that are a reference pose (e.g. a T-pose held before the capture): the frames
/// from 0 whose non-root joints' rotations stay within `toleranceDeg` of frame 0's, counted only when the
/// next frame then turns some joint by more than `jumpDeg` (a pose change no capture makes in one frame).
/// Rotations, not channel values, are compared: the count does not depend on the joints' rest
/// orientations. 0 when there is no such jump.
std::size_t countLeadingReferenceFrames(const Skeleton& skeleton, const Motion& motion,
                                        double toleranceDeg = 0.5, double jumpDeg = 15.0);

}  // namespace kinema::core
