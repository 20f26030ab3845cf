// "The selected joint is a tiny pale dot: make the selection obvious (a ring or halo in a colour that is not
// a severity colour, and its name by it)."

#include <QColor>
#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkTextActor.h>

#include "UiTestSupport.h"
#include "io/Bvh.h"
#include "support/TestData.h"
#include "ui/document/RangeStateStyle.h"
#include "ui/document/Vocabulary.h"
#include "ui/scene/Scene.h"
#include "ui/scene/SceneAccess.h"

using namespace kinema;

namespace {

constexpr int kWidth = 480;
constexpr int kHeight = 360;

// Magenta: red and blue high, green low (no severity colour is: sky blue, orange, vermilion, grey).
bool isRingColour(QRgb c) { return qRed(c) > 170 && qBlue(c) > 150 && qGreen(c) < 90; }

int ringPixelsNear(const QImage& image, QPointF at, int radius) {
    int n = 0;
    for (int y = std::max(0, int(at.y()) - radius); y < std::min(image.height(), int(at.y()) + radius); ++y)
        for (int x = std::max(0, int(at.x()) - radius); x < std::min(image.width(), int(at.x()) + radius); ++x)
            n += isRingColour(image.pixel(x, y));
    return n;
}

TEST(GlSceneSelectionTest, TheSelectedJointHasARingAndItsNameInEveryModel) {
    for (const auto state : {ui::RangeState::Within, ui::RangeState::Borderline, ui::RangeState::Outside, ui::RangeState::NotAnalysed})
        EXPECT_FALSE(isRingColour(ui::rangeStateColor(state).rgb())) << "the ring's colour is not a severity colour";
    const io::BvhDocument bvh = io::readBvhFile(test::sharedDataDir() / "bvh" / "cmu_cgspeed_walk_motionbuilder_names.bvh");
    const core::PoseCache poses(bvh.skeleton, bvh.motion);
    const int knee = bvh.skeleton.find("LeftLeg");
    ASSERT_GE(knee, 0);
    ui::Scene scene;
    scene.setSkeleton(bvh.skeleton, poses);
    scene.setCameraPreset(ui::CameraPreset::Side);
    scene.showFrame(30);
    vtkActor* ring = ui::detail::SceneAccess::selectionRing(scene);
    vtkTextActor* label = ui::detail::SceneAccess::selectionLabel(scene);
    const QImage unselected = scene.renderOffscreen(kWidth, kHeight);
    EXPECT_FALSE(ring->GetVisibility());
    EXPECT_FALSE(label->GetVisibility());
    const QPointF at = scene.projectJoint(knee);
    EXPECT_EQ(ringPixelsNear(unselected, at, 40), 0);

    scene.setSelectedJoint(knee);
    for (const auto model : {ui::BodyModel::Lines, ui::BodyModel::Surfaces, ui::BodyModel::Mesh}) {
        SCOPED_TRACE(static_cast<int>(model));
        scene.setBodyModel(model);
        const QImage image = scene.renderOffscreen(kWidth, kHeight);
        image.save(QString::fromStdString((test::scratchDir("ui-selection-" + std::to_string(static_cast<int>(model))) / "ring.png").string()));
        ASSERT_TRUE(ring->GetVisibility());
        const glm::dvec3 p = poses.position(30, knee);
        const double* r = ring->GetPosition();
        EXPECT_NEAR(glm::length(glm::dvec3(r[0], r[1], r[2]) - p), 0.0, 1e-9);
        EXPECT_GT(ringPixelsNear(image, at, 40), 60) << "a magenta ring is drawn around the knee";
        ASSERT_TRUE(label->GetVisibility());
        QString shown = ui::shownJointSide(core::ClinicalJoint::Knee, core::Side::Left);
        shown[0] = shown[0].toUpper();
        EXPECT_EQ(std::string(label->GetInput()), (shown + QStringLiteral(" (LeftLeg)")).toStdString());
        // The label is beside the ring, to its right.
        const int* lp = label->GetPositionCoordinate()->GetComputedDisplayValue(nullptr);
        EXPECT_GT(lp[0], at.x());
        EXPECT_LT(lp[0], at.x() + 80);
    }
    scene.setSelectedJoint(-1);
    EXPECT_FALSE(ring->GetVisibility());
    EXPECT_FALSE(label->GetVisibility());
}

// A joint without a clinical angle is labelled with its name in the file.
TEST(GlSceneSelectionTest, AnOtherJointIsLabelledWithItsFileName) {
    const io::BvhDocument bvh = io::readBvhFile(test::sharedDataDir() / "bvh" / "cmu_cgspeed_walk_motionbuilder_names.bvh");
    const core::PoseCache poses(bvh.skeleton, bvh.motion);
    ui::Scene scene;
    scene.setSkeleton(bvh.skeleton, poses);
    scene.setSelectedJoint(bvh.skeleton.find("Head"));
    EXPECT_EQ(std::string(ui::detail::SceneAccess::selectionLabel(scene)->GetInput()), "Head");
}

}  // namespace
