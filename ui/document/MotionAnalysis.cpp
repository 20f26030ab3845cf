#include "ui/document/MotionAnalysis.h"

#include <cmath>
#include <cstdio>

#include "core/Rounding.h"
#include "io/JointMappingFile.h"

namespace kinema::ui {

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
        options.findGaitCycles = true;  // so that a gait norm can judge them (Analysis menu, table)
        core::ClinicalAnalysis clinical =
            core::analyseClinically(skeleton, motion, poses, roles, norms.get(), options);
        std::vector<std::string> notes = clinical.notes();
        bool any = false;
        for (bool on : clinical.calibration.available) any = any || on;
        if (!any) {
            std::string why;
            for (const std::string& note : notes) why += (why.empty() ? "" : "\n") + note;
            return {nullptr, "No clinical angles: " + (why.empty() ? std::string("no clinical joint found") : why)};
        }
        auto a = std::make_shared<MotionAnalysis>();
        a->m_model = core::MotionAnalysis(std::move(clinical), std::move(norms), skeleton.jointCount());
        a->m_notes = std::move(notes);
        a->m_choices = choices;
        return {std::move(a), {}};
    } catch (const std::exception& e) {
        return {nullptr, std::string("No clinical angles: ") + e.what()};
    }
}

std::shared_ptr<const MotionAnalysis> MotionAnalysis::withFrames(const core::FrameRanges& frames,
                                                                 const core::RotationsOfFrame& rotationsOf,
                                                                 std::vector<std::size_t>* left,
                                                                 std::shared_ptr<MotionAnalysis> into) const {
    std::shared_ptr<MotionAnalysis> a = std::move(into);
    if (a)
        *a = *this;  // copy assignment: the vectors keep their memory
    else
        a = std::make_shared<MotionAnalysis>(*this);
    std::vector<std::size_t> rest = a->m_model.updateFrames(frames, rotationsOf);
    if (left) *left = std::move(rest);
    return a;
}

std::shared_ptr<const MotionAnalysis> MotionAnalysis::withFrames(std::size_t first, std::size_t last,
                                                                 const core::PoseCache& poses) const {
    auto a = std::make_shared<MotionAnalysis>(*this);
    core::FrameRanges frames;
    frames.add(first, last);
    a->m_model.updateFrames(frames, poses);
    return a;
}

std::shared_ptr<const MotionAnalysis> MotionAnalysis::withNorms(
    std::shared_ptr<const core::NormSet> norms) const {
    auto a = std::make_shared<MotionAnalysis>(*this);
    a->m_model.setNorms(std::move(norms));
    return a;
}

std::vector<RangeState> MotionAnalysis::jointStates(int frame) const {
    if (frame < 0)
        return std::vector<RangeState>(static_cast<std::size_t>(m_model.jointCount()),
                                       RangeState::NotAnalysed);
    return m_model.jointStates(static_cast<std::size_t>(frame));
}

std::string MotionAnalysis::caption(const core::Skeleton& skeleton, int joint, int frame) const {
    const auto t = targetOf(joint);
    std::string text = skeleton.joint(joint).name;
    if (!t || frame < 0 || static_cast<std::size_t>(frame) >= angles().frameCount()) return text;
    text += " (" + clinicalName(t->joint, t->side) + ")";
    for (int slot = 0; slot < 3; ++slot) {
        const core::DofId dof{t->joint, t->side, slot};
        const double v = angles().value(static_cast<std::size_t>(frame), dof);
        char buf[96];
        std::snprintf(buf, sizeof buf, "\n%-18s %7.1f deg  %s", dofLabel(t->joint, slot).c_str(), core::withoutNegativeZero(v),
                      rangeStateMark(m_model.dofStateAt(dof, static_cast<std::size_t>(frame), v)).toStdString().c_str());
        text += buf;
    }
    return text;
}

}  // namespace kinema::ui
