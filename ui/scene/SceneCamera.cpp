// Scene: the camera presets, named after the patient (docs/README "3D view"). Front looks at the patient's
// front (the camera on the anterior side, looking back at them), Side at the patient's left side (the camera
// on their left, looking to their right), Top down with the anterior up on screen. The patient's axes are the
// pelvis's anatomical frame that the clinical angles use (core::calibrateFromMotion: hips' left-right axis,
// up toward the thorax, anterior = up x right), taken at the frame shown when the preset is chosen, made
// horizontal. Without a pelvis frame (roles not found) the walk direction stands in for the anterior.

#include "ui/scene/Scene.h"

#include "core/ClinicalAnalysis.h"
#include "ui/scene/SceneImpl.h"

namespace kinema::ui {
namespace {

/// Frames of the motion the pelvis frame is calibrated from (evenly spread): enough for the hip line, cheap
/// on a long capture.
constexpr std::size_t kBodyFrameSampledFrames = 512;
/// How far the Front and Side cameras look down on the patient (rise per unit of horizontal distance).
constexpr double kCameraRise = 0.12;

}  // namespace

void Scene::Impl::findBodyFrame() {
    pelvisFrame = {};
    if (!poses || !roles.has(core::Role::Pelvis)) return;
    core::MotionCalibrationOptions options;
    options.maxSampledFrames = kBodyFrameSampledFrames;
    const core::SegmentCalibration calibration = core::calibrateFromMotion(skeleton, roles, *poses, options);
    pelvisFrame = calibration.segment(core::Segment::Pelvis);
}

void Scene::Impl::bodyAxes(int f, glm::dvec3& anterior, glm::dvec3& left) const {
    anterior = walkDirection;
    if (pelvisFrame.joint >= 0 && poses) {
        const glm::dquat world = poses->rotation(static_cast<std::size_t>(f), pelvisFrame.joint) * pelvisFrame.anatomical;
        glm::dvec3 a = world * glm::dvec3(1.0, 0.0, 0.0);
        a.y = 0.0;
        if (glm::length(a) > 1e-6) anterior = glm::normalize(a);
    }
    // Left = up x anterior (up is +Y in the scene): the patient's right is anterior x up.
    left = glm::dvec3(anterior.z, 0.0, -anterior.x);
}

void Scene::Impl::placeCamera() {
    if (!poses) return;
    const core::Bounds b = follow ? frameBounds(frame) : motionBounds;
    const glm::dvec3 centre = 0.5 * (b.min + b.max);
    double radius = 0.5 * b.extent();
    radius = std::max(radius, 0.55 * sizes.height);
    glm::dvec3 anterior, left;
    bodyAxes(frame, anterior, left);
    glm::dvec3 dir = anterior + glm::dvec3(0.0, kCameraRise, 0.0);  // in front of the patient, looking back
    glm::dvec3 up(0.0, 1.0, 0.0);
    if (preset == CameraPreset::Side) dir = left + glm::dvec3(0.0, kCameraRise, 0.0);
    if (preset == CameraPreset::Top) {
        dir = glm::dvec3(0.0, 1.0, 0.0);
        up = anterior;
    }
    dir = glm::normalize(dir);
    vtkCamera* cam = renderer->GetActiveCamera();
    cam->SetViewAngle(30.0);
    const double distance = radius / std::tan(glm::radians(15.0)) * 1.05;
    const glm::dvec3 pos = centre + distance * dir;
    cam->SetFocalPoint(centre.x, centre.y, centre.z);
    cam->SetPosition(pos.x, pos.y, pos.z);
    cam->SetViewUp(up.x, up.y, up.z);
    followAnchor = poses->position(static_cast<std::size_t>(frame), pelvis);
    renderer->ResetCameraClippingRange();
}

}  // namespace kinema::ui
