#include "core/GaitScores.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Translate.h"

namespace kinema::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Score points 0, 2, ..., 100 % are every second point of the 101-point curves.
constexpr std::size_t kScoreStride = (kCyclePoints - 1) / (kScorePoints - 1);
static_assert((kScorePoints - 1) * kScoreStride == kCyclePoints - 1, "51 points must fall on the 101");

CycleCurve meanCurve(const std::vector<CycleCurve>& curves) {
    CycleCurve m{};
    for (std::size_t p = 0; p < m.size(); ++p) {
        double sum = 0.0;
        for (const CycleCurve& c : curves) sum += c[p];
        m[p] = sum / static_cast<double>(curves.size());
    }
    return m;
}

std::array<double, 9> nanScores() {
    std::array<double, 9> a{};
    a.fill(kNaN);
    return a;
}

}  // namespace

double rootMeanSquare(const double* values, std::size_t count) {
    if (count == 0) return kNaN;
    double ss = 0.0;
    for (std::size_t i = 0; i < count; ++i) ss += values[i] * values[i];  // NaN propagates
    return std::sqrt(ss / static_cast<double>(count));
}

double gaitVariableScore(const CycleCurve& curve, const CycleCurve& mean) {
    double ss = 0.0;
    for (std::size_t p = 0; p < curve.size(); p += kScoreStride) {
        const double d = curve[p] - mean[p];
        ss += d * d;
    }
    return std::sqrt(ss / static_cast<double>(kScorePoints));
}

GaitScores computeGaitScores(
    const std::array<std::array<std::vector<CycleCurve>, kGaitVariableCount>, 2>& cycles,
    const GaitBand& band) {
    GaitScores out;
    out.bandId = band.id;
    out.points = kScorePoints;
    std::array<const GaitBandCurve*, 9> means{};
    for (std::size_t i = 0; i < kGpsVariables.size(); ++i) {
        means[i] = band.curve(kGpsVariables[i]);
        if (!means[i]) {
            out.refused = core::format(
                core::translate("kinema::core::GaitScores",
                                "the band '%1' has no %2 curve: the Gait Profile Score needs all nine of its "
                                "variables (pelvis tilt, obliquity and rotation, hip flexion, adduction and "
                                "rotation, knee flexion, ankle dorsiflexion, foot progression)"),
                {band.name.empty() ? band.id : band.name, std::string(toString(kGpsVariables[i]))});
            return out;
        }
    }
    std::vector<double> all;
    int sidesScored = 0;
    for (Side side : kBothSides) {
        const auto& perVariable = cycles[static_cast<std::size_t>(side)];
        SideScores& s = out.sides[static_cast<std::size_t>(side)];
        s.meanGvs = nanScores();
        s.meanGps = kNaN;
        std::size_t count = 0;
        for (GaitVariable v : kGpsVariables)
            count = std::max(count, perVariable[static_cast<std::size_t>(v)].size());
        if (count == 0) {
            out.notes.push_back(
                side == Side::Left
                    ? core::translate("kinema::core::GaitScores",
                                      "no left cycles: the left side's scores are not computed")
                    : core::translate("kinema::core::GaitScores",
                                      "no right cycles: the right side's scores are not computed"));
            continue;
        }
        s.cycleGvs.assign(count, nanScores());
        for (std::size_t i = 0; i < kGpsVariables.size(); ++i) {
            const std::vector<CycleCurve>& curves = perVariable[static_cast<std::size_t>(kGpsVariables[i])];
            if (curves.size() < count)
                out.notes.push_back(core::format(
                    core::translate("kinema::core::GaitScores", "%1 %2: %3 of %4 cycles have a curve"),
                    {std::string(toString(side)), std::string(toString(kGpsVariables[i])),
                     std::to_string(curves.size()), std::to_string(count)}));
            for (std::size_t k = 0; k < curves.size(); ++k)
                s.cycleGvs[k][i] = gaitVariableScore(curves[k], means[i]->mean);
            if (curves.size() == count) s.meanGvs[i] = gaitVariableScore(meanCurve(curves), means[i]->mean);
        }
        s.cycleGps.resize(count);
        for (std::size_t k = 0; k < count; ++k) s.cycleGps[k] = rootMeanSquare(s.cycleGvs[k].data(), 9);
        s.meanGps = rootMeanSquare(s.meanGvs.data(), 9);
        all.insert(all.end(), s.meanGvs.begin(), s.meanGvs.end());
        ++sidesScored;
    }
    out.overallGps = rootMeanSquare(all.data(), all.size());
    if (sidesScored == 1)
        out.notes.push_back(
            core::translate("kinema::core::GaitScores",
                            "the overall GPS is that of one side only (the RMS of its nine GVS)"));
    return out;
}

std::vector<MapEntry> movementAnalysisProfile(const GaitScores& scores) {
    std::vector<MapEntry> out;
    if (scores.refused) return out;
    for (std::size_t i = 0; i < kGpsVariables.size(); ++i)
        out.push_back({kGpsVariables[i], scores.sides[0].meanGvs[i], scores.sides[1].meanGvs[i]});
    return out;
}

}  // namespace kinema::core
