// Scene: the camera presets, named after the patient (docs/README "3D view"). Front looks at the patient's
// front (the camera on the anterior side, looking back at them), Side at the patient's left side (the camera
// on their left, looking to their right), Top down with the anterior up on screen. The patient's axes are the
// pelvis's anatomical frame that the clinical angles use (core::calibrateFromMotion: hips' left-right axis,
// up toward the thorax, anterior = up x right), taken at the frame shown when the preset is chosen, made
// horizontal. Without a pelvis frame (roles not found) the walk direction stands in for the anterior.
// The camera frames the figure at the frame shown (its joints fill most of the view's height), or the whole
// path on request (Scene::framePath).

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
/// The cameras' vertical view angle, degrees.
constexpr double kViewAngleDeg = 30.0;
/// The framed figure's (or path's) joints span at most this fraction of the view's height or width: room
/// for the head and the feet, drawn beyond their joints.
constexpr double kFigureFill = 0.86;
/// The camera never comes nearer than this many figure heights (a figure lying flat seen from the top).
constexpr double kMinimumDistanceHeights = 0.8;

}  // namespace

void Scene::Impl::findBodyFrame() {
    pelvisFrame = {};
    if (!poses || !roles.has(core::Role::Pelvis)) return;
    core::MotionCalibrationOptions options;
    options.maxSampledFrames = kBodyFrameSampledFrames;
    const core::SegmentCalibration calibration = core::calibrateFromMotion(skeleton, roles, *poses, options);
    pelvisFrame = calibration.segment(core::Segment::Pelvis);
    roles = calibration.roles;  // the sides the clinical angles use (swapped when the file's were)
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

void Scene::Impl::placeCamera(bool wholePath) {
    if (!poses) return;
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
    up = glm::normalize(up - glm::dot(up, dir) * dir);
    const glm::dvec3 side = glm::cross(up, dir);  // screen right
    // What is framed: the drawn joints of the frame shown (the figure), or the corners of the whole motion's
    // bounds (the path).
    std::vector<glm::dvec3> points;
    if (wholePath) {
        const core::Bounds& b = motionBounds;
        for (int k = 0; k < 8; ++k)
            points.emplace_back((k & 1) ? b.max.x : b.min.x, (k & 2) ? b.max.y : b.min.y, (k & 4) ? b.max.z : b.min.z);
    } else {
        const glm::dvec3* p = poses->positions(static_cast<std::size_t>(frame));
        for (int j = 0; j < poses->jointCount(); ++j)
            if (!sizes.hidden(j)) points.push_back(p[j]);
    }
    core::Bounds b{glm::dvec3(1e300), glm::dvec3(-1e300)};
    for (const glm::dvec3& p : points) {
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    const glm::dvec3 centre = 0.5 * (b.min + b.max);
    // The nearest distance at which every point lies within kFigureFill of the view's height and width: a
    // point at (x, y) across the screen and z toward the camera needs distance >= z + |y| / (fill tan(v/2))
    // (v the vertical view angle) and likewise across with the aspect ratio.
    const int* size = renderer->GetSize();
    const double aspect = size[0] > 0 && size[1] > 0 ? static_cast<double>(size[0]) / size[1] : 4.0 / 3.0;
    const double tanHalf = std::tan(glm::radians(0.5 * kViewAngleDeg)) * kFigureFill;
    double distance = 0.5 * sizes.height / tanHalf;  // never nearer than a standing figure needs
    if (!wholePath) distance = 0.0;
    for (const glm::dvec3& p : points) {
        const glm::dvec3 q = p - centre;
        const double z = glm::dot(q, dir);
        distance = std::max({distance, z + std::abs(glm::dot(q, up)) / tanHalf,
                             z + std::abs(glm::dot(q, side)) / (tanHalf * aspect)});
    }
    distance = std::max(distance, kMinimumDistanceHeights * sizes.height);
    vtkCamera* cam = renderer->GetActiveCamera();
    cam->SetViewAngle(kViewAngleDeg);
    const glm::dvec3 pos = centre + distance * dir;
    cam->SetFocalPoint(centre.x, centre.y, centre.z);
    cam->SetPosition(pos.x, pos.y, pos.z);
    cam->SetViewUp(up.x, up.y, up.z);
    followAnchor = poses->position(static_cast<std::size_t>(frame), pelvis);
    renderer->ResetCameraClippingRange();
}

void Scene::framePath() {
    m_impl->follow = false;
    m_impl->placeCamera(true);
}

}  // namespace kinema::ui
