#include "ui/MotionAnalysis.h"

#include <cmath>
#include <cstdio>

#include "core/Rounding.h"

namespace kinema::ui {

std::string clinicalName(core::ClinicalJoint joint, core::Side side) {
    return std::string(core::toString(side)) + " " + std::string(core::toString(joint));
}

std::string dofLabel(core::ClinicalJoint joint, int slot) {
    std::string s(core::dofName(joint, slot));
    for (char& c : s)
        if (c == '_') c = ' ';
    return s;
}

std::shared_ptr<const MotionAnalysis> MotionAnalysis::create(const core::Skeleton& skeleton,
                                                             const core::PoseCache& poses, double frameTimeSeconds,
                                                             std::shared_ptr<const core::NormSet> norms) {
    if (!norms || poses.frameCount() == 0) return nullptr;
    try {
        auto a = std::make_shared<MotionAnalysis>();
        a->m_calibration = core::calibrateSegments(skeleton, core::findJointRoles(skeleton));
        bool any = false;
        for (bool on : a->m_calibration.available) any = any || on;
        if (!any) return nullptr;
        a->m_series = core::computeClinicalAngleSeries(a->m_calibration, poses, frameTimeSeconds);
        a->m_norms = std::move(norms);
        a->m_jointCount = skeleton.jointCount();
        a->m_targetOfJoint.assign(static_cast<std::size_t>(skeleton.jointCount()), -1);
        for (core::ClinicalJoint cj : core::kAllClinicalJoints)
            for (core::Side side : core::kBothSides) {
                const int j = a->jointOf(cj, side);
                if (j >= 0) a->m_targetOfJoint[static_cast<std::size_t>(j)] = static_cast<int>(cj) * 2 + static_cast<int>(side);
            }
        a->rebuildReport();
        return a;
    } catch (const std::exception&) {
        return nullptr;
    }
}

void MotionAnalysis::rebuildReport() {
    m_report = core::analyzeDeviations(m_series, *m_norms);
}

std::shared_ptr<const MotionAnalysis> MotionAnalysis::withFrame(int frame, const std::vector<glm::dquat>& rotations) const {
    auto a = std::make_shared<MotionAnalysis>(*this);
    if (frame < 0 || static_cast<std::size_t>(frame) >= a->m_series.frameCount()) return a;
    const double* previous = frame > 0 ? a->m_series.frame(static_cast<std::size_t>(frame - 1)) : nullptr;
    core::computeClinicalAngles(a->m_calibration, rotations.data(), previous, a->m_series.frame(static_cast<std::size_t>(frame)));
    a->rebuildReport();
    return a;
}

std::shared_ptr<const MotionAnalysis> MotionAnalysis::withNorms(std::shared_ptr<const core::NormSet> norms) const {
    auto a = std::make_shared<MotionAnalysis>(*this);
    a->m_norms = std::move(norms);
    a->rebuildReport();
    return a;
}

int MotionAnalysis::jointOf(core::ClinicalJoint joint, core::Side side) const {
    if (!m_calibration.isAvailable(joint, side)) return -1;
    return core::channelJoint(m_calibration, joint, side);
}

std::optional<ClinicalTarget> MotionAnalysis::targetOf(int joint) const {
    if (joint < 0 || joint >= m_jointCount) return std::nullopt;
    const int t = m_targetOfJoint[static_cast<std::size_t>(joint)];
    if (t < 0) return std::nullopt;
    return ClinicalTarget{static_cast<core::ClinicalJoint>(t / 2), static_cast<core::Side>(t % 2)};
}

JointState MotionAnalysis::dofState(const core::DofId& dof, double v) const {
    const core::NormLimit lim = m_norms->effectiveLimit(dof.joint, dof.slot);
    if (lim.empty() || std::isnan(v)) return JointState::NotAnalysed;
    double exceed = 0.0;
    if (lim.maxDeg && v > *lim.maxDeg) exceed = v - *lim.maxDeg;
    if (lim.minDeg && v < *lim.minDeg) exceed = std::max(exceed, *lim.minDeg - v);
    if (exceed <= 0.0) return JointState::Within;
    return exceed <= m_report.borderlineMarginDeg ? JointState::Near : JointState::Beyond;
}

std::vector<JointState> MotionAnalysis::jointStates(int frame) const {
    std::vector<JointState> states(static_cast<std::size_t>(m_jointCount), JointState::NotAnalysed);
    if (frame < 0 || static_cast<std::size_t>(frame) >= m_series.frameCount()) return states;
    const double* row = m_series.frame(static_cast<std::size_t>(frame));
    for (int j = 0; j < m_jointCount; ++j) {
        const auto t = targetOf(j);
        if (!t) continue;
        JointState worst = JointState::NotAnalysed;
        for (int slot = 0; slot < 3; ++slot) {
            const core::DofId dof{t->joint, t->side, slot};
            const JointState s = dofState(dof, row[dof.column()]);
            if (static_cast<int>(s) > static_cast<int>(worst)) worst = s;
        }
        states[static_cast<std::size_t>(j)] = worst;
    }
    return states;
}

std::string MotionAnalysis::caption(const core::Skeleton& skeleton, int joint, int frame) const {
    const auto t = targetOf(joint);
    std::string text = skeleton.joint(joint).name;
    if (!t || frame < 0 || static_cast<std::size_t>(frame) >= m_series.frameCount()) return text;
    text += " (" + clinicalName(t->joint, t->side) + ")";
    for (int slot = 0; slot < 3; ++slot) {
        const core::DofId dof{t->joint, t->side, slot};
        const double v = m_series.value(static_cast<std::size_t>(frame), dof);
        char buf[96];
        std::snprintf(buf, sizeof buf, "\n%-18s %7.1f deg  %s", dofLabel(t->joint, slot).c_str(), core::withoutNegativeZero(v),
                      jointStateMark(dofState(dof, v)).toStdString().c_str());
        text += buf;
    }
    return text;
}

}  // namespace kinema::ui
