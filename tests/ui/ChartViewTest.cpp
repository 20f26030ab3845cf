// The joint-angle chart with real mouse events (QTest::mouseMove carries no buttons: QMouseEvents are
// sent): lanes follow the selection, a click on a curve selects it and moves the frame, the wheel zooms,
// and Bézier editing of a capture's curve: dragging a key changes the curve, the motion and the angle there,
// in one undo step that undo takes back exactly, and frames beyond the keys' segments keep their values; Esc cancels a drag and leaves no undo step; Ctrl-click adds
// a key without changing the curve; box select + Delete.

#include <cmath>

#include <QApplication>
#include <QMouseEvent>
#include <QTest>
#include <QUndoStack>
#include <QWheelEvent>
#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "io/Bvh.h"
#include "io/CurveSetFile.h"
#include "support/TestData.h"
#include "ui/chart/ChartView.h"
#include "ui/document/AnalysisUpdater.h"
#include "ui/document/Document.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/NormLibrary.h"
#include "ui/document/SetDofCurveCommand.h"
#include "ui/document/ViewState.h"

using namespace kinema;

namespace {

using test::sendMouse;

void press(QWidget& w, QPointF at, Qt::KeyboardModifiers m = Qt::NoModifier) {
    sendMouse(w, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton, m);
}
void moveHeld(QWidget& w, QPointF at, Qt::KeyboardModifiers m = Qt::NoModifier) {
    sendMouse(w, QEvent::MouseMove, at, Qt::NoButton, Qt::LeftButton, m);
}
void release(QWidget& w, QPointF at, Qt::KeyboardModifiers m = Qt::NoModifier) {
    sendMouse(w, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton, m);
}

/// The normal demo with its analysis, a view state, the analysis kept current and the chart, shown. As a
/// capture (`asCapture`) its curve set is left out: the motion is then edited as a BVH file's would be.
struct ChartFixture {
    ui::Document doc;
    ui::ViewState view{&doc};
    ui::AnalysisUpdater updater{&doc};
    ui::ChartView chart{&doc, &view};
    explicit ChartFixture(bool asCapture = true) {
        view.setNormSet(ui::defaultNormSet());
        updater.setNormSet(ui::defaultNormSet());
        auto content = test::demoContent();
        if (asCapture) content->gaitSet.reset();
        doc.setContent(std::move(content));
        chart.resize(1200, 700);
        chart.show();
    }
    bool analysisCurrent() {
        return test::waitUntil([&] { return doc.analysisIsCurrent() && !updater.isBusy(); });
    }
    int laneOf(core::ClinicalJoint joint, int slot) const {
        const auto lanes = chart.lanes();
        for (std::size_t i = 0; i < lanes.size(); ++i)
            if (lanes[i].joint == joint && lanes[i].slot == slot) return static_cast<int>(i);
        return -1;
    }
    /// Starts editing the left knee's flexion over the whole clip.
    void editLeftKnee() {
        view.selectDof({core::ClinicalJoint::Knee, core::Side::Left, 0});
        ASSERT_TRUE(chart.startEditing()) << chart.lastMessage().toStdString();
        ASSERT_TRUE(chart.editedCurve());
        ASSERT_GE(chart.editedCurve()->size(), 4u);
    }
    /// The key of the edited curve nearest to the middle of the clip, and where it is drawn.
    std::pair<std::size_t, QPointF> middleKey() const {
        const auto& keys = chart.editedCurve()->keys();
        const double mid = 0.5 * (chart.viewStart() + chart.viewEnd());
        std::size_t best = 1;
        for (std::size_t i = 1; i + 1 < keys.size(); ++i)
            if (std::abs(keys[i].time - mid) < std::abs(keys[best].time - mid)) best = i;
        const int lane = laneOf(core::ClinicalJoint::Knee, 0);
        return {best, chart.toPixel(lane, keys[best].time, keys[best].value)};
    }
};

TEST(ChartViewTest, LanesAreThePapersFiveJointsOrTheSelectedJointsThreeDofs) {
    ChartFixture f;
    const auto five = f.chart.lanes();
    ASSERT_EQ(five.size(), 5u);
    EXPECT_EQ(five[0].joint, core::ClinicalJoint::Hip);
    EXPECT_EQ(five[4].joint, core::ClinicalJoint::Elbow);
    for (const auto& l : five) EXPECT_EQ(l.slot, 0);
    f.view.selectDof({core::ClinicalJoint::Ankle, core::Side::Right, 1});
    const auto three = f.chart.lanes();
    ASSERT_EQ(three.size(), 3u);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(three[static_cast<std::size_t>(i)].joint, core::ClinicalJoint::Ankle);
        EXPECT_EQ(three[static_cast<std::size_t>(i)].slot, i);
    }
}

