#include "ui/MotionAnalysis.h"

#include <cmath>
#include <cstdio>

#include "core/Rounding.h"
#include "io/JointMappingFile.h"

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

AnalysisResult MotionAnalysis::create(const core::Skeleton& skeleton, const core::Motion& motion,
                                     const core::PoseCache& poses, std::shared_ptr<const core::NormSet> norms,
                                     const AnalysisChoices& choices) {
    if (!norms) return {nullptr, "No clinical angles: no norm set to compare with."};
    if (poses.frameCount() == 0) return {nullptr, "No clinical angles: the motion has no frames."};
    if (motion.frameCount() != poses.frameCount() || poses.jointCount() != skeleton.jointCount())
        return {nullptr, "No clinical angles: the poses were not computed from this motion."};
    try {
        // The same steps as the command line (app/cli/CmdAngles.cpp, loadAngleInput).
        core::JointRoleSearch roles = core::findRoles(skeleton, poses);
        if (choices.hasMapping())
            io::applyJointMappingJson(choices.mappingJson, choices.mappingPath, skeleton, roles.roles);
        core::ClinicalAnalysisOptions options;
        options.referenceFrame = choices.referenceFrame;
        auto a = std::make_shared<MotionAnalysis>();
        a->m_clinical = core::analyseClinically(skeleton, motion, poses, roles, norms.get(), options);
        a->m_notes = a->m_clinical.notes();
        bool any = false;
        for (bool on : a->m_clinical.calibration.available) any = any || on;
        if (!any) {
            std::string why;
            for (const std::string& note : a->m_notes) why += (why.empty() ? "" : "\n") + note;
            return {nullptr, "No clinical angles: " + (why.empty() ? std::string("no clinical joint found") : why)};
        }
        a->m_norms = std::move(norms);
        a->m_choices = choices;
        a->m_jointCount = skeleton.jointCount();
        a->m_targetOfJoint.assign(static_cast<std::size_t>(skeleton.jointCount()), -1);
        for (core::ClinicalJoint cj : core::kAllClinicalJoints)
            for (core::Side side : core::kBothSides) {
                const int j = a->jointOf(cj, side);
                if (j >= 0 && j < a->m_jointCount)
                    a->m_targetOfJoint[static_cast<std::size_t>(j)] = static_cast<int>(cj) * 2 + static_cast<int>(side);
            }
        return {std::move(a), {}};
    } catch (const std::exception& e) {
        return {nullptr, std::string("No clinical angles: ") + e.what()};
    }
}

std::shared_ptr<const MotionAnalysis> MotionAnalysis::withFrame(int frame, const std::vector<glm::dquat>& rotations) const {
    auto a = std::make_shared<MotionAnalysis>(*this);
    core::ClinicalAngleSeries& series = a->m_clinical.angles;
    if (frame < 0 || static_cast<std::size_t>(frame) >= series.frameCount()) return a;
    const double* previous = frame > 0 ? series.frame(static_cast<std::size_t>(frame - 1)) : nullptr;
    core::computeClinicalAngles(a->m_clinical.calibration, rotations.data(), previous,
                                series.frame(static_cast<std::size_t>(frame)));
    a->m_clinical.report = core::redoDeviations(a->m_clinical, *a->m_norms);
    return a;
}

std::shared_ptr<const MotionAnalysis> MotionAnalysis::withNorms(std::shared_ptr<const core::NormSet> norms) const {
    auto a = std::make_shared<MotionAnalysis>(*this);
    a->m_norms = std::move(norms);
    a->m_clinical.report = core::redoDeviations(a->m_clinical, *a->m_norms);
    return a;
}

int MotionAnalysis::jointOf(core::ClinicalJoint joint, core::Side side) const {
    if (!m_clinical.calibration.isAvailable(joint, side)) return -1;
    return core::channelJoint(m_clinical.calibration, joint, side);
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
    return exceed <= m_clinical.report.borderlineMarginDeg ? JointState::Near : JointState::Beyond;
}

std::vector<JointState> MotionAnalysis::jointStates(int frame) const {
    std::vector<JointState> states(static_cast<std::size_t>(m_jointCount), JointState::NotAnalysed);
    if (frame < 0 || static_cast<std::size_t>(frame) >= m_clinical.angles.frameCount()) return states;
    const double* row = m_clinical.angles.frame(static_cast<std::size_t>(frame));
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
    if (!t || frame < 0 || static_cast<std::size_t>(frame) >= m_clinical.angles.frameCount()) return text;
    text += " (" + clinicalName(t->joint, t->side) + ")";
    for (int slot = 0; slot < 3; ++slot) {
        const core::DofId dof{t->joint, t->side, slot};
        const double v = m_clinical.angles.value(static_cast<std::size_t>(frame), dof);
        char buf[96];
        std::snprintf(buf, sizeof buf, "\n%-18s %7.1f deg  %s", dofLabel(t->joint, slot).c_str(), core::withoutNegativeZero(v),
                      jointStateMark(dofState(dof, v)).toStdString().c_str());
        text += buf;
    }
    return text;
}

}  // namespace kinema::ui
