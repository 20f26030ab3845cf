// The main window with its 3D view (needs OpenGL: run under xvfb-run -a).

#include <QAction>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSlider>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <fstream>

#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "support/TestData.h"
#include "ui/panels/DeviationPanel.h"
#include "ui/panels/DeviationTableModel.h"
#include "ui/document/Document.h"
#include "ui/document/FileLoader.h"
#include "ui/panels/JointEditor.h"
#include "ui/app/MainWindow.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/scene/SceneView.h"
#include "ui/panels/TimelineWidget.h"
#include "ui/document/ViewState.h"

using namespace kinema;

namespace {

struct Window {
    ui::MainWindow w;
    Window() {
        w.resize(1280, 860);
        w.show();
        EXPECT_TRUE(QTest::qWaitForWindowExposed(&w));
    }
    bool open(const QString& path) {
        w.openFile(path);
        return test::waitUntil([&] { return !w.isBusy(); }, 60000);
    }
};

QString walkingFile() { return QString::fromStdString(test::realWalkingFiles().front().string()); }

}  // namespace

TEST(GlMainWindowTest, OpeningAFileFillsTheTable) {
    Window win;
    ASSERT_TRUE(win.open(walkingFile()));
    EXPECT_EQ(win.w.document().filePath(), walkingFile());
    EXPECT_GE(win.w.deviationPanel().model().rowCount(), 8);  // hip, knee, ankle, shoulder, elbow x 2 minus missing
    EXPECT_TRUE(win.w.windowTitle().contains(QStringLiteral("Kinema")));
}

TEST(GlMainWindowTest, ClickingATableCellMovesTheTimelineAndSelectsTheJoint) {
    Window win;
    ASSERT_TRUE(win.open(walkingFile()));
    QTableView& view = win.w.deviationPanel().view();
    auto& model = win.w.deviationPanel().model();
    const QModelIndex source = model.index(2, ui::DeviationTableModel::kFirstDofColumn);  // a knee row, sagittal
    const auto frame = model.worstFrameAt(source);
    const auto dof = model.dofAt(source);
    ASSERT_TRUE(frame && dof);
    ASSERT_GT(*frame, 0);
    const QModelIndex proxy = view.model()->index(2, ui::DeviationTableModel::kFirstDofColumn);
    view.scrollTo(proxy);
    QTest::mouseClick(view.viewport(), Qt::LeftButton, {}, view.visualRect(proxy).center());
    // The table wrote the view state; the editor, the scene, its caption and the timeline follow it.
    const ui::ViewState& state = win.w.viewState();
    const int joint = win.w.document().analysis()->jointOf(dof->joint, dof->side);
    ASSERT_GE(joint, 0);
    EXPECT_EQ(state.frame(), *frame);
    EXPECT_EQ(state.selectedJoint(), joint);
    ASSERT_TRUE(state.selection().dof().has_value());
    EXPECT_EQ(*state.selection().dof(), *dof);
    EXPECT_EQ(win.w.jointEditor().joint(), joint);
    EXPECT_EQ(win.w.sceneView().scene().selectedJoint(), joint);
    EXPECT_EQ(win.w.sceneView().scene().currentFrame(), *frame);
    EXPECT_EQ(win.w.sceneView().caption(),
              win.w.document().analysis()->caption(win.w.document().skeleton(), joint, *frame));
    EXPECT_EQ(win.w.timeline().slider().value(), *frame);
    const auto row = win.w.deviationPanel().selectedJointRow();
    ASSERT_TRUE(row.has_value());
    EXPECT_EQ(row->first, dof->joint);
    EXPECT_EQ(row->second, dof->side);
}

// The timeline is a view of the view state: its slider sets the frame, and the scene and the caption follow.
TEST(GlMainWindowTest, MovingTheSliderSetsTheFrameAndTheSceneAndCaptionFollow) {
    Window win;
    ASSERT_TRUE(win.open(walkingFile()));
    ui::ViewState& state = win.w.viewState();
    const int knee = win.w.document().analysis()->jointOf(core::ClinicalJoint::Knee, core::Side::Left);
    state.selectJoint(knee);
    const std::string atStart = win.w.sceneView().caption();
    EXPECT_FALSE(atStart.empty());
    QSlider& slider = win.w.timeline().slider();
    ASSERT_GT(slider.maximum(), 100);
    EXPECT_EQ(slider.maximum(), win.w.document().frameCount() - 1);
    QSignalSpy frames(&state, &ui::ViewState::frameChanged);
    slider.setFocus();
    QTest::keyClick(&slider, Qt::Key_PageDown);  // as the user pages the slider (one second forward)
    ASSERT_EQ(frames.count(), 1);
    const int frame = slider.value();
    EXPECT_GT(frame, 0);
    EXPECT_EQ(state.frame(), frame);
    EXPECT_EQ(win.w.sceneView().scene().currentFrame(), frame);
    EXPECT_EQ(win.w.sceneView().caption(), win.w.document().analysis()->caption(win.w.document().skeleton(), knee, frame));
    EXPECT_NE(win.w.sceneView().caption(), atStart);
    EXPECT_EQ(win.w.timeline().frameField().value(), frame + 1);  // 1-based, as every text a person reads
    slider.setValue(40);
    EXPECT_EQ(state.frame(), 40);
    EXPECT_EQ(win.w.sceneView().scene().currentFrame(), 40);
    // The other way: the view state moves the slider.
    state.setFrame(77);
    EXPECT_EQ(slider.value(), 77);
    EXPECT_EQ(win.w.sceneView().scene().currentFrame(), 77);
}

