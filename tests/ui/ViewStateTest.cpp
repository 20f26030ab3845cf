// The view state (frame, playback, selection, range, norm set), the playback clock, and the views that
// observe and write it without OpenGL: the timeline, the deviation table, the joint editor. The 3D view's
// side: GlMainWindowTest.cpp.

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalSpy>
#include <QSlider>
#include <QTableView>
#include <QTest>
#include <QToolButton>

#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "ui/panels/DeviationPanel.h"
#include "ui/panels/DeviationTableModel.h"
#include "ui/document/Document.h"
#include "ui/panels/JointEditor.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/NormLibrary.h"
#include "ui/document/Playback.h"
#include "ui/panels/TimelineWidget.h"
#include "ui/document/ViewState.h"

using namespace kinema;

namespace {

/// A document with the demo gait (analysed) and its view state.
struct Demo {
    ui::Document doc;
    ui::ViewState state{&doc};
    Demo() { doc.setContent(test::demoContent()); }
    int frames() const { return doc.frameCount(); }
    int joint(core::ClinicalJoint j, core::Side s) const { return doc.analysis()->jointOf(j, s); }
};

}  // namespace

TEST(ViewStateTest, TheFrameIsClampedAndEachChangeSignalsOnce) {
    Demo d;
    ASSERT_GT(d.frames(), 100);
    EXPECT_EQ(d.state.frame(), 0);
    QSignalSpy frames(&d.state, &ui::ViewState::frameChanged);
    d.state.setFrame(10);
    d.state.setFrame(10);
    ASSERT_EQ(frames.count(), 1);
    EXPECT_EQ(frames.front().front().toInt(), 10);
    d.state.setFrame(100000);
    EXPECT_EQ(d.state.frame(), d.frames() - 1);
    d.state.setFrame(d.frames() + 5);  // clamps to the same last frame: no signal
    EXPECT_EQ(frames.count(), 2);
    d.state.setFrame(-3);
    EXPECT_EQ(d.state.frame(), 0);
    EXPECT_EQ(frames.count(), 3);
    d.state.stepFrames(2);
    d.state.stepFrames(2);
    EXPECT_EQ(d.state.frame(), 4);
    d.state.stepFrames(-10);
    EXPECT_EQ(d.state.frame(), 0);
    EXPECT_EQ(frames.count(), 6);
}

TEST(ViewStateTest, WithoutADocumentEverythingStaysEmpty) {
    ui::Document doc;
    ui::ViewState state(&doc);
    QSignalSpy frames(&state, &ui::ViewState::frameChanged);
    QSignalSpy playback(&state, &ui::ViewState::playbackChanged);
    QSignalSpy ranges(&state, &ui::ViewState::rangeChanged);
    state.setFrame(12);
    state.setPlaying(true);  // nothing to play
    state.setRange({2, 8});
    state.selectJoint(3);
    EXPECT_EQ(state.frame(), 0);
    EXPECT_FALSE(state.isPlaying());
    EXPECT_TRUE(state.range().isEmpty());
    EXPECT_EQ(state.selectedJoint(), -1);
    EXPECT_EQ(frames.count() + playback.count() + ranges.count(), 0);
}

TEST(ViewStateTest, PlaybackSettersSignalOncePerChangeAndClampTheSpeed) {
    Demo d;
    QSignalSpy playback(&d.state, &ui::ViewState::playbackChanged);
    EXPECT_DOUBLE_EQ(d.state.speed(), 1.0);
    EXPECT_TRUE(d.state.loops());
    d.state.setSpeed(2.0);
    d.state.setSpeed(2.0);
    EXPECT_EQ(playback.count(), 1);
    d.state.setSpeed(9.0);
    EXPECT_DOUBLE_EQ(d.state.speed(), ui::ViewState::kMaxSpeed);
    d.state.setSpeed(0.01);
    EXPECT_DOUBLE_EQ(d.state.speed(), ui::ViewState::kMinSpeed);
    d.state.setSpeed(0.1);  // the same after clamping
    EXPECT_EQ(playback.count(), 3);
    d.state.setLoop(false);
    d.state.setLoop(false);
    EXPECT_EQ(playback.count(), 4);
    d.state.setPlaying(true);
    d.state.setPlaying(true);
    EXPECT_EQ(playback.count(), 5);
    d.state.togglePlaying();
    EXPECT_FALSE(d.state.isPlaying());
    // Playing from the last frame starts at the first.
    d.state.setFrame(d.frames() - 1);
    d.state.setPlaying(true);
    EXPECT_EQ(d.state.frame(), 0);
    // A step stops playback.
    d.state.stepFrames(1);
    EXPECT_FALSE(d.state.isPlaying());
    EXPECT_EQ(d.state.frame(), 1);
}