TEST(ChartViewTest, AClickOnACurveSelectsItsDofAndMovesTheFrame) {
    ChartFixture f;
    const auto analysis = f.doc.analysis();
    ASSERT_TRUE(analysis);
    const int lane = f.laneOf(core::ClinicalJoint::Knee, 0);
    ASSERT_GE(lane, 0);
    // A frame where the right knee is drawn far from the left one, so the click is unambiguous.
    const double dt = f.doc.frameTimeSeconds();
    int frame = -1;
    for (int fr = 10; fr < f.doc.frameCount() - 10 && frame < 0; ++fr) {
        const double l = analysis->angles().value(static_cast<std::size_t>(fr), {core::ClinicalJoint::Knee, core::Side::Left, 0});
        const double r = analysis->angles().value(static_cast<std::size_t>(fr), {core::ClinicalJoint::Knee, core::Side::Right, 0});
        if (std::abs(f.chart.toPixel(lane, 0, l).y() - f.chart.toPixel(lane, 0, r).y()) > 30.0) frame = fr;
    }
    ASSERT_GE(frame, 0);
    const double value = analysis->angles().value(static_cast<std::size_t>(frame), {core::ClinicalJoint::Knee, core::Side::Right, 0});
    const QPointF at = f.chart.toPixel(lane, frame * dt, value);
    press(f.chart, at);
    release(f.chart, at);
    EXPECT_NEAR(f.view.frame(), frame, 1);
    const auto dof = f.view.selection().dof();
    ASSERT_TRUE(dof);
    EXPECT_EQ(dof->joint, core::ClinicalJoint::Knee);
    EXPECT_EQ(dof->side, core::Side::Right);
    EXPECT_EQ(dof->slot, 0);
    // The selected joint's three DOFs are the lanes now.
    EXPECT_EQ(f.chart.lanes().size(), 3u);
}

