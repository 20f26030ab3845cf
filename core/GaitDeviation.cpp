#include "core/GaitDeviation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Error.h"
#include "core/GaitKinematics.h"
#include "core/Translate.h"

namespace kinema::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The band curve of a DOF and the sign that turns it into Kinema's convention.
struct DofBand {
    const GaitBandCurve* curve = nullptr;
    double sign = 1.0;
};

std::optional<DofBand> dofBand(const GaitBand& band, ClinicalJoint joint, int slot) {
    double sign = 1.0;
    const auto v = gaitVariableOfDof(joint, slot, &sign);
    if (!v) return std::nullopt;
    const GaitBandCurve* c = band.curve(*v);
    if (!c) return std::nullopt;
    return DofBand{c, sign};
}

NormLimit limitsAt(const DofBand& b, double percent, double k) {
    const double mean = b.sign * cycleValueAt(b.curve->mean, percent);
    const double sd = cycleValueAt(b.curve->sd, percent);
    return NormLimit{mean - k * sd, mean + k * sd};
}

double exceedance(double v, const NormLimit& l) {
    if (v > *l.maxDeg) return v - *l.maxDeg;
    if (v < *l.minDeg) return *l.minDeg - v;
    return 0.0;
}

// Percent of its side's cycle at each frame of [first, last) (NaN outside every cycle of the side).
std::vector<double> percentsOfSide(const std::vector<GaitCycle>& cycles, Side side, std::size_t first,
                                   std::size_t last) {
    std::vector<GaitCycle> own;
    for (const GaitCycle& c : cycles)
        if (c.side == side && c.end > c.start) own.push_back(c);
    std::stable_sort(own.begin(), own.end(),
                     [](const GaitCycle& a, const GaitCycle& b) { return a.start < b.start; });
    std::vector<double> out(last - first, kNaN);
    std::size_t i = 0;
    for (std::size_t f = first; f < last; ++f) {
        const double x = static_cast<double>(f);
        while (i < own.size() && own[i].end <= x) ++i;
        if (i < own.size() && own[i].start <= x) out[f - first] = own[i].percentOf(x);
    }
    return out;
}

void finishSeverity(DeviationRow& row, std::size_t framesFar) {
    row.rangeDeg = row.maxDeg - row.minDeg;
    const double n = static_cast<double>(row.frameCount);
    row.framesOutsidePct = row.frameCount ? 100.0 * static_cast<double>(row.framesOutside) / n : 0.0;
    const double farPct = row.frameCount ? 100.0 * static_cast<double>(framesFar) / n : 0.0;
    if (farPct >= kBandMinOutsidePct)
        row.severity = Severity::Outside;
    else if (row.framesOutsidePct >= kBandMinOutsidePct || framesFar > 0)
        row.severity = Severity::Borderline;
    else
        row.severity = Severity::Within;
}

// Observed min and max (and, with a band, the exceedances) of one DOF over the judged frames.
DeviationRow judgeDof(const ClinicalAngleSeries& series, const DofId& dof, const std::optional<DofBand>& band,
                      const std::vector<double>& percents, std::size_t first, double k, double margin) {
    DeviationRow row;
    row.dof = dof;
    const int col = dof.column();
    bool inEpisode = false, any = false;
    std::size_t framesFar = 0;
    for (std::size_t i = 0; i < percents.size(); ++i) {
        const double p = percents[i];
        const std::size_t f = first + i;
        const double v = series.value(f, col);
        if (std::isnan(p) || std::isnan(v)) {
            inEpisode = false;
            continue;
        }
        ++row.frameCount;
        if (!any || v < row.minDeg) row.minDeg = v, row.minFrame = f;
        if (!any || v > row.maxDeg) row.maxDeg = v, row.maxFrame = f;
        any = true;
        if (!band) continue;
        const double e = exceedance(v, limitsAt(*band, p, k));
        if (e <= 0.0) {
            inEpisode = false;
            continue;
        }
        ++row.framesOutside;
        if (e > margin) ++framesFar;
        if (e > row.worstExceedanceDeg) row.worstExceedanceDeg = e, row.worstFrame = f;
        if (!inEpisode) row.episodes.push_back({f, f, f, v, e});
        inEpisode = true;
        DeviationEpisode& ep = row.episodes.back();
        ep.endFrame = f;
        if (e > ep.peakExceedanceDeg) ep.peakExceedanceDeg = e, ep.peakFrame = f, ep.peakValueDeg = v;
    }
    row.worstTimeSeconds = static_cast<double>(row.worstFrame) * series.frameTimeSeconds();
    finishSeverity(row, framesFar);
    return row;
}

}  // namespace

std::optional<NormLimit> bandLimitsAt(const GaitBand& band, ClinicalJoint joint, int slot, double percent,
                                      double sdMultiple) {
    const auto b = dofBand(band, joint, slot);
    if (!b) return std::nullopt;
    return limitsAt(*b, percent, sdMultiple);
}

std::optional<NormLimit> bandWidestLimits(const GaitBand& band, ClinicalJoint joint, int slot,
                                          double sdMultiple) {
    const auto b = dofBand(band, joint, slot);
    if (!b) return std::nullopt;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int p = 0; p < kCyclePoints; ++p) {
        const NormLimit l = limitsAt(*b, static_cast<double>(p), sdMultiple);
        lo = std::min(lo, *l.minDeg);
        hi = std::max(hi, *l.maxDeg);
    }
    return NormLimit{lo, hi};
}