TEST(ViewStateTest, SelectingAJointOrADofCompletesTheOtherFromTheAnalysis) {
    Demo d;
    QSignalSpy selections(&d.state, &ui::ViewState::selectionChanged);
    const int knee = d.joint(core::ClinicalJoint::Knee, core::Side::Left);
    ASSERT_GE(knee, 0);
    d.state.selectJoint(knee);
    d.state.selectJoint(knee);
    EXPECT_EQ(selections.count(), 1);
    ASSERT_TRUE(d.state.selection().clinical.has_value());
    EXPECT_EQ(d.state.selection().clinical->joint, core::ClinicalJoint::Knee);
    EXPECT_EQ(d.state.selection().clinical->side, core::Side::Left);
    EXPECT_FALSE(d.state.selection().dof().has_value());  // a joint, not one of its DOFs

    const core::DofId hipRotation{core::ClinicalJoint::Hip, core::Side::Right, 2};
    d.state.selectDof(hipRotation);
    d.state.selectDof(hipRotation);
    EXPECT_EQ(selections.count(), 2);
    EXPECT_EQ(d.state.selectedJoint(), d.joint(core::ClinicalJoint::Hip, core::Side::Right));
    ASSERT_TRUE(d.state.selection().dof().has_value());
    EXPECT_EQ(*d.state.selection().dof(), hipRotation);

    // A joint without a clinical angle (the root) has no clinical side; one outside the skeleton is none.
    d.state.selectJoint(0);
    EXPECT_EQ(d.state.selectedJoint(), 0);
    EXPECT_FALSE(d.state.selection().clinical.has_value());
    d.state.selectJoint(d.doc.skeleton().jointCount());
    EXPECT_TRUE(d.state.selection().isEmpty());
    d.state.clearSelection();  // already none
    EXPECT_EQ(selections.count(), 4);
}

TEST(ViewStateTest, TheRangeIsClampedToTheFramesAndAnEmptyOneIsNone) {
    Demo d;
    QSignalSpy ranges(&d.state, &ui::ViewState::rangeChanged);
    EXPECT_TRUE(d.state.range().isEmpty());
    d.state.setRange({10, 20});
    d.state.setRange({10, 20});
    EXPECT_EQ(ranges.count(), 1);
    EXPECT_EQ(d.state.range().count(), 11);
    EXPECT_TRUE(d.state.range().contains(20));
    EXPECT_FALSE(d.state.range().contains(21));
    d.state.setRange({-5, 1000000});
    EXPECT_EQ(d.state.range().first, 0);
    EXPECT_EQ(d.state.range().last, d.frames() - 1);
    d.state.setRange({30, 20});  // empty: none
    EXPECT_TRUE(d.state.range().isEmpty());
    d.state.clearRange();
    EXPECT_EQ(ranges.count(), 3);
}

TEST(ViewStateTest, TheNormSetChangesOncePerSet) {
    Demo d;
    QSignalSpy norms(&d.state, &ui::ViewState::normSetChanged);
    d.state.setNormSet(ui::findNormSet(QStringLiteral("zhao2012")));
    d.state.setNormSet(ui::findNormSet(QStringLiteral("zhao2012")));
    ASSERT_TRUE(d.state.normSet());
    EXPECT_EQ(d.state.normSet()->id, "zhao2012");
    d.state.setNormSet(ui::defaultNormSet());
    EXPECT_EQ(norms.count(), 2);
}