TEST(ChartViewTest, TheWheelZoomsAroundThePointerAndHomeShowsAll) {
    ChartFixture f;
    const double clip = (f.doc.frameCount() - 1) * f.doc.frameTimeSeconds();
    EXPECT_NEAR(f.chart.viewStart(), 0.0, 1e-12);
    EXPECT_NEAR(f.chart.viewEnd(), clip, 1e-12);
    const QRectF r = f.chart.plotRect(0);
    const QPointF at(r.left() + 0.25 * r.width(), r.center().y());
    const double t = f.chart.secondsAt(at.x());
    QWheelEvent wheel(at, f.chart.mapToGlobal(at.toPoint()), QPoint(), QPoint(0, 240), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(&f.chart, &wheel);
    EXPECT_LT(f.chart.viewEnd() - f.chart.viewStart(), 0.7 * clip);
    EXPECT_NEAR(f.chart.secondsAt(at.x()), t, 1e-9);  // the time under the pointer stays there
    QTest::keyClick(&f.chart, Qt::Key_Home);
    EXPECT_NEAR(f.chart.viewStart(), 0.0, 1e-12);
    EXPECT_NEAR(f.chart.viewEnd(), clip, 1e-12);
}

TEST(ChartViewTest, DraggingAKeyChangesTheCurveTheMotionAndTheAngleAndUndoRestoresThem) {
    ChartFixture f;
    ASSERT_TRUE(f.analysisCurrent());
    f.editLeftKnee();
    const core::Motion captured = f.doc.motion();
    const double dt = f.doc.frameTimeSeconds();
    const core::Curve fitted = *f.chart.editedCurve();
    std::vector<double> angleBefore;
    for (std::size_t fr = 0; fr < captured.frameCount(); ++fr)
        angleBefore.push_back(f.doc.analysis()->angles().value(fr, {core::ClinicalJoint::Knee, core::Side::Left, 0}));
    const auto [index, at] = f.middleKey();
    const core::Key key = f.chart.editedCurve()->keys()[index];
    const int lane = f.laneOf(core::ClinicalJoint::Knee, 0);
    // Down by 15 degrees, in three moves of one drag.
    const double y15 = f.chart.toPixel(lane, key.time, key.value - 15.0).y();
    press(f.chart, at);
    for (int step = 1; step <= 3; ++step) moveHeld(f.chart, QPointF(at.x(), at.y() + (y15 - at.y()) * step / 3.0));
    EXPECT_EQ(f.doc.undoStack()->count(), 0);  // a live preview until the release
    EXPECT_NE(f.doc.motion(), captured);       // that the body already shows
    release(f.chart, QPointF(at.x(), y15));
    EXPECT_EQ(f.doc.undoStack()->count(), 1);
    const core::Key moved = f.chart.editedCurve()->keys()[index];
    EXPECT_NEAR(moved.value, key.value - 15.0, 0.05);
    EXPECT_NEAR(moved.time, key.time, 1e-9);
    EXPECT_NE(f.doc.motion(), captured);
    ASSERT_TRUE(f.analysisCurrent());
    // The analysis reads the angle as it was plus what the keys changed, at the key's frame.
    const auto frame = static_cast<std::size_t>(std::lround(key.time / dt));
    const core::DofId knee{core::ClinicalJoint::Knee, core::Side::Left, 0};
    const double angle = f.doc.analysis()->angles().value(frame, knee);
    EXPECT_NEAR(angle, angleBefore[frame] + f.chart.editedCurve()->evaluate(frame * dt) - fitted.evaluate(frame * dt), 1e-6);
    EXPECT_NEAR(angle, key.value - 15.0, 1.0);
    // Frames beyond the neighbouring keys' segments keep their channels bit for bit.
    const auto& keys = fitted.keys();
    const double from = keys[index >= 2 ? index - 2 : 0].time, to = keys[std::min(index + 2, keys.size() - 1)].time;
    std::size_t untouched = 0;
    for (std::size_t fr = 0; fr < captured.frameCount(); ++fr) {
        if (fr * dt >= from - dt && fr * dt <= to + dt) continue;
        for (std::size_t c = 0; c < captured.channelCount(); ++c)
            ASSERT_EQ(f.doc.motion().frame(fr)[c], captured.frame(fr)[c]) << "frame " << fr << " channel " << c;
        ++untouched;
    }
    EXPECT_GT(untouched, captured.frameCount() / 2);
    // Undo ends the editing (the keys no longer describe the motion) and restores the motion exactly.
    f.doc.undoStack()->undo();
    EXPECT_EQ(f.doc.motion(), captured);
    EXPECT_FALSE(f.chart.isEditing());
}

TEST(ChartViewTest, EscCancelsADragAndLeavesNoUndoStep) {
    ChartFixture f;
    ASSERT_TRUE(f.analysisCurrent());
    f.editLeftKnee();
    const core::Motion captured = f.doc.motion();
    const core::Curve curve = *f.chart.editedCurve();
    const auto [index, at] = f.middleKey();
    press(f.chart, at);
    moveHeld(f.chart, QPointF(at.x() + 20.0, at.y() + 40.0));
    EXPECT_NE(f.doc.motion(), captured);
    QTest::keyClick(&f.chart, Qt::Key_Escape);
    release(f.chart, QPointF(at.x() + 20.0, at.y() + 40.0));
    EXPECT_EQ(f.doc.undoStack()->count(), 0);
    EXPECT_EQ(f.doc.motion(), captured);
    ASSERT_TRUE(f.chart.isEditing());
    EXPECT_EQ(f.chart.editedCurve()->keys()[index].value, curve.keys()[index].value);
}

TEST(ChartViewTest, CtrlClickAddsAKeyWithoutChangingTheCurve) {
    ChartFixture f;
    ASSERT_TRUE(f.analysisCurrent());
    f.editLeftKnee();
    const core::Curve before = *f.chart.editedCurve();
    // Between the two keys farthest apart, so that the click is on the curve and far from a key.
    const auto& keys = before.keys();
    std::size_t gap = 0;
    for (std::size_t i = 0; i + 1 < keys.size(); ++i)
        if (keys[i + 1].time - keys[i].time > keys[gap + 1].time - keys[gap].time) gap = i;
    const double t = 0.5 * (keys[gap].time + keys[gap + 1].time);
    const int lane = f.laneOf(core::ClinicalJoint::Knee, 0);
    const QPointF at = f.chart.toPixel(lane, t, before.evaluate(t));
    press(f.chart, at, Qt::ControlModifier);
    release(f.chart, at, Qt::ControlModifier);
    const core::Curve after = *f.chart.editedCurve();
    EXPECT_EQ(after.size(), before.size() + 1);
    const auto [lo, hi] = before.domain();
    double worst = 0.0;
    for (int i = 0; i <= 2000; ++i) {
        const double x = lo + (hi - lo) * i / 2000.0;
        worst = std::max(worst, std::abs(after.evaluate(x) - before.evaluate(x)));
    }
    EXPECT_LE(worst, 1e-9);
    EXPECT_EQ(f.doc.undoStack()->count(), 0);  // the motion did not change
}

TEST(ChartViewTest, BoxSelectThenDeleteRemovesTheKeysInOneUndoStep) {
    ChartFixture f;
    ASSERT_TRUE(f.analysisCurrent());
    f.editLeftKnee();
    const core::Motion captured = f.doc.motion();
    const core::Curve before = *f.chart.editedCurve();
    const int lane = f.laneOf(core::ClinicalJoint::Knee, 0);
    const QRectF plot = f.chart.plotRect(lane);
    // A box over the times of keys 1 and 2 (not 0 and 3), the lane's whole height.
    const auto& keys = before.keys();
    const double x0 = f.chart.toPixel(lane, 0.5 * (keys[0].time + keys[1].time), 0).x();
    const double x1 = f.chart.toPixel(lane, 0.5 * (keys[2].time + keys[3].time), 0).x();
    press(f.chart, QPointF(x0, plot.top() + 1.0));
    moveHeld(f.chart, QPointF(x1, plot.bottom() - 1.0));
    release(f.chart, QPointF(x1, plot.bottom() - 1.0));
    EXPECT_EQ(f.chart.selectedKeys(), (std::set<std::size_t>{1, 2}));
    QTest::keyClick(&f.chart, Qt::Key_Delete);
    EXPECT_EQ(f.chart.editedCurve()->size(), before.size() - 2);
    EXPECT_EQ(f.doc.undoStack()->count(), 1);
    EXPECT_NE(f.doc.motion(), captured);
    f.doc.undoStack()->undo();
    EXPECT_EQ(f.doc.motion(), captured);
}

TEST(ChartViewTest, EditingNeedsAChosenJointAndSaysSo) {
    ChartFixture f;
    ASSERT_TRUE(f.analysisCurrent());
    EXPECT_FALSE(f.chart.startEditing());
    EXPECT_TRUE(f.chart.lastMessage().contains(QStringLiteral("Choose a joint")));
    EXPECT_FALSE(f.chart.isEditing());
}

}  // namespace

