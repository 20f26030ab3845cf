#include "core/MotionAnalysis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "core/Error.h"
#include "core/GaitDeviation.h"
#include "core/Translate.h"

namespace kinema::core {

namespace {

// A stored angle less than this far from 180 degrees off the new previous one is treated as possibly
// unwrapping the other way (far above the rounding error of nearestEquivalent).
constexpr double kUnwrapMarginDeg = 1e-6;

}  // namespace

MotionAnalysis::MotionAnalysis(ClinicalAnalysis clinical, std::shared_ptr<const NormSet> norms,
                               int jointCount)
    : m_clinical(std::move(clinical)), m_norms(std::move(norms)), m_jointCount(std::max(jointCount, 0)) {
    m_targetOfJoint.assign(static_cast<std::size_t>(m_jointCount), -1);
    for (ClinicalJoint cj : kAllClinicalJoints)
        for (Side side : kBothSides) {
            const int j = jointOf(cj, side);
            if (j >= 0 && j < m_jointCount)
                m_targetOfJoint[static_cast<std::size_t>(j)] =
                    static_cast<int>(cj) * 2 + static_cast<int>(side);
        }
}

void MotionAnalysis::setNorms(std::shared_ptr<const NormSet> norms) {
    m_norms = std::move(norms);
    if (m_norms) m_clinical.report = redoDeviations(m_clinical, *m_norms, &m_clinical.judgedBand);
}

bool nextFrameMayChange(const double* before, const double* after, const double* next) {
    for (ClinicalJoint joint : kAllClinicalJoints)
        for (Side side : kBothSides) {
            const int c = angleColumn(joint, side, 0);
            if (std::isnan(after[c])) continue;  // unavailable: NaN in every frame
            if (std::memcmp(before + c, after + c, 3 * sizeof(double)) == 0) continue;
            // computeClinicalAngles (chooseCardanTriple): the branch and whether slots 0 and 2 are unwrapped
            // depend on |previous frontal| > 90; the unwrapped value is the principal one plus the multiple
            // of 360 nearest the previous value, unchanged while the stored one is within 180 of the new
            // previous.
            if ((std::abs(before[c + 1]) > 90.0) != (std::abs(after[c + 1]) > 90.0)) return true;
            for (int k = 0; k < 3; k += 2)
                if (!(std::abs(next[c + k] - after[c + k]) < 180.0 - kUnwrapMarginDeg)) return true;
        }
    return false;
}

std::vector<std::size_t> MotionAnalysis::updateFrames(const FrameRanges& frames,
                                                      const RotationsOfFrame& rotationsOf) {
    m_clinical.gaitEvents.reset();  // of the motion before the edit: the gait analysis finds them again
    ClinicalAngleSeries& series = m_clinical.angles;
    const std::size_t n = series.frameCount();
    std::vector<std::size_t> left;
    std::array<double, kAngleColumnCount> before{};
    // Recomputes frame f from its rotations and the stored frame before; keeps its previous angles in
    // `before`.
    auto recompute = [&](std::size_t f, const glm::dquat* rotations) {
        std::copy_n(series.frame(f), kAngleColumnCount, before.data());
        computeClinicalAngles(m_clinical.calibration, rotations, f > 0 ? series.frame(f - 1) : nullptr,
                              series.frame(f));
    };
    std::size_t done = 0;  // frames below this are final (recomputed while re-unwrapping after a range)
    for (const FrameRange& range : frames.ranges()) {
        if (range.last >= n)
            throw Error(core::format(
                core::translate("kinema::core::MotionAnalysis", "frame %1 beyond the analysis' %2"),
                {std::to_string(range.last), std::to_string(n)}));
        if (range.last < done) continue;
        std::size_t f = std::max(range.first, done);
        for (; f <= range.last; ++f) {
            const glm::dquat* rotations = rotationsOf(f);
            if (!rotations)
                throw Error(core::format(
                    core::translate("kinema::core::MotionAnalysis", "no rotations for edited frame %1"),
                    {std::to_string(f)}));
            recompute(f, rotations);
        }
        // The frames after the range were unwrapped to the old angles of the range's last frame.
        for (; f < n && nextFrameMayChange(before.data(), series.frame(f - 1), series.frame(f)); ++f) {
            const glm::dquat* rotations = rotationsOf(f);
            if (!rotations) {
                left.push_back(f);
                break;
            }
            recompute(f, rotations);
        }
        done = f;
    }
    if (m_norms && !frames.empty()) m_clinical.report = redoDeviations(m_clinical, *m_norms, &m_clinical.judgedBand);
    return left;
}

void MotionAnalysis::updateFrames(const FrameRanges& frames, const PoseCache& poses) {
    if (poses.frameCount() < m_clinical.angles.frameCount())
        throw Error(core::format(
            core::translate("kinema::core::MotionAnalysis", "poses of %1 frames for an analysis of %2"),
            {std::to_string(poses.frameCount()), std::to_string(m_clinical.angles.frameCount())}));
    updateFrames(frames, [&poses](std::size_t f) { return poses.rotations(f); });
}

int MotionAnalysis::jointOf(ClinicalJoint joint, Side side) const {
    if (!m_clinical.calibration.isAvailable(joint, side)) return -1;
    return channelJoint(m_clinical.calibration, joint, side);
}

std::optional<ClinicalTarget> MotionAnalysis::targetOf(int joint) const {
    if (joint < 0 || joint >= m_jointCount) return std::nullopt;
    const int t = m_targetOfJoint[static_cast<std::size_t>(joint)];
    if (t < 0) return std::nullopt;
    return ClinicalTarget{static_cast<ClinicalJoint>(t / 2), static_cast<Side>(t % 2)};
}

RangeState MotionAnalysis::dofStateAt(const DofId& dof, std::size_t frame, double v) const {
    if (m_norms && m_norms->judgesAgainstGaitBand()) {
        if (!m_clinical.judgedBand) return RangeState::NotAnalysed;
        return bandDofState(*m_clinical.judgedBand, m_clinical.gaitCycles, dof, frame, v,
                            m_clinical.report.borderlineMarginDeg);
    }
    return dofState(dof, v);
}

RangeState MotionAnalysis::dofState(const DofId& dof, double v) const {
    if (!m_norms || m_norms->judgesAgainstGaitBand()) return RangeState::NotAnalysed;
    const NormLimit lim = m_norms->effectiveLimit(dof.joint, dof.slot);
    if (lim.empty() || std::isnan(v)) return RangeState::NotAnalysed;
    double exceed = 0.0;
    if (lim.maxDeg && v > *lim.maxDeg) exceed = v - *lim.maxDeg;
    if (lim.minDeg && v < *lim.minDeg) exceed = std::max(exceed, *lim.minDeg - v);
    if (exceed <= 0.0) return RangeState::Within;
    return exceed <= m_clinical.report.borderlineMarginDeg ? RangeState::Borderline : RangeState::Outside;
}

std::vector<RangeState> MotionAnalysis::jointStates(std::size_t frame) const {
    std::vector<RangeState> states(static_cast<std::size_t>(m_jointCount), RangeState::NotAnalysed);
    if (frame >= m_clinical.angles.frameCount()) return states;
    const double* row = m_clinical.angles.frame(frame);
    for (int j = 0; j < m_jointCount; ++j) {
        const auto t = targetOf(j);
        if (!t) continue;
        RangeState worst = RangeState::NotAnalysed;
        for (int slot = 0; slot < 3; ++slot) {
            const DofId dof{t->joint, t->side, slot};
            const RangeState s = dofStateAt(dof, frame, row[dof.column()]);
            if (static_cast<int>(s) > static_cast<int>(worst)) worst = s;
        }
        states[static_cast<std::size_t>(j)] = worst;
    }
    return states;
}

std::string clinicalName(ClinicalJoint joint, Side side) {
    return std::string(toString(side)) + " " + std::string(toString(joint));
}

std::string dofLabel(ClinicalJoint joint, int slot) {
    std::string s(dofName(joint, slot));
    for (char& c : s)
        if (c == '_') c = ' ';
    return s;
}

}  // namespace kinema::core
