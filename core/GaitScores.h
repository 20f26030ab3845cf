#pragma once
// Gait Variable Scores, the Gait Profile Score and the Movement Analysis Profile (Baker et al. 2009):
// the RMS difference from the band's mean over the cycle at 51 points (every 2 %, as Baker; stated as
// `points`), per cycle and for the side's mean curve (docs/gait.md).

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/Gait.h"
#include "core/GaitBand.h"

namespace kinema::core {

/// Minimal clinically important difference of the GPS (Baker et al. 2010), degrees.
inline constexpr double kGpsMcidDeg = 1.6;
/// Points over the cycle at which the scores are taken: 0, 2, ..., 100 %.
inline constexpr int kScorePoints = 51;

/// The RMS difference between `curve` and `mean` at kScorePoints points (NaN when either has a NaN there).
double gaitVariableScore(const CycleCurve& curve, const CycleCurve& mean);

/// Scores of one side's cycles for the nine GPS variables.
struct SideScores {
    /// GVS per GPS variable (kGpsVariables order) of the side's mean curve, and per cycle.
    std::array<double, 9> meanGvs{};
    std::vector<std::array<double, 9>> cycleGvs;
    double meanGps = 0.0;          ///< RMS of meanGvs
    std::vector<double> cycleGps;  ///< RMS of each cycle's GVS
};

/// The scores of both sides and overall (RMS of the 18 GVS), or why they were refused.
struct GaitScores {
    std::array<SideScores, 2> sides{};  ///< left, right
    double overallGps = 0.0;
    int points = kScorePoints;
    std::string bandId;
    /// Set when the scores were refused (the band lacks a GPS variable: named here); then nothing else is.
    std::optional<std::string> refused;
    /// Sentences for the user: a side without cycles (its scores NaN), cycles without a variable's curve,
    /// an overall GPS from one side only.
    std::vector<std::string> notes;
};

/// One bar group of the Movement Analysis Profile (Baker 2009): a GPS variable's GVS of the side's mean
/// curve, left and right (NaN where a side has no score).
struct MapEntry {
    GaitVariable variable = GaitVariable::PelvisTilt;
    double left = 0.0, right = 0.0;
};
/// The Movement Analysis Profile of `scores`: the nine GPS variables in kGpsVariables order (the GPS
/// itself is meanGps / overallGps). Empty when the scores were refused.
std::vector<MapEntry> movementAnalysisProfile(const GaitScores& scores);

/// Root mean square of `count` values; NaN when one of them is NaN or count is 0.
double rootMeanSquare(const double* values, std::size_t count);

/// Scores of the cycles (per side: per GaitVariable, the cycles' normalised curves) against `band`.
/// Each cycle's curve of a GPS variable (cycles[side][variable][k] is cycle k) and the side's mean curve
/// (the pointwise mean of its cycles) are scored against the band's mean. Refuses (GaitScores::refused,
/// naming the variable) when the band lacks one of the nine GPS variables. A side without cycles keeps NaN
/// scores and a note; the overall GPS is then the RMS of the other side's nine GVS (noted). A side's GPS
/// is NaN when one of its GVS is (e.g. a variable missing for want of a foot).
GaitScores computeGaitScores(
    const std::array<std::array<std::vector<CycleCurve>, kGaitVariableCount>, 2>& cycles,
    const GaitBand& band);

}  // namespace kinema::core