namespace {

// The demo gaits are made from curve sets: on them the chart edits the set's curve (over the gait cycle, its
// keys shown in every cycle), the whole gait is baked again, and undo restores the set with the motion.
TEST(ChartViewTest, OnADemoTheSetsCurveIsEditedInEveryCycleAndUndoRestoresTheSetAndTheMotion) {
    ChartFixture f(false);
    ASSERT_TRUE(f.analysisCurrent());
    ASSERT_TRUE(f.doc.gaitSet());
    const core::Motion made = f.doc.motion();
    const auto setBefore = f.doc.gaitSet();
    f.view.selectDof({core::ClinicalJoint::Knee, core::Side::Left, 0});
    ASSERT_TRUE(f.chart.startEditing()) << f.chart.lastMessage().toStdString();
    ASSERT_EQ(f.chart.editedCurve()->timeBase(), core::TimeBase::GaitCyclePercent);
    // The swing peak, in the second cycle on screen.
    const core::Curve before = *f.chart.editedCurve();
    std::size_t peak = 0;
    for (std::size_t i = 0; i < before.size(); ++i)
        if (before.keys()[i].value > before.keys()[peak].value) peak = i;
    const core::Key key = before.keys()[peak];
    const double cycle = f.doc.gaitCycleSeconds();
    const double t = (1.0 + key.time / 100.0) * cycle;
    const int lane = f.laneOf(core::ClinicalJoint::Knee, 0);
    const QPointF at = f.chart.toPixel(lane, t, key.value);
    const QPointF to = f.chart.toPixel(lane, t, key.value - 20.0);
    press(f.chart, at);
    moveHeld(f.chart, QPointF(at.x(), 0.5 * (at.y() + to.y())));
    moveHeld(f.chart, to);
    release(f.chart, to);
    ASSERT_EQ(f.doc.undoStack()->count(), 1);
    const core::CurveEntry* edited = f.doc.gaitSet()->find("knee", "left", "flexion");
    ASSERT_TRUE(edited);
    EXPECT_TRUE(edited->edited);
    EXPECT_NEAR(edited->curve.keys()[peak].value, key.value - 20.0, 0.1);
    ASSERT_TRUE(f.analysisCurrent());
    // Every cycle's swing peak is lower, on both sides (the set's knee curve drives both).
    const double dt = f.doc.frameTimeSeconds();
    const auto cycleFrames = static_cast<std::size_t>(std::lround(cycle / dt));
    const auto peakFrame = static_cast<std::size_t>(std::lround(key.time / 100.0 * cycle / dt));
    const auto& angles = f.doc.analysis()->angles();
    for (std::size_t c = 0; c < 4; ++c) {
        const std::size_t fl = peakFrame + c * cycleFrames, fr = fl + cycleFrames / 2;
        if (fl < angles.frameCount()) {
            EXPECT_NEAR(angles.value(fl, {core::ClinicalJoint::Knee, core::Side::Left, 0}), key.value - 20.0, 1.5) << "cycle " << c;
        }
        if (fr < angles.frameCount()) {
            EXPECT_NEAR(angles.value(fr, {core::ClinicalJoint::Knee, core::Side::Right, 0}), key.value - 20.0, 1.5) << "cycle " << c;
        }
    }
    // Undo: the set and the motion as made; the editing goes on with the set's keys.
    f.doc.undoStack()->undo();
    EXPECT_EQ(f.doc.motion(), made);
    EXPECT_EQ(f.doc.gaitSet(), setBefore);
    ASSERT_TRUE(f.chart.isEditing());
    EXPECT_EQ(f.chart.editedCurve()->keys()[peak].value, key.value);
    f.doc.undoStack()->redo();
    EXPECT_NEAR(f.chart.editedCurve()->keys()[peak].value, key.value - 20.0, 0.1);
}

}  // namespace

