// Camera presets are relative to the figure's walk, not to the world axes.

#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <glm/glm.hpp>

#include "UiTestSupport.h"
#include "io/Bvh.h"
#include "support/TestData.h"
#include "ui/scene/Scene.h"
#include "ui/scene/SceneAccess.h"

using namespace kinema;

namespace {

// Regression: the Side camera looked along world +X, so a capture walking along X (Xia's) was seen from
// the front or back instead of from the side.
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
    EXPECT_LT(std::abs(glm::dot(viewDirection(), walk)), 0.05);
    scene.setCameraPreset(ui::CameraPreset::Front);
    EXPECT_LT(glm::dot(viewDirection(), walk), -0.95) << "Front faces the walking figure";
}

}  // namespace