const GaitCycle* cycleContaining(const std::vector<GaitCycle>& cycles, Side side, double frame) {
    for (const GaitCycle& c : cycles)
        if (c.side == side && c.start <= frame && frame < c.end) return &c;
    return nullptr;
}

std::optional<double> cyclePercentAt(const std::vector<GaitCycle>& cycles, Side side, double frame) {
    const GaitCycle* c = cycleContaining(cycles, side, frame);
    if (!c) return std::nullopt;
    return c->percentOf(frame);
}

RangeState bandDofState(const GaitBand& band, const std::vector<GaitCycle>& cycles, const DofId& dof,
                        std::size_t frame, double valueDeg, double borderlineMarginDeg, double sdMultiple) {
    if (std::isnan(valueDeg)) return RangeState::NotAnalysed;
    const auto percent = cyclePercentAt(cycles, dof.side, static_cast<double>(frame));
    if (!percent) return RangeState::NotAnalysed;
    const auto limits = bandLimitsAt(band, dof.joint, dof.slot, *percent, sdMultiple);
    if (!limits) return RangeState::NotAnalysed;
    const double e = exceedance(valueDeg, *limits);
    if (e <= 0.0) return RangeState::Within;
    return e <= borderlineMarginDeg ? RangeState::Borderline : RangeState::Outside;
}

DeviationReport analyzeDeviationsAgainstBand(const ClinicalAngleSeries& series,
                                             const std::vector<GaitCycle>& cycles, const GaitBand& band,
                                             const DeviationOptions& options, double sdMultiple) {
    DeviationReport report;
    report.firstFrame = options.firstFrame;
    report.lastFrame = std::min(options.lastFrame, series.frameCount());
    report.frameTimeSeconds = series.frameTimeSeconds();
    report.borderlineMarginDeg = options.borderlineMarginDeg;
    report.zeroToleranceDeg = 0.0;
    if (report.firstFrame >= report.lastFrame)
        throw Error(core::format(
            core::translate("kinema::core::GaitDeviation", "no frames to analyse: frames %1 to %2 of %3"),
            {std::to_string(report.firstFrame), std::to_string(report.lastFrame),
             std::to_string(series.frameCount())}));
    const std::size_t first = report.firstFrame, last = report.lastFrame;
    std::array<std::vector<double>, 2> percents;
    std::array<bool, 2> judged{};
    for (Side side : kBothSides) {
        auto& p = percents[static_cast<std::size_t>(side)];
        p = percentsOfSide(cycles, side, first, last);
        judged[static_cast<std::size_t>(side)] =
            std::any_of(p.begin(), p.end(), [](double x) { return !std::isnan(x); });
        // A side without cycles: its DOFs are described over every frame, unjudged.
        if (!judged[static_cast<std::size_t>(side)]) std::fill(p.begin(), p.end(), 0.0);
    }
    // Rows of every available DOF; judged ones carry their band.
    std::vector<DeviationRow> all;
    std::vector<bool> hasBand;
    for (ClinicalJoint joint : kAllClinicalJoints)
        for (Side side : kBothSides) {
            if (!series.available(joint, side)) continue;
            for (int slot = 0; slot < 3; ++slot) {
                std::optional<DofBand> b = dofBand(band, joint, slot);
                if (!judged[static_cast<std::size_t>(side)]) b.reset();
                DeviationRow row =
                    judgeDof(series, {joint, side, slot}, b, percents[static_cast<std::size_t>(side)], first,
                             sdMultiple, options.borderlineMarginDeg);
                if (b) {
                    const auto widest = bandWidestLimits(band, joint, slot, sdMultiple);
                    row.normal = row.effective = *widest;
                }
                all.push_back(std::move(row));
                hasBand.push_back(b.has_value());
            }
        }
    auto find = [&all](ClinicalJoint j, Side s, int k) -> const DeviationRow* {
        for (const DeviationRow& r : all)
            if (r.dof == DofId{j, s, k}) return &r;
        return nullptr;
    };
    for (ClinicalJoint joint : kAllClinicalJoints) {
        for (Side side : kBothSides) {
            std::optional<JointSummary> summary;
            for (std::size_t i = 0; i < all.size(); ++i) {
                const DeviationRow& row = all[i];
                if (row.dof.joint != joint || row.dof.side != side) continue;
                if (!hasBand[i]) {
                    report.unassessed.push_back(row);
                    continue;
                }
                if (!summary || row.severity > summary->severity ||
                    (row.severity == summary->severity &&
                     row.worstExceedanceDeg > summary->worstExceedanceDeg))
                    summary = JointSummary{joint,
                                           side,
                                           row.dof.slot,
                                           row.severity,
                                           row.worstExceedanceDeg,
                                           row.framesOutsidePct};
                report.rows.push_back(row);
            }
            if (summary) report.summaries.push_back(*summary);
        }
        if (!judged[0] || !judged[1]) continue;
        for (int slot = 0; slot < 3; ++slot) {
            const DeviationRow* l = find(joint, Side::Left, slot);
            const DeviationRow* r = find(joint, Side::Right, slot);
            if (!l || !r || !l->frameCount || !r->frameCount) continue;
            report.asymmetries.push_back(asymmetryOf(*l, *r));
        }
    }
    return report;
}

}  // namespace kinema::core
