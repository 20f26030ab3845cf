// "The lines and surfaces models have no head, only a neck rod; the mesh torso is a stack of balls. A head,
// and a torso that reads as one, on all three models."

#include <string>

#include <gtest/gtest.h>

#include <vtkPolyData.h>
#include <vtkPolyDataConnectivityFilter.h>

#include "UiTestSupport.h"
#include "core/JointRoles.h"
#include "io/Bvh.h"
#include "support/TestData.h"
#include "ui/scene/Scene.h"
#include "ui/scene/SceneAccess.h"

using namespace kinema;

namespace {

glm::dvec3 centreOf(vtkPolyData* poly) {
    glm::dvec3 sum(0.0);
    for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
        double p[3];
        poly->GetPoint(i, p);
        sum += glm::dvec3(p[0], p[1], p[2]);
    }
    return sum / static_cast<double>(poly->GetNumberOfPoints());
}

class GlSceneTrunkTest : public ::testing::TestWithParam<const char*> {};

TEST_P(GlSceneTrunkTest, EveryModelHasAHeadAndSurfacesAndMeshOneTorso) {
    const io::BvhDocument bvh = io::readBvhFile(test::sharedDataDir() / "bvh" / GetParam());
    const core::PoseCache poses(bvh.skeleton, bvh.motion);
    const core::JointRoleMap roles = core::findJointRoles(bvh.skeleton);
    const int headJoint = roles.joint(core::Role::Head);
    ASSERT_GE(headJoint, 0);
    const int neck = bvh.skeleton.joint(headJoint).parent;
    ASSERT_GE(neck, 0);
    ui::Scene scene;
    scene.setSkeleton(bvh.skeleton, poses);
    scene.setCameraPreset(ui::CameraPreset::Front);
    const int frame = static_cast<int>(poses.frameCount() / 3);
    scene.showFrame(frame);
    const double height = [&] {
        double lo = 1e300, hi = -1e300;
        for (int j = 0; j < bvh.skeleton.jointCount(); ++j) {
            lo = std::min(lo, poses.position(static_cast<std::size_t>(frame), j).y);
            hi = std::max(hi, poses.position(static_cast<std::size_t>(frame), j).y);
        }
        return hi - lo;
    }();
    const auto f = static_cast<std::size_t>(frame);
    for (const auto model : {ui::BodyModel::Lines, ui::BodyModel::Surfaces, ui::BodyModel::Mesh}) {
        SCOPED_TRACE(static_cast<int>(model));
        scene.setBodyModel(model);
        const QImage image = scene.renderOffscreen(480, 360);
        image.save(QString::fromStdString(
            (test::scratchDir(std::string("ui-trunk-") + std::to_string(static_cast<int>(model)) + "-" + std::string(GetParam()).substr(0, 8)) /
             "figure.png").string()));
        vtkPolyData* head = ui::detail::SceneAccess::headShape(scene);
        ASSERT_NE(head, nullptr) << "a head";
        ASSERT_GT(head->GetNumberOfPoints(), 100);
        const glm::dvec3 c = centreOf(head);
        EXPECT_GT(c.y, poses.position(f, neck).y + 0.02 * height) << "the head sits above the neck";
        double b[6];
        head->GetBounds(b);
        EXPECT_GT(b[1] - b[0], 0.08 * height) << "a head of a head's size";
        EXPECT_LT(b[1] - b[0], 0.16 * height);
        vtkPolyData* torso = ui::detail::SceneAccess::torsoShape(scene);
        if (model == ui::BodyModel::Lines) {
            EXPECT_EQ(torso, nullptr);
            continue;
        }
        ASSERT_NE(torso, nullptr) << "a torso";
        vtkNew<vtkPolyDataConnectivityFilter> pieces;
        pieces->SetInputData(torso);
        pieces->SetExtractionModeToAllRegions();
        pieces->Update();
        EXPECT_EQ(pieces->GetNumberOfExtractedRegions(), 1) << "the torso is one shape";
        torso->GetBounds(b);
        const double hipY = std::max(poses.position(f, roles.joint(core::Role::Hip, core::Side::Left)).y,
                                     poses.position(f, roles.joint(core::Role::Hip, core::Side::Right)).y);
        const double shoulderY = std::min(poses.position(f, roles.joint(core::Role::Shoulder, core::Side::Left)).y,
                                          poses.position(f, roles.joint(core::Role::Shoulder, core::Side::Right)).y);
        EXPECT_LT(b[2], hipY) << "from below the hips";
        EXPECT_GT(b[3], shoulderY) << "to the shoulders";
    }
}

INSTANTIATE_TEST_SUITE_P(GlCaptures, GlSceneTrunkTest,
                         ::testing::Values("cmu_cgspeed_walk_motionbuilder_names.bvh", "rokoko_jesse_dance_100fps.bvh",
                                           "xia_style_neutral_01_000.bvh", "optitrack_arena_louise_100fps_crlf.bvh",
                                           "neuron_xyz_milad_125fps_blankline.bvh"),
                         [](const auto& info) {
                             std::string name = info.param;
                             return name.substr(0, name.find('_', 4));
                         });

}  // namespace
