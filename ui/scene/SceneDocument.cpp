#include "ui/scene/SceneDocument.h"

#include "ui/document/Document.h"
#include "ui/document/GaitModel.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/ViewStyle.h"

namespace kinema::ui {

std::vector<Scene::ContactMark> contactMarksAt(const Document& document, const GaitModel* gait, int frame) {
    std::vector<Scene::ContactMark> marks;
    const auto analysis = document.analysis();
    if (!gait || !analysis || !document.hasContent()) return marks;
    const core::JointRoleMap& roles = analysis->calibration().roles;
    const core::PoseCache& poses = document.poses();
    if (frame < 0 || static_cast<std::size_t>(frame) >= poses.frameCount()) return marks;
    for (core::Side side : core::kBothSides) {
        const auto contact = gait->footInContact(side, static_cast<double>(frame));
        const int ankle = roles.joint(core::Role::Ankle, side);
        if (!contact || !*contact || ankle < 0) continue;
        // Under the middle of the foot: between the ankle and the toe when there is one.
        const int toe = roles.joint(core::Role::Toe, side);
        glm::dvec3 p = poses.position(static_cast<std::size_t>(frame), ankle);
        if (toe >= 0) p = 0.5 * (p + poses.position(static_cast<std::size_t>(frame), toe));
        marks.push_back({p, sideColour(side)});
    }
    return marks;
}

void showDocumentFrame(Scene& scene, const Document& document, const GaitModel* gait, int frame) {
    scene.showFrame(frame);
    const auto analysis = document.analysis();
    scene.setJointStates(analysis ? analysis->jointStates(frame) : std::vector<RangeState>{});
    scene.setContactMarks(contactMarksAt(document, gait, frame));
}

}  // namespace kinema::ui
