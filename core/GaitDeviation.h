#pragma once
// Clinical angles judged against a normative gait band instead of a range-of-motion norm set
// (docs/gait-bands.md, "Judging a walk against a band"): each frame inside a gait cycle of its side is
// compared with the band's mean +- k SD at that frame's percent of the cycle, in Kinema's signs; frames
// outside every cycle are not judged. The result fills the same DeviationReport as the ROM analysis, so the
// deviation table, the chart and the 3D colours show it as they show a norm set's.

#include <cstddef>
#include <optional>
#include <vector>

#include "core/ClinicalAngles.h"
#include "core/DeviationAnalysis.h"
#include "core/Gait.h"
#include "core/GaitBand.h"

namespace kinema::core {

/// Deviations count only when they last: a DOF is Outside when it is beyond the band by more than the
/// borderline margin in at least this percent of its judged frames (about the length of loading response),
/// Borderline when it is outside the band (by any amount) in at least this percent, or beyond the margin in
/// fewer frames, else Within (a 2-SD band leaves about 5 % of a typical walk outside by chance).
inline constexpr double kBandMinOutsidePct = 10.0;

/// The band's limits of a clinical DOF at `percent` of the cycle, in Kinema's signs (mean -+ sdMultiple SD,
/// converted by gaitVariableOfDof: hip and knee abduction are minus the band's adduction); nullopt when the
/// DOF has no band variable or the band lacks its curve. Both bounds are set.
std::optional<NormLimit> bandLimitsAt(const GaitBand& band, ClinicalJoint joint, int slot, double percent,
                                      double sdMultiple = 2.0);

/// The widest limits of the DOF over the whole cycle (the lowest lower and the highest upper bound), as
/// the report's `normal` and `effective`; nullopt as bandLimitsAt.
std::optional<NormLimit> bandWidestLimits(const GaitBand& band, ClinicalJoint joint, int slot,
                                          double sdMultiple = 2.0);

/// The cycle of `side` that contains `frame` (start <= frame < end; the first when cycles overlap), or
/// null.
const GaitCycle* cycleContaining(const std::vector<GaitCycle>& cycles, Side side, double frame);

/// Percent of its side's cycle at `frame`, nullopt when no cycle of that side contains it.
std::optional<double> cyclePercentAt(const std::vector<GaitCycle>& cycles, Side side, double frame);

/// The state of a DOF's value at one frame against the band (for the 3D figure's colours and the chart):
/// NotAnalysed when the DOF has no band curve, the value is NaN or the frame lies in no cycle of the DOF's
/// side; else Within, Borderline (beyond by at most `borderlineMarginDeg`) or Outside.
RangeState bandDofState(const GaitBand& band, const std::vector<GaitCycle>& cycles, const DofId& dof,
                        std::size_t frame, double valueDeg, double borderlineMarginDeg,
                        double sdMultiple = 2.0);

/// The deviation report of `series` against `band` over options' frame range: one row per available DOF
/// with a band variable (hip flexion, abduction and rotation, knee flexion, abduction and rotation, ankle
/// dorsiflexion), judged only at the frames inside a cycle of its side (DeviationRow::frameCount counts
/// them; min, max and range are over them). `normal` and `effective` hold the band's widest limits
/// (bandWidestLimits); per-frame limits come from bandLimitsAt. An exceedance is the distance beyond the
/// limits at that frame's percent; episodes are runs of consecutive judged frames outside. Severity:
/// kBandMinOutsidePct. Other available DOFs, and those of a side without cycles, are in `unassessed`;
/// zeroToleranceDeg is 0. Throws kinema::Error when the frame range is empty.
DeviationReport analyzeDeviationsAgainstBand(const ClinicalAngleSeries& series,
                                             const std::vector<GaitCycle>& cycles, const GaitBand& band,
                                             const DeviationOptions& options, double sdMultiple = 2.0);

}  // namespace kinema::core
