#include "core/DeviationAnalysis.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"
#include "core/ForwardKinematics.h"
#include "core/Translate.h"

namespace kinema::core {
namespace {

constexpr std::array<std::string_view, 3> kSeverityNames = {"within", "borderline", "outside"};

double exceedance(double v, const NormLimit& l) {
    if (l.maxDeg && v > *l.maxDeg) return v - *l.maxDeg;
    if (l.minDeg && v < *l.minDeg) return *l.minDeg - v;
    return 0.0;
}

// All DOFs in one frame-major pass (the series is frame-major: one pass reads each cache line once).
void analyzeDofs(const ClinicalAngleSeries& series, std::vector<DeviationRow>& rows, std::size_t first,
                 std::size_t last, double margin) {
    const std::size_t n = rows.size();
    std::vector<int> cols(n);
    std::vector<char> inEpisode(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        DeviationRow& row = rows[i];
        cols[i] = row.dof.column();
        row.frameCount = last - first;
        row.minDeg = row.maxDeg = series.value(first, cols[i]);
        row.minFrame = row.maxFrame = first;
    }
    for (std::size_t f = first; f < last; ++f) {
        const double* frame = series.frame(f);
        for (std::size_t i = 0; i < n; ++i) {
            DeviationRow& row = rows[i];
            const double v = frame[cols[i]];
            if (v < row.minDeg) row.minDeg = v, row.minFrame = f;
            if (v > row.maxDeg) row.maxDeg = v, row.maxFrame = f;
            const double e = exceedance(v, row.effective);
            if (e > 0.0) {
                ++row.framesOutside;
                if (e > row.worstExceedanceDeg) row.worstExceedanceDeg = e, row.worstFrame = f;
                if (!inEpisode[i]) {
                    row.episodes.push_back({f, f, f, v, e});
                    inEpisode[i] = 1;
                }
                DeviationEpisode& ep = row.episodes.back();
                ep.endFrame = f;
                if (e > ep.peakExceedanceDeg) ep.peakExceedanceDeg = e, ep.peakFrame = f, ep.peakValueDeg = v;
            } else {
                inEpisode[i] = 0;
            }
        }
    }
    for (DeviationRow& row : rows) {
        row.rangeDeg = row.maxDeg - row.minDeg;
        row.framesOutsidePct =
            100.0 * static_cast<double>(row.framesOutside) / static_cast<double>(row.frameCount);
        row.worstTimeSeconds = static_cast<double>(row.worstFrame) * series.frameTimeSeconds();
        row.severity = row.worstExceedanceDeg <= 0.0      ? Severity::Within
                       : row.worstExceedanceDeg <= margin ? Severity::Borderline
                                                          : Severity::Outside;
    }
}

}  // namespace

std::string_view toString(Severity severity) {
    return kSeverityNames[static_cast<std::size_t>(severity)];
}

DeviationReport analyzeDeviations(const ClinicalAngleSeries& series, const NormSet& norms,
                                  const DeviationOptions& options) {
    DeviationReport report;
    report.firstFrame = options.firstFrame;
    report.lastFrame = std::min(options.lastFrame, series.frameCount());
    report.frameTimeSeconds = series.frameTimeSeconds();
    report.borderlineMarginDeg = options.borderlineMarginDeg;
    report.zeroToleranceDeg = norms.zeroToleranceDeg;
    if (report.firstFrame >= report.lastFrame)
        throw Error(core::format(
            core::translate("kinema::core::DeviationAnalysis", "no frames to analyse: frames %1 to %2 of %3"),
            {std::to_string(report.firstFrame), std::to_string(report.lastFrame),
             std::to_string(series.frameCount())}));
    std::vector<DeviationRow> all;
    for (ClinicalJoint joint : kAllClinicalJoints)
        for (Side side : kBothSides)
            if (series.available(joint, side))
                for (int slot = 0; slot < 3; ++slot) {
                    DeviationRow row;
                    row.dof = {joint, side, slot};
                    row.normal = norms.limit(joint, slot);
                    row.effective = norms.effectiveLimit(joint, slot);
                    all.push_back(std::move(row));
                }
    analyzeDofs(series, all, report.firstFrame, report.lastFrame, options.borderlineMarginDeg);
    auto find = [&all](ClinicalJoint j, Side s, int k) -> const DeviationRow* {
        for (const DeviationRow& r : all)
            if (r.dof == DofId{j, s, k}) return &r;
        return nullptr;
    };
    for (ClinicalJoint joint : kAllClinicalJoints) {
        for (Side side : kBothSides) {
            std::optional<JointSummary> summary;
            for (int slot = 0; slot < 3; ++slot) {
                const DeviationRow* row = find(joint, side, slot);
                if (!row) continue;
                if (row->normal.empty()) {
                    report.unassessed.push_back(*row);
                    continue;
                }
                if (!summary || row->severity > summary->severity ||
                    (row->severity == summary->severity &&
                     row->worstExceedanceDeg > summary->worstExceedanceDeg))
                    summary = JointSummary{
                        joint, side, slot, row->severity, row->worstExceedanceDeg, row->framesOutsidePct};
                report.rows.push_back(*row);
            }
            if (summary) report.summaries.push_back(*summary);
        }
        for (int slot = 0; slot < 3; ++slot) {
            const DeviationRow* l = find(joint, Side::Left, slot);
            const DeviationRow* r = find(joint, Side::Right, slot);
            if (!l || !r) continue;
            report.asymmetries.push_back(asymmetryOf(*l, *r));
        }
    }
    return report;
}

Asymmetry asymmetryOf(const DeviationRow& left, const DeviationRow& right) {
    Asymmetry a;
    a.joint = left.dof.joint;
    a.slot = left.dof.slot;
    a.rangeLeftDeg = left.rangeDeg;
    a.rangeRightDeg = right.rangeDeg;
    a.rangeDiffDeg = a.rangeLeftDeg - a.rangeRightDeg;
    a.peakLeftDeg = left.maxDeg;
    a.peakRightDeg = right.maxDeg;
    a.peakDiffDeg = a.peakLeftDeg - a.peakRightDeg;
    return a;
}

std::size_t countLeadingReferenceFrames(const Skeleton& skeleton, const Motion& motion, double toleranceDeg,
                                        double jumpDeg) {
    const std::size_t n = motion.frameCount();
    if (n < 2 || motion.channelCount() == 0) return 0;
    std::vector<int> joints;
    for (int j = 0; j < skeleton.jointCount(); ++j)
        if (skeleton.joint(j).parent >= 0 && skeleton.joint(j).rotationCount > 0) joints.push_back(j);
    if (joints.empty()) return 0;
    // The largest rotation (degrees) any joint makes between two frames, measured on the rotations and not
    // on the channel values, so that a skeleton written with other rest orientations counts the same.
    auto maxDiff = [&](std::size_t a, std::size_t b) {
        double m = 0.0;
        for (int j : joints) {
            const Joint& joint = skeleton.joint(j);
            const double d = std::abs(glm::dot(localRotation(joint, motion.frame(a)), localRotation(joint, motion.frame(b))));
            m = std::max(m, 2.0 * std::acos(std::min(1.0, d)) * 57.295779513082323);
        }
        return m;
    };
    std::size_t f = 1;
    while (f < n && maxDiff(f, 0) <= toleranceDeg) ++f;
    if (f >= n) return 0;
    return maxDiff(f, f - 1) > jumpDeg ? f : 0;
}

}  // namespace kinema::core