// A new motion: first frame, nothing selected, no range, stopped; each signal once, the selection before the
// frame (a view following the selection never holds a joint of the old skeleton while the frame moves).
// The user's speed, loop and norm set stay.
TEST(ViewStateTest, ANewContentResetsFrameSelectionRangeAndPlayback) {
    Demo d;
    d.state.setNormSet(ui::findNormSet(QStringLiteral("zhao2012")));
    d.state.setSpeed(0.5);
    d.state.setLoop(false);
    d.state.setFrame(50);
    d.state.selectJoint(d.joint(core::ClinicalJoint::Knee, core::Side::Right));
    d.state.setRange({40, 60});
    d.state.setPlaying(true);
    std::vector<std::string> order;
    QObject::connect(&d.state, &ui::ViewState::selectionChanged, [&] { order.push_back("selection"); });
    QObject::connect(&d.state, &ui::ViewState::rangeChanged, [&] { order.push_back("range"); });
    QObject::connect(&d.state, &ui::ViewState::playbackChanged, [&] { order.push_back("playback"); });
    QObject::connect(&d.state, &ui::ViewState::frameChanged, [&] { order.push_back("frame"); });
    QSignalSpy norms(&d.state, &ui::ViewState::normSetChanged);

    d.doc.setContent(test::demoContent());
    EXPECT_EQ(order, (std::vector<std::string>{"selection", "range", "playback", "frame"}));
    EXPECT_EQ(d.state.frame(), 0);
    EXPECT_TRUE(d.state.selection().isEmpty());
    EXPECT_TRUE(d.state.range().isEmpty());
    EXPECT_FALSE(d.state.isPlaying());
    EXPECT_DOUBLE_EQ(d.state.speed(), 0.5);
    EXPECT_FALSE(d.state.loops());
    EXPECT_EQ(d.state.normSet()->id, "zhao2012");
    EXPECT_EQ(norms.count(), 0);

    // Nothing to reset: no signal.
    order.clear();
    d.doc.setContent(test::demoContent());
    EXPECT_TRUE(order.empty());
}

TEST(PlaybackTest, PlaysOnTheWallClockAndStopsAtTheEndWithoutLoop) {
    Demo d;
    ui::Playback playback(&d.state);
    EXPECT_FALSE(playback.isRunning());
    d.state.setPlaying(true);
    EXPECT_TRUE(playback.isRunning());
    ASSERT_TRUE(test::waitUntil([&] { return d.state.frame() > 3; }, 5000));
    d.state.setPlaying(false);
    EXPECT_FALSE(playback.isRunning());
    const int stopped = d.state.frame();
    QTest::qWait(60);
    EXPECT_EQ(d.state.frame(), stopped);

    d.state.setLoop(false);
    d.state.setSpeed(4.0);
    d.state.setFrame(d.frames() - 20);
    d.state.setPlaying(true);
    ASSERT_TRUE(test::waitUntil([&] { return !d.state.isPlaying(); }, 5000));
    EXPECT_EQ(d.state.frame(), d.frames() - 1);
    EXPECT_FALSE(playback.isRunning());
}

// A frame set by another view while playing (the slider, a table click) is where playback goes on from.
TEST(PlaybackTest, GoesOnFromAFrameSetWhilePlaying) {
    Demo d;
    ui::Playback playback(&d.state);
    d.state.setSpeed(0.1);  // 6 frames a second at 60 fps
    d.state.setPlaying(true);
    ASSERT_TRUE(test::waitUntil([&] { return d.state.frame() >= 1; }, 5000));
    const int target = d.frames() / 2;
    d.state.setFrame(target);
    QTest::qWait(100);
    EXPECT_TRUE(d.state.isPlaying());
    EXPECT_GE(d.state.frame(), target);
    EXPECT_LE(d.state.frame(), target + 10);  // not back at the start, and not far on (a busy machine may be slow)
}

TEST(TimelineTest, ItsControlsSetTheViewStateAndItShowsIt) {
    Demo d;
    ui::TimelineWidget timeline(&d.state);
    QSlider& slider = timeline.slider();
    EXPECT_EQ(slider.maximum(), d.frames() - 1);
    slider.setValue(30);
    EXPECT_EQ(d.state.frame(), 30);
    d.state.setFrame(40);
    EXPECT_EQ(slider.value(), 40);
    EXPECT_TRUE(timeline.frameText().startsWith(QStringLiteral("frame 41 / %1").arg(d.frames())))
        << timeline.frameText().toStdString();
    auto* forward = timeline.findChild<QToolButton*>(QStringLiteral("stepForward"));
    auto* back = timeline.findChild<QToolButton*>(QStringLiteral("stepBack"));
    ASSERT_TRUE(forward && back);
    QTest::mouseClick(&timeline.playButton(), Qt::LeftButton);
    EXPECT_TRUE(d.state.isPlaying());
    QTest::mouseClick(forward, Qt::LeftButton);
    EXPECT_FALSE(d.state.isPlaying());
    EXPECT_EQ(d.state.frame(), 41);
    QTest::mouseClick(back, Qt::LeftButton);
    QTest::mouseClick(back, Qt::LeftButton);
    EXPECT_EQ(d.state.frame(), 39);
    timeline.loopBox().setChecked(false);
    EXPECT_FALSE(d.state.loops());
    d.state.setLoop(true);
    EXPECT_TRUE(timeline.loopBox().isChecked());
    timeline.speedChooser().setCurrentIndex(timeline.speedChooser().findData(2.0));
    EXPECT_DOUBLE_EQ(d.state.speed(), 2.0);
    d.state.setSpeed(0.25);
    EXPECT_DOUBLE_EQ(timeline.speedChooser().currentData().toDouble(), 0.25);
    // A new motion: the slider's range and the frame follow.
    d.state.setFrame(100);
    d.doc.setContent(test::demoContent());
    EXPECT_EQ(slider.value(), 0);
    EXPECT_EQ(slider.maximum(), d.frames() - 1);
}