namespace {

// The teaching round trip: edit a demo's knee in the chart, save the curve set and the edited motion,
// open both again: the same angles.
TEST(ChartViewTest, AnEditedDemoSavedAsCurveSetAndAsBvhOpensAgainWithTheSameAngles) {
    ChartFixture f(false);
    ASSERT_TRUE(f.analysisCurrent());
    f.view.selectDof({core::ClinicalJoint::Knee, core::Side::Left, 0});
    ASSERT_TRUE(f.chart.startEditing());
    const core::Curve before = *f.chart.editedCurve();
    std::size_t peak = 0;
    for (std::size_t i = 0; i < before.size(); ++i)
        if (before.keys()[i].value > before.keys()[peak].value) peak = i;
    f.chart.setFocus();
    // Select the peak by a click in the first cycle, then lower it with the arrow keys: 10 x 1 degree.
    const int lane = f.laneOf(core::ClinicalJoint::Knee, 0);
    const double t = before.keys()[peak].time / 100.0 * f.doc.gaitCycleSeconds();
    const QPointF at = f.chart.toPixel(lane, t, before.keys()[peak].value);
    press(f.chart, at);
    release(f.chart, at);
    ASSERT_EQ(f.chart.selectedKeys(), std::set<std::size_t>{peak});
    for (int i = 0; i < 10; ++i) QTest::keyClick(&f.chart, Qt::Key_Down);
    EXPECT_EQ(f.doc.undoStack()->count(), 10);
    EXPECT_NEAR(f.chart.editedCurve()->keys()[peak].value, before.keys()[peak].value - 10.0, 1e-9);
    ASSERT_TRUE(f.analysisCurrent());

    const auto dir = test::scratchDir("ui-chart-roundtrip");
    const auto cset = dir / "stiffer.cset";
    const auto bvh = dir / "stiffer.bvh";
    io::writeCurveSet(cset, *f.doc.gaitSet());
    io::writeBvhFile(bvh, f.doc.skeleton(), f.doc.motion());
    for (const auto& file : {cset, bvh}) {
        std::unique_ptr<ui::DocumentContent> reopened = test::loadedContent(QString::fromStdString(file.string()));
        ASSERT_TRUE(reopened);
        EXPECT_EQ(reopened->gaitSet != nullptr, file == cset);
        const ui::AnalysisResult analysis = ui::MotionAnalysis::create(reopened->bvh.skeleton, *reopened->effective,
                                                                       *reopened->poses, ui::defaultNormSet());
        ASSERT_TRUE(analysis.analysis) << analysis.error;
        const auto& a = analysis.analysis->angles();
        const auto& b = f.doc.analysis()->angles();
        ASSERT_EQ(a.frameCount(), b.frameCount());
        for (std::size_t fr = 0; fr < a.frameCount(); ++fr)
            for (core::Side side : {core::Side::Left, core::Side::Right})
                ASSERT_NEAR(a.value(fr, {core::ClinicalJoint::Knee, side, 0}), b.value(fr, {core::ClinicalJoint::Knee, side, 0}),
                            1e-4)
                    << file << " frame " << fr;
    }
}

}  // namespace

