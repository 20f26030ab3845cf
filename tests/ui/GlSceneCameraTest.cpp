// Camera presets are named after the patient, not the world axes: Front looks at the patient's front, Side
// at their left side, on captures that face different world directions.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <glm/glm.hpp>

#include "UiTestSupport.h"
#include "core/JointRoles.h"
#include "io/Bvh.h"
#include "support/TestData.h"
#include "ui/scene/Scene.h"
#include "ui/scene/SceneAccess.h"

using namespace kinema;

namespace {

// Regression: the Side camera looked along world +X, so a capture walking along X (Xia's) was seen from
// the front or back instead of from the side. The presets follow the patient's pelvis, which on a straight
// walk points along the walk within a few degrees (its rotation in gait).
TEST(GlSceneCameraTest, SideLooksAcrossTheWalkAndFrontAlongIt) {
    const io::BvhDocument bvh = io::readBvhFile(test::sharedDataDir() / "bvh" / "xia_style_neutral_01_000.bvh");
    const core::PoseCache poses(bvh.skeleton, bvh.motion);
    glm::dvec3 walk = poses.position(poses.frameCount() - 1, 0) - poses.position(0, 0);
    walk.y = 0.0;
    walk = glm::normalize(walk);
    ASSERT_GT(std::abs(walk.x), 0.9) << "Xia's capture walks along X";
    ui::Scene scene;
    scene.setSkeleton(bvh.skeleton, poses);
    auto viewDirection = [&scene] {
        double d[3];
        ui::detail::SceneAccess::renderer(scene)->GetActiveCamera()->GetDirectionOfProjection(d);
        return glm::normalize(glm::dvec3(d[0], 0.0, d[2]));
    };
    scene.setCameraPreset(ui::CameraPreset::Side);
    EXPECT_LT(std::abs(glm::dot(viewDirection(), walk)), std::sin(glm::radians(10.0)));
    scene.setCameraPreset(ui::CameraPreset::Front);
    EXPECT_LT(glm::dot(viewDirection(), walk), -std::cos(glm::radians(10.0))) << "Front faces the walking figure";
}

// The patient's horizontal anterior at frame `f` from one pair of joints alone (independent of the scene's
// calibration): up x (right joint - left joint), world Y up.
glm::dvec3 anteriorFrom(const core::Skeleton& skeleton, const core::PoseCache& poses, std::size_t f, core::Role role) {
    const core::JointRoleMap roles = core::findJointRoles(skeleton);
    const int left = roles.joint(role, core::Side::Left);
    const int right = roles.joint(role, core::Side::Right);
    EXPECT_TRUE(left >= 0 && right >= 0);
    if (left < 0 || right < 0) return glm::dvec3(0.0);
    const glm::dvec3 a = glm::cross(glm::dvec3(0.0, 1.0, 0.0), poses.position(f, right) - poses.position(f, left));
    return glm::normalize(glm::dvec3(a.x, 0.0, a.z));
}

double degreesBetween(const glm::dvec3& a, const glm::dvec3& b) {
    return glm::degrees(std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)));
}

// "Front and Side must be named after the patient, not the world axes": on captures that stand, dance or
// walk facing different world directions, the Front camera looks against the patient's anterior axis and
// the Side camera looks from their left (along their right), within a few degrees, at the frame shown.
// The anterior here comes from the hip line; where a file's hip joints contradict its shoulders (the
// Neuron file's hip line lies 128 degrees off, and core takes the pelvis's axis from the shoulders and
// knees), from the shoulder line, which turns against the pelvis in gait: a wider tolerance there.
// Not Y-up files (fair_dab is Z-up): the 3D view's floor and cameras take Y as up.
TEST(GlSceneCameraTest, FrontLooksAtThePatientsFrontWhateverWayTheyFace) {
    constexpr double kToleranceDeg = 5.0;
    constexpr double kShoulderToleranceDeg = 15.0;
    const char* files[] = {"cmu_mixed_rotorder_jumping_jacks.bvh", "rokoko_jesse_dance_100fps.bvh",
                           "optitrack_arena_louise_100fps_crlf.bvh", "xia_style_neutral_01_000.bvh",
                           "cmu_cgspeed_walk_motionbuilder_names.bvh", "cmu_cgspeed_131_01_startwalkstop.bvh",
                           "pymo_AV_8Walk_Meredith_xyz.bvh", "neuron_xyz_milad_125fps_blankline.bvh"};
    std::vector<glm::dvec3> facings;
    for (const char* file : files) {
        SCOPED_TRACE(file);
        const io::BvhDocument bvh = io::readBvhFile(test::sharedDataDir() / "bvh" / file);
        const core::PoseCache poses(bvh.skeleton, bvh.motion);
        ui::Scene scene;
        scene.setSkeleton(bvh.skeleton, poses);
        const int frame = static_cast<int>(poses.frameCount() / 2);
        scene.showFrame(frame);
        const auto f = static_cast<std::size_t>(frame);
        const glm::dvec3 hips = anteriorFrom(bvh.skeleton, poses, f, core::Role::Hip);
        const glm::dvec3 shoulders = anteriorFrom(bvh.skeleton, poses, f, core::Role::Shoulder);
        const bool hipsAgree = degreesBetween(hips, shoulders) < 30.0;
        const glm::dvec3 anterior = hipsAgree ? hips : shoulders;
        const double tolerance = hipsAgree ? kToleranceDeg : kShoulderToleranceDeg;
        facings.push_back(anterior);
        auto viewDirection = [&scene] {
            double d[3];
            ui::detail::SceneAccess::renderer(scene)->GetActiveCamera()->GetDirectionOfProjection(d);
            return glm::normalize(glm::dvec3(d[0], 0.0, d[2]));
        };
        scene.setCameraPreset(ui::CameraPreset::Front);
        const double frontDeg = degreesBetween(viewDirection(), -anterior);
        EXPECT_LT(frontDeg, tolerance) << "Front looks " << frontDeg << " degrees off the patient's front";
        scene.setCameraPreset(ui::CameraPreset::Side);
        const glm::dvec3 right = glm::cross(anterior, glm::dvec3(0.0, 1.0, 0.0));
        const double sideDeg = degreesBetween(viewDirection(), right);
        EXPECT_LT(sideDeg, tolerance) << "Side (from the left) looks " << sideDeg << " degrees off the patient's right";
    }
    // The captures face different world directions (else this test would not tell the patient from the world).
    double widest = 0.0;
    for (const auto& a : facings)
        for (const auto& b : facings) widest = std::max(widest, degreesBetween(a, b));
    EXPECT_GT(widest, 90.0);
}

}  // namespace