// Picking a joint in the table selects it in the view state; the editor follows, and the table follows a
// joint selected elsewhere (the 3D view).
TEST(ViewStateViewsTest, PickingInTheTableSelectsInTheViewStateAndTheEditorFollows) {
    Demo d;
    ui::DeviationPanel panel(&d.state);
    ui::JointEditor editor(&d.doc, &d.state);
    panel.setAnalysis(d.doc.analysis());
    panel.resize(900, 400);
    panel.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
    d.state.setPlaying(true);

    QTableView& view = panel.view();
    const QModelIndex proxy = view.model()->index(2, ui::DeviationTableModel::kFirstDofColumn);
    const QModelIndex source = panel.model().index(2, ui::DeviationTableModel::kFirstDofColumn);
    const auto dof = panel.model().dofAt(source);
    const auto worst = panel.model().worstFrameAt(source);
    ASSERT_TRUE(dof && worst);
    view.scrollTo(proxy);
    QTest::mouseClick(view.viewport(), Qt::LeftButton, {}, view.visualRect(proxy).center());
    ASSERT_TRUE(d.state.selection().dof().has_value());
    EXPECT_EQ(*d.state.selection().dof(), *dof);
    const int joint = d.joint(dof->joint, dof->side);
    EXPECT_EQ(d.state.selectedJoint(), joint);
    EXPECT_EQ(d.state.frame(), *worst);
    EXPECT_FALSE(d.state.isPlaying());
    EXPECT_EQ(editor.joint(), joint);
    EXPECT_TRUE(editor.isClinical());

    // Selected elsewhere (as a click in the 3D view does): the table's row and the editor follow.
    const int elbow = d.joint(core::ClinicalJoint::Elbow, core::Side::Right);
    d.state.selectJoint(elbow);
    EXPECT_EQ(editor.joint(), elbow);
    const auto row = panel.selectedJointRow();
    ASSERT_TRUE(row.has_value());
    EXPECT_EQ(row->first, core::ClinicalJoint::Elbow);
    EXPECT_EQ(row->second, core::Side::Right);
    // A new analysis (the table's rows rebuilt) keeps the row selected.
    panel.setAnalysis(d.doc.analysis());
    EXPECT_TRUE(panel.selectedJointRow().has_value());
    d.state.clearSelection();
    EXPECT_FALSE(panel.selectedJointRow().has_value());
    EXPECT_EQ(editor.joint(), -1);
}

TEST(ViewStateViewsTest, TheEditorFollowsTheFrame) {
    Demo d;
    ui::JointEditor editor(&d.doc, &d.state);
    const int knee = d.joint(core::ClinicalJoint::Knee, core::Side::Left);
    d.state.selectJoint(knee);
    ASSERT_EQ(editor.fieldCount(), 3);
    const double atZero = editor.field(0)->value();
    d.state.setFrame(d.frames() / 3);
    const double later = editor.field(0)->value();
    EXPECT_NE(atZero, later);  // the knee bends over a gait cycle
    const auto& a = *d.doc.analysis();
    EXPECT_NEAR(later, a.angles().value(static_cast<std::size_t>(d.frames() / 3),
                                        core::angleColumn(core::ClinicalJoint::Knee, core::Side::Left, 0)),
                0.051);
}

TEST(ViewStateViewsTest, TheNormChooserShowsAndSetsTheViewStatesNormSet) {
    Demo d;
    d.state.setNormSet(ui::defaultNormSet());
    ui::DeviationPanel panel(&d.state);
    QComboBox& chooser = panel.normChooser();
    EXPECT_EQ(chooser.currentData().toString().toStdString(), d.state.normSet()->id);
    d.state.setNormSet(ui::findNormSet(QStringLiteral("zhao2012")));
    EXPECT_EQ(chooser.currentData().toString(), QStringLiteral("zhao2012"));
    chooser.setCurrentIndex(chooser.findData(QString::fromStdString(ui::defaultNormSet()->id)));
    EXPECT_EQ(d.state.normSet()->id, ui::defaultNormSet()->id);
}