namespace {

TEST(ChartViewTest, HandleTypesAndTypedKeyValuesAreOneUndoStepEach) {
    ChartFixture f;
    ASSERT_TRUE(f.analysisCurrent());
    f.editLeftKnee();
    const core::Motion captured = f.doc.motion();
    // The key with the steepest slope (a turning point's key is flat already: making it Flat changes
    // nothing, and no undo step is made for it).
    const core::Curve& curve = *f.chart.editedCurve();
    std::size_t index = 1;
    for (std::size_t i = 1; i + 1 < curve.size(); ++i)
        if (std::abs(curve.keySlopes(i).second) > std::abs(curve.keySlopes(index).second)) index = i;
    ASSERT_GT(std::abs(curve.keySlopes(index).second), 1.0);
    const int lane = f.laneOf(core::ClinicalJoint::Knee, 0);
    const QPointF at = f.chart.toPixel(lane, curve.keys()[index].time, curve.keys()[index].value);
    press(f.chart, at);
    release(f.chart, at);
    ASSERT_EQ(f.chart.selectedKeys(), std::set<std::size_t>{index});
    const core::Key key = f.chart.editedCurve()->keys()[index];
    f.chart.setSelectedHandleType(core::HandleType::Flat);
    EXPECT_EQ(f.chart.editedCurve()->keys()[index].handleType, core::HandleType::Flat);
    EXPECT_EQ(f.chart.editedCurve()->keySlopes(index), (std::pair<double, double>{0.0, 0.0}));
    EXPECT_EQ(f.doc.undoStack()->count(), 1);
    ASSERT_TRUE(f.chart.setSelectedKey(key.time, key.value + 7.5));
    EXPECT_NEAR(f.chart.editedCurve()->keys()[index].value, key.value + 7.5, 1e-12);
    EXPECT_EQ(f.doc.undoStack()->count(), 2);
    EXPECT_NE(f.doc.motion(), captured);
    f.doc.undoStack()->undo();
    f.doc.undoStack()->undo();
    EXPECT_EQ(f.doc.motion(), captured);
}

}  // namespace