// File ▸ Save edited motion is a reaction that knows when it applies: only with edits not yet saved.
TEST(GlMainWindowTest, SaveIsEnabledOnlyWithUnsavedEdits) {
    Window win;
    auto* save = win.w.findChild<QAction*>(QStringLiteral("saveEditedMotion"));
    auto* undo = win.w.findChild<QAction*>(QStringLiteral("undo"));
    ASSERT_NE(save, nullptr);
    ASSERT_NE(undo, nullptr);
    EXPECT_FALSE(save->isEnabled());  // no document
    ASSERT_TRUE(win.open(walkingFile()));
    EXPECT_FALSE(save->isEnabled());  // no edit
    EXPECT_FALSE(undo->isEnabled());
    ui::Document& doc = win.w.document();
    win.w.viewState().selectJoint(doc.analysis()->jointOf(core::ClinicalJoint::Knee, core::Side::Left));
    win.w.jointEditor().field(0)->setValue(win.w.jointEditor().field(0)->value() + 10.0);
    EXPECT_TRUE(save->isEnabled());
    EXPECT_TRUE(undo->isEnabled());
    EXPECT_TRUE(undo->text().startsWith(QStringLiteral("&Undo Edit "))) << undo->text().toStdString();
    undo->trigger();  // back to the state as loaded
    EXPECT_FALSE(doc.isModified());
    EXPECT_FALSE(save->isEnabled());
    EXPECT_FALSE(undo->isEnabled());
    win.w.findChild<QAction*>(QStringLiteral("redo"))->trigger();
    EXPECT_TRUE(save->isEnabled());
    const auto out = test::scratchDir("ui-save-enabled") / "edited.bvh";
    ASSERT_TRUE(win.w.saveEditedMotion(QString::fromStdString(out.string())));
    EXPECT_FALSE(save->isEnabled());  // saved: nothing new to save
}

// "Click a joint: it is selected in the table and editor."
TEST(GlMainWindowTest, ClickingAJointInTheViewSelectsItInTheTableAndTheEditor) {
    Window win;
    ASSERT_TRUE(win.open(walkingFile()));
    const auto analysis = win.w.document().analysis();
    ASSERT_TRUE(analysis);
    const int knee = analysis->jointOf(core::ClinicalJoint::Knee, core::Side::Right);
    ASSERT_GE(knee, 0);
    auto* vtk = win.w.findChild<QWidget*>(QStringLiteral("vtkView"));
    ASSERT_NE(vtk, nullptr);
    win.w.sceneView().render();
    const double ratio = vtk->devicePixelRatioF();
    const QPointF p = win.w.sceneView().scene().projectJoint(knee) / ratio;
    QTest::mouseClick(vtk, Qt::LeftButton, {}, p.toPoint());
    EXPECT_EQ(win.w.viewState().selectedJoint(), knee);
    EXPECT_EQ(win.w.jointEditor().joint(), knee);
    const auto row = win.w.deviationPanel().selectedJointRow();
    ASSERT_TRUE(row.has_value());
    EXPECT_EQ(row->first, core::ClinicalJoint::Knee);
    EXPECT_EQ(row->second, core::Side::Right);
    // A click on empty floor clears the selection in both.
    QTest::mouseClick(vtk, Qt::LeftButton, {}, QPoint(3, vtk->height() - 3));
    EXPECT_EQ(win.w.viewState().selectedJoint(), -1);
    EXPECT_FALSE(win.w.deviationPanel().selectedJointRow().has_value());
}

TEST(GlMainWindowTest, ABrokenFileShowsTheErrorAndKeepsTheOldDocument) {
    Window win;
    ASSERT_TRUE(win.open(walkingFile()));
    const auto file = test::scratchDir("ui-broken-window") / "broken.bvh";
    {
        std::ofstream out(file);
        out << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition\n}\n";
    }
    ASSERT_TRUE(win.open(QString::fromStdString(file.string())));
    EXPECT_EQ(win.w.document().filePath(), walkingFile());
    ASSERT_NE(win.w.errorDialog(), nullptr);
    EXPECT_TRUE(win.w.errorDialog()->isVisible());
    EXPECT_TRUE(win.w.errorDialog()->text().contains(QStringLiteral("broken.bvh:5:"))) << win.w.errorDialog()->text().toStdString();
}

