// "With Follow off the camera frames the whole path and the figure is about 120 px tall; five wheel notches
// go from the whole body to the legs only. Zoom in gentler steps, frame the figure (not the path) by
// default, and offer View ▸ Frame path." Real captures, measured as drawn: the projected joints' extent.

#include <algorithm>
#include <cmath>
#include <string>

#include <QApplication>
#include <QTest>
#include <QWheelEvent>
#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "UiTestSupport.h"
#include "io/Bvh.h"
#include "support/TestData.h"
#include "ui/document/Document.h"
#include "ui/document/ViewState.h"
#include "ui/scene/Scene.h"
#include "ui/scene/SceneAccess.h"
#include "ui/scene/SceneView.h"

using namespace kinema;

namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 400;

struct Extent {
    double top = 1e9, bottom = -1e9, left = 1e9, right = -1e9;
    bool onScreen = true;
};

// Where the joints of the frame shown are drawn.
Extent figureExtent(const ui::Scene& scene, int jointCount) {
    Extent e;
    for (int j = 0; j < jointCount; ++j) {
        const QPointF p = scene.projectJoint(j);
        e.top = std::min(e.top, p.y());
        e.bottom = std::max(e.bottom, p.y());
        e.left = std::min(e.left, p.x());
        e.right = std::max(e.right, p.x());
        e.onScreen = e.onScreen && p.x() >= 0 && p.x() < kWidth && p.y() >= 0 && p.y() < kHeight;
    }
    return e;
}

class GlSceneZoomTest : public ::testing::TestWithParam<const char*> {};

// With Follow off, a walk, a dance and jumping jacks are framed on the figure: it fills most of the view's
// height (or, lying wide, its width), every joint on screen, from the front and from the side.
TEST_P(GlSceneZoomTest, TheDefaultFramingFillsTheViewWithTheFigure) {
    const io::BvhDocument bvh = io::readBvhFile(test::sharedDataDir() / "bvh" / GetParam());
    const core::PoseCache poses(bvh.skeleton, bvh.motion);
    ui::Scene scene;
    scene.setSkeleton(bvh.skeleton, poses);
    scene.setFollowRoot(false);
    scene.renderOffscreen(kWidth, kHeight);  // the view's size, as a shown widget has it
    for (const auto preset : {ui::CameraPreset::Front, ui::CameraPreset::Side}) {
        for (const int frame : {0, static_cast<int>(poses.frameCount() / 2), static_cast<int>(poses.frameCount() - 1)}) {
            SCOPED_TRACE(std::to_string(static_cast<int>(preset)) + " frame " + std::to_string(frame));
            scene.showFrame(frame);
            scene.setCameraPreset(preset);
            scene.renderOffscreen(kWidth, kHeight);
            const Extent e = figureExtent(scene, bvh.skeleton.jointCount());
            EXPECT_TRUE(e.onScreen);
            const double fill = std::max((e.bottom - e.top) / kHeight, (e.right - e.left) / kWidth);
            EXPECT_GT(fill, 0.7) << "the figure is " << e.bottom - e.top << " px tall in a " << kHeight << " px view";
            EXPECT_LT(fill, 0.95);
        }
    }
}

// View ▸ Frame path: every joint over the whole motion is on screen, and the figure is smaller than when framed.
TEST_P(GlSceneZoomTest, FramePathFramesTheWholeTrajectory) {
    const io::BvhDocument bvh = io::readBvhFile(test::sharedDataDir() / "bvh" / GetParam());
    const core::PoseCache poses(bvh.skeleton, bvh.motion);
    ui::Scene scene;
    scene.setSkeleton(bvh.skeleton, poses);
    scene.renderOffscreen(kWidth, kHeight);
    scene.setCameraPreset(ui::CameraPreset::Side);
    const Extent figure = figureExtent(scene, bvh.skeleton.jointCount());
    scene.framePath();
    EXPECT_FALSE(scene.followRoot());
    scene.renderOffscreen(kWidth, kHeight);
    for (std::size_t f = 0; f < poses.frameCount(); f += 7) {
        scene.showFrame(static_cast<int>(f));
        EXPECT_TRUE(figureExtent(scene, bvh.skeleton.jointCount()).onScreen) << "frame " << f;
    }
    scene.showFrame(0);
    const Extent path = figureExtent(scene, bvh.skeleton.jointCount());
    EXPECT_LE(path.bottom - path.top, figure.bottom - figure.top + 1.0);
}

INSTANTIATE_TEST_SUITE_P(GlCaptures, GlSceneZoomTest,
                         ::testing::Values("cmu_cgspeed_walk_motionbuilder_names.bvh", "rokoko_jesse_dance_100fps.bvh",
                                           "cmu_mixed_rotorder_jumping_jacks.bvh", "xia_style_neutral_01_000.bvh"),
                         [](const auto& info) {
                             std::string name = info.param;
                             return name.substr(0, name.find('_', 4));
                         });

double cameraDistance(ui::SceneView& view) {
    return ui::detail::SceneAccess::renderer(view.scene())->GetActiveCamera()->GetDistance();
}

void wheel(QWidget& w, int angle) {
    const QPointF at(w.width() / 2.0, w.height() / 2.0);
    QWheelEvent e(at, QPointF(w.mapToGlobal(at.toPoint())), QPoint(), QPoint(0, angle), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&w, &e);
}

// One notch of the wheel moves the camera kWheelNotchZoom (a tenth) nearer, one back as far again.
TEST(GlSceneWheelTest, OneNotchChangesTheDistanceByATenth) {
    ui::Document document;
    ui::ViewState viewState(&document);
    ui::SceneView view(&document, &viewState);
    view.resize(800, 600);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    document.setContent(test::loadedContent(
        QString::fromStdString((test::sharedDataDir() / "bvh" / "cmu_cgspeed_walk_motionbuilder_names.bvh").string())));
    ASSERT_TRUE(document.hasContent());
    view.render();
    auto* vtk = view.findChild<QWidget*>(QStringLiteral("vtkView"));
    ASSERT_NE(vtk, nullptr);
    const double before = cameraDistance(view);
    wheel(*vtk, 120);
    const double nearer = cameraDistance(view);
    EXPECT_NEAR(before / nearer, ui::kWheelNotchZoom, 1e-6);
    wheel(*vtk, -120);
    EXPECT_NEAR(cameraDistance(view), before, 1e-6 * before);
    for (int i = 0; i < 5; ++i) wheel(*vtk, 120);
    EXPECT_NEAR(before / cameraDistance(view), std::pow(ui::kWheelNotchZoom, 5), 1e-6) << "five notches: 1.6 times nearer";
}

}  // namespace