namespace {

// The chart draws its lanes once into a layer and redraws them when what they show changes: another norm
// set (a new analysis, perhaps where the old one was in memory), an edit, its undo.
TEST(ChartViewTest, TheDrawnLanesFollowTheNormSetAndTheEdits) {
    ChartFixture f;
    ASSERT_TRUE(f.analysisCurrent());
    auto grab = [&] {
        QImage image(f.chart.size(), QImage::Format_ARGB32_Premultiplied);
        f.chart.render(&image);
        return image;
    };
    const QImage aaos = grab();
    EXPECT_EQ(grab(), aaos);  // nothing changed: the same picture
    const auto zhao = ui::findNormSet(QStringLiteral("zhao2012"));
    ASSERT_TRUE(zhao);
    f.view.setNormSet(zhao);
    f.updater.setNormSet(zhao);
    ASSERT_TRUE(f.analysisCurrent());
    const QImage other = grab();
    EXPECT_NE(other, aaos);
    f.editLeftKnee();
    f.chart.stopEditing();
    f.view.clearSelection();
    const QImage beforeEdit = grab();
    f.doc.undoStack()->push(new ui::SetDofCurveCommand(&f.doc, {core::ClinicalJoint::Knee, core::Side::Left, 0}, 50,
                                                       std::vector<double>(30, 5.0), QStringLiteral("flat knee")));
    ASSERT_TRUE(f.analysisCurrent());
    EXPECT_NE(grab(), beforeEdit);
    f.doc.undoStack()->undo();
    ASSERT_TRUE(f.analysisCurrent());
    EXPECT_EQ(grab(), beforeEdit);
}

}  // namespace

namespace {

// The limping demo has a hip flexion curve per side: copying the left onto the right, half a cycle later,
// makes both hips move alike (the limp is gone), in one undo step that brings it back.
TEST(ChartViewTest, CopyLeftToRightMakesTheRightHipTheLeftsHalfACycleLater) {
    ui::Document doc;
    ui::ViewState view(&doc);
    ui::AnalysisUpdater updater(&doc);
    view.setNormSet(ui::defaultNormSet());
    updater.setNormSet(ui::defaultNormSet());
    doc.setContent(test::loadedContent(QStringLiteral("demo:limp-right-hip")));
    ui::ChartView chart(&doc, &view);
    ASSERT_TRUE(test::waitUntil([&] { return doc.analysisIsCurrent() && !updater.isBusy(); }));
    const core::Motion made = doc.motion();
    view.selectDof({core::ClinicalJoint::Hip, core::Side::Right, 0});
    ASSERT_TRUE(chart.startEditing()) << chart.lastMessage().toStdString();
    ASSERT_TRUE(chart.canCopyLeftToRight());
    ASSERT_TRUE(chart.copyLeftToRight());
    EXPECT_EQ(doc.undoStack()->count(), 1);
    ASSERT_TRUE(test::waitUntil([&] { return doc.analysisIsCurrent() && !updater.isBusy(); }));
    const auto& a = doc.analysis()->angles();
    const auto half = static_cast<std::size_t>(std::lround(0.5 * doc.gaitCycleSeconds() / doc.frameTimeSeconds()));
    double worst = 0.0;
    for (std::size_t f = 0; f + half < a.frameCount(); ++f)
        worst = std::max(worst, std::abs(a.value(f + half, {core::ClinicalJoint::Hip, core::Side::Right, 0}) -
                                         a.value(f, {core::ClinicalJoint::Hip, core::Side::Left, 0})));
    EXPECT_LT(worst, 0.01);
    doc.undoStack()->undo();
    EXPECT_EQ(doc.motion(), made);
    // A curve both sides share cannot be copied.
    view.selectDof({core::ClinicalJoint::Knee, core::Side::Right, 0});
    chart.stopEditing();
    ASSERT_TRUE(chart.startEditing());
    EXPECT_FALSE(chart.copyLeftToRight());
    EXPECT_TRUE(chart.lastMessage().contains(QStringLiteral("share")));
}

}  // namespace