TEST(GlMainWindowTest, CancelStopsALongLoadAndKeepsTheOldDocument) {
    Window win;
    ASSERT_TRUE(win.open(walkingFile()));
    const QString big = test::bigBvhFile();
    QSignalSpy progress(&win.w.loader(), &ui::FileLoader::progressChanged);
    win.w.openFile(big);
    ASSERT_TRUE(test::waitUntil([&] { return progress.count() > 0 || !win.w.isLoading(); }));
    auto* cancel = win.w.findChild<QPushButton*>(QStringLiteral("cancelLoad"));
    ASSERT_NE(cancel, nullptr);
    ASSERT_TRUE(cancel->isVisible());
    QTest::mouseClick(cancel, Qt::LeftButton);
    ASSERT_TRUE(test::waitUntil([&] { return !win.w.isLoading(); }));
    EXPECT_EQ(win.w.document().filePath(), walkingFile());
    EXPECT_FALSE(cancel->isVisible());
}

TEST(GlMainWindowTest, EveryRealFileOpensFramesTheFigureAndPlays) {
    Window win;
    for (const auto& path : test::realBvhFiles()) {
        SCOPED_TRACE(path.filename().string());
        ASSERT_TRUE(win.open(QString::fromStdString(path.string())));
        ASSERT_EQ(win.w.document().filePath().toStdString(), path.string()) << win.w.lastError().toStdString();
        win.w.sceneView().render();
        ui::Scene& scene = win.w.sceneView().scene();
        const QSize size = scene.viewportSize();
        int inside = 0;
        for (int j = 0; j < win.w.document().skeleton().jointCount(); ++j) {
            const QPointF p = scene.projectJoint(j);
            inside += p.x() >= 0 && p.y() >= 0 && p.x() < size.width() && p.y() < size.height();
        }
        EXPECT_EQ(inside, win.w.document().skeleton().jointCount());
        win.w.viewState().setPlaying(true);
        EXPECT_TRUE(test::waitUntil([&] { return win.w.viewState().frame() > 2; }, 10000));
        win.w.viewState().setPlaying(false);
    }
}

// The brief: "they double-click Kinema, a walking figure is already moving". A patient's file opened next
// waits at its first frame.
TEST(GlMainWindowTest, TheDemoWalksOnStartAndAFileWaitsAtItsFirstFrame) {
    Window win;
    win.w.openDemo();
    ASSERT_TRUE(test::waitUntil([&] { return !win.w.isBusy(); }));
    EXPECT_TRUE(win.w.viewState().isPlaying());
    EXPECT_TRUE(test::waitUntil([&] { return win.w.viewState().frame() > 2; }, 10000));
    ASSERT_TRUE(win.open(walkingFile()));
    EXPECT_FALSE(win.w.viewState().isPlaying());
    EXPECT_EQ(win.w.viewState().frame(), 0);
}

// Playback pauses while a file loads (rendering beside the loader slowed both) and goes on when the
// load fails: the old document is still the one shown.
TEST(GlMainWindowTest, PlaybackPausesDuringALoadAndGoesOnWhenItFails) {
    Window win;
    win.w.openDemo();
    ASSERT_TRUE(test::waitUntil([&] { return !win.w.isBusy(); }));
    ASSERT_TRUE(win.w.viewState().isPlaying());
    const auto file = test::scratchDir("ui-broken-playing") / "broken.bvh";
    std::ofstream(file) << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n";
    win.w.openFile(QString::fromStdString(file.string()));
    EXPECT_FALSE(win.w.viewState().isPlaying());
    ASSERT_TRUE(test::waitUntil([&] { return !win.w.isBusy(); }));
    EXPECT_TRUE(win.w.document().isDemo());
    EXPECT_TRUE(win.w.viewState().isPlaying());
}

TEST(GlMainWindowTest, SaveWritesTheEditedMotionToANewFile) {
    Window win;
    ASSERT_TRUE(win.open(walkingFile()));
    ui::Document& doc = win.w.document();
    const int knee = doc.analysis()->jointOf(core::ClinicalJoint::Knee, core::Side::Left);
    win.w.viewState().selectJoint(knee);
    win.w.jointEditor().field(0)->setValue(win.w.jointEditor().field(0)->value() + 10.0);
    EXPECT_TRUE(doc.isModified());
    EXPECT_TRUE(win.w.isWindowModified());
    const auto out = test::scratchDir("ui-save") / "edited.bvh";
    ASSERT_TRUE(win.w.saveEditedMotion(QString::fromStdString(out.string())));
    EXPECT_FALSE(doc.isModified());
    const io::BvhDocument saved = io::readBvhFile(out);
    EXPECT_EQ(saved.motion.frameCount(), doc.motion().frameCount());
    EXPECT_NE(saved.motion, doc.capturedMotion());
    const io::BvhDocument original = io::readBvhFile(test::realWalkingFiles().front());
    EXPECT_EQ(original.motion, doc.capturedMotion());  // the captured file is untouched
}
