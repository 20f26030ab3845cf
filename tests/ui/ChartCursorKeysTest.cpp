// The chart's gait-cycle cursor lines, key copy/paste and handle dragging, with real mouse and key events
// on the normal demo (a gait made from a curve set): dragging either cursor line scrubs, and the lock
// keeps the right line half a cycle after the left; Ctrl+C / Ctrl+V paste the selected keys shifted to the
// current time in one undo step that undo takes back exactly; dragging a selected key's handle turns its
// tangent (Aligned), Alt-drag breaks it (Free), Unify tangents aligns it again, Esc cancels a handle drag.

#include <cmath>

#include <QApplication>
#include <QMouseEvent>
#include <QSettings>
#include <QTest>
#include <QUndoStack>
#include <gtest/gtest.h>

#include "DemoChart.h"
#include "UiTestSupport.h"
#include "ui/chart/ChartView.h"
#include "ui/document/AnalysisUpdater.h"
#include "ui/document/Document.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/NormLibrary.h"
#include "ui/document/ViewState.h"

using namespace kinema;

namespace {

using test::sendMouse;

/// A left-button drag from `from` to `to` in a few steps, then the release (unless `release` is false).
void drag(QWidget& w, QPointF from, QPointF to, Qt::KeyboardModifiers m = Qt::NoModifier, bool release = true) {
    sendMouse(w, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton, m);
    for (int i = 1; i <= 4; ++i) sendMouse(w, QEvent::MouseMove, from + (to - from) * (i / 4.0), Qt::NoButton, Qt::LeftButton, m);
    if (release) sendMouse(w, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton, m);
}
void click(QWidget& w, QPointF at, Qt::KeyboardModifiers m = Qt::NoModifier) {
    sendMouse(w, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton, m);
    sendMouse(w, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton, m);
}

/// The demo chart with the cursor lines' and the edited keys' places.
struct CursorChart : test::DemoChart {
    /// Where the cursor line of `side` is drawn, halfway down lane `lane`.
    QPointF linePoint(core::Side side, int lane = 1) const {
        const QRectF r = chart.plotRect(lane);
        return {chart.toPixel(lane, chart.cycleCursorSeconds(side), 0.0).x(), r.center().y()};
    }
    /// The right line's distance after the left, in % of the cycle (wrapped into [0, 100)).
    double offsetPercent() const {
        const double d = (chart.cycleCursorSeconds(core::Side::Right) - chart.cycleCursorSeconds(core::Side::Left)) / cycle() * 100.0;
        return std::fmod(d + 200.0, 100.0);
    }
    /// Edits the left knee's flexion (the set's curve) with the second cycle in view.
    void editLeftKnee() {
        view.selectDof({core::ClinicalJoint::Knee, core::Side::Left, 0});
        chart.setTimeView(cycle(), 2.0 * cycle());
        ASSERT_TRUE(chart.startEditing()) << chart.lastMessage().toStdString();
        ASSERT_TRUE(chart.editsGaitCycle());
    }
    /// Where key `i` of the edited curve shows in the second cycle (lane 0: the knee's flexion).
    QPointF keyPoint(std::size_t i) const {
        const core::Key& k = chart.editedCurve()->keys()[i];
        return chart.toPixel(0, (1.0 + k.time / 100.0) * cycle(), k.value);
    }
};

TEST(ChartCursorTest, TheLockKeepsTheRightLineHalfACycleAfterTheLeftWhileDraggingEither) {
    CursorChart f;
    ASSERT_TRUE(f.analysisCurrent());
    ASSERT_TRUE(f.chart.showsCycleCursors());
    f.chart.setCursorsLocked(false);
    f.chart.setCursorsLocked(true);
    EXPECT_TRUE(QSettings().value(QStringLiteral("chart/cursorLock")).toBool());
    f.view.setFrame(static_cast<int>(std::lround(1.2 * f.cycle() / f.dt())));
    EXPECT_NEAR(f.offsetPercent(), 50.0, 1e-9);

    // Dragging the left line scrubs; the right one follows half a cycle later.
    const int before = f.view.frame();
    const QPointF left = f.linePoint(core::Side::Left);
    drag(f.chart, left, left + QPointF(90.0, 0.0));
    EXPECT_NEAR(f.view.frame(), std::lround(f.chart.secondsAt(left.x() + 90.0) / f.dt()), 1);
    EXPECT_GT(f.view.frame(), before + 5);
    EXPECT_NEAR(f.offsetPercent(), 50.0, 1e-9);
    // Half a cycle later the right side is at the same part of its cycle as the left.
    EXPECT_NEAR(f.chart.cycleCursorPercent(core::Side::Right), f.chart.cycleCursorPercent(core::Side::Left), 1e-6);

    // Dragging the right line moves the frame too, keeping the offset.
    const QPointF right = f.linePoint(core::Side::Right);
    const double target = f.chart.secondsAt(right.x() - 120.0);
    drag(f.chart, right, right - QPointF(120.0, 0.0));
    EXPECT_NEAR(f.view.frame(), std::lround((target - 0.5 * f.cycle()) / f.dt()), 1);
    EXPECT_NEAR(f.offsetPercent(), 50.0, 1e-9);
    EXPECT_NEAR(f.chart.cycleCursorSeconds(core::Side::Right), f.view.frame() * f.dt() + 0.5 * f.cycle(), 1e-9);

    // [ and ] move the right line by 1 %: locked, the frame moves with it.
    const int frameBefore = f.view.frame();
    QTest::keyClick(&f.chart, Qt::Key_BracketRight);
    EXPECT_EQ(f.view.frame(), frameBefore + std::lround(0.01 * f.cycle() / f.dt()));

    // Unlocked, the right line moves alone and the frame stays.
    f.chart.setCursorsLocked(false);
    EXPECT_FALSE(QSettings().value(QStringLiteral("chart/cursorLock")).toBool());
    const int frame = f.view.frame();
    const QPointF right2 = f.linePoint(core::Side::Right);
    drag(f.chart, right2, right2 + QPointF(60.0, 0.0));
    EXPECT_EQ(f.view.frame(), frame);
    EXPECT_GT(f.offsetPercent(), 51.0);
    // Locking again puts it back half a cycle after the left.
    f.chart.setCursorsLocked(true);
    EXPECT_NEAR(f.offsetPercent(), 50.0, 1e-9);
}

TEST(ChartCursorTest, EachLineReadsTheExactAngleOfEachCurve) {
    CursorChart f;
    ASSERT_TRUE(f.analysisCurrent());
    f.view.setFrame(static_cast<int>(std::lround(1.3 * f.cycle() / f.dt())));
    const auto analysis = f.doc.analysis();
    const int lane = 1;  // the knee
    ASSERT_EQ(f.chart.lanes()[lane].joint, core::ClinicalJoint::Knee);
    for (core::Side curve : {core::Side::Left, core::Side::Right}) {
        const core::DofId dof{core::ClinicalJoint::Knee, curve, 0};
        const auto atLeft = f.chart.cycleCursorAngle(core::Side::Left, lane, curve);
        ASSERT_TRUE(atLeft);
        EXPECT_DOUBLE_EQ(*atLeft, analysis->angles().value(static_cast<std::size_t>(f.view.frame()), dof));
        // The right line lies between frames: on the straight piece drawn between them.
        const double fr = f.chart.cycleCursorSeconds(core::Side::Right) / f.dt();
        const auto f0 = static_cast<std::size_t>(std::floor(fr));
        const double a = analysis->angles().value(f0, dof), b = analysis->angles().value(f0 + 1, dof);
        const auto atRight = f.chart.cycleCursorAngle(core::Side::Right, lane, curve);
        ASSERT_TRUE(atRight);
        EXPECT_NEAR(*atRight, a + (b - a) * (fr - static_cast<double>(f0)), 1e-9);
    }
}

TEST(ChartKeysTest, CtrlCThenCtrlVPastesTheKeysShiftedToTheCurrentTimeInOneUndoStep) {
    CursorChart f;
    ASSERT_TRUE(f.analysisCurrent());
    f.editLeftKnee();
    const core::Curve before = *f.chart.editedCurve();
    ASSERT_GE(before.size(), 4u);
    click(f.chart, f.keyPoint(1));
    click(f.chart, f.keyPoint(2), Qt::ShiftModifier);
    ASSERT_EQ(f.chart.selectedKeys(), (std::set<std::size_t>{1, 2}));
    QTest::keyClick(&f.chart, Qt::Key_C, Qt::ControlModifier);
    ASSERT_TRUE(f.chart.canPasteKeys());

    // The current time at 80 % of the left cycle: the first copied key goes there, the second after it.
    f.view.setFrame(static_cast<int>(std::lround(1.8 * f.cycle() / f.dt())));
    const double at = std::fmod(f.view.frame() * f.dt() / f.cycle() * 100.0, 100.0);
    const core::Key k1 = before.keys()[1], k2 = before.keys()[2];
    const double t1 = at, t2 = std::fmod(at + (k2.time - k1.time), 100.0);
    std::size_t replaced = 0;
    for (const core::Key& k : before.keys())
        for (double t : {t1, t2})
            if (std::min(std::abs(k.time - t), 100.0 - std::abs(k.time - t)) < 0.5) ++replaced;
    const int steps = f.doc.undoStack()->count();
    QTest::keyClick(&f.chart, Qt::Key_V, Qt::ControlModifier);
    EXPECT_EQ(f.doc.undoStack()->count(), steps + 1);
    const core::Curve& pasted = *f.chart.editedCurve();
    EXPECT_EQ(pasted.size(), before.size() + 2 - replaced);
    std::size_t found = 0;
    for (const core::Key& k : pasted.keys()) {
        if (std::abs(k.time - t1) < 1e-9 && k.value == k1.value && k.handleType == k1.handleType) ++found;
        if (std::abs(k.time - t2) < 1e-9 && k.value == k2.value && k.handleType == k2.handleType) ++found;
    }
    EXPECT_EQ(found, 2u);
    EXPECT_EQ(f.chart.selectedKeys().size(), 2u);  // the pasted keys
    ASSERT_TRUE(f.analysisCurrent());

    f.doc.undoStack()->undo();
    ASSERT_TRUE(f.chart.isEditing());
    const core::Curve& undone = *f.chart.editedCurve();
    ASSERT_EQ(undone.size(), before.size());
    for (std::size_t i = 0; i < before.size(); ++i) {
        EXPECT_EQ(undone.keys()[i].time, before.keys()[i].time);
        EXPECT_EQ(undone.keys()[i].value, before.keys()[i].value);
        EXPECT_EQ(undone.keys()[i].handleType, before.keys()[i].handleType);
    }
}

TEST(ChartKeysTest, CopiedKeysPasteOnlyOntoTheSameKindOfCurve) {
    CursorChart f;
    ASSERT_TRUE(f.analysisCurrent());
    f.editLeftKnee();
    click(f.chart, f.keyPoint(1));
    QTest::keyClick(&f.chart, Qt::Key_C, Qt::ControlModifier);
    EXPECT_TRUE(f.chart.canPasteKeys());
    // A capture's curve is in seconds: the keys of a gait cycle do not paste there.
    f.chart.stopEditing();
    auto capture = test::demoContent();
    capture->gaitSet.reset();
    f.doc.setContent(std::move(capture));
    ASSERT_TRUE(f.analysisCurrent());
    EXPECT_FALSE(f.chart.showsCycleCursors());
    f.view.selectDof({core::ClinicalJoint::Knee, core::Side::Left, 0});
    ASSERT_TRUE(f.chart.startEditing());
    EXPECT_FALSE(f.chart.canPasteKeys());
    const int steps = f.doc.undoStack()->count();
    EXPECT_FALSE(f.chart.pasteKeys());
    EXPECT_EQ(f.doc.undoStack()->count(), steps);
}

TEST(ChartKeysTest, DraggingAHandleTurnsTheTangentAltBreaksItUnifyAlignsItAndEscCancels) {
    CursorChart f;
    ASSERT_TRUE(f.analysisCurrent());
    f.editLeftKnee();
    const std::size_t key = 2;
    click(f.chart, f.keyPoint(key));
    ASSERT_EQ(f.chart.selectedKeys(), (std::set<std::size_t>{key}));
    const auto slopes = [&] { return f.chart.editedCurve()->keySlopes(key); };
    const auto type = [&] { return f.chart.editedCurve()->keys()[key].handleType; };
    const auto startSlopes = slopes();

    // A plain drag of the out handle: one undo step, the tangent turned and still one (Aligned).
    auto out = f.chart.keyHandlePosition(key, core::HandleSide::Out);
    ASSERT_TRUE(out);
    int steps = f.doc.undoStack()->count();
    drag(f.chart, *out, *out + QPointF(0.0, -40.0));
    EXPECT_EQ(f.doc.undoStack()->count(), steps + 1);
    EXPECT_EQ(type(), core::HandleType::Aligned);
    EXPECT_GT(slopes().second, startSlopes.second + 0.1);
    EXPECT_NEAR(slopes().first, slopes().second, 1e-9);

    // Alt-drag: the tangent breaks (Free), the in handle stays where it was.
    out = f.chart.keyHandlePosition(key, core::HandleSide::Out);
    const auto alignedSlopes = slopes();
    steps = f.doc.undoStack()->count();
    drag(f.chart, *out, *out + QPointF(0.0, 50.0), Qt::AltModifier);
    EXPECT_EQ(f.doc.undoStack()->count(), steps + 1);
    EXPECT_EQ(f.doc.undoStack()->undoText().toStdString(), "Break tangent");
    EXPECT_EQ(type(), core::HandleType::Free);
    EXPECT_NEAR(slopes().first, alignedSlopes.first, 1e-9);
    EXPECT_LT(slopes().second, alignedSlopes.second - 0.1);

    // Unify tangents: Aligned again, one slope, one undo step.
    steps = f.doc.undoStack()->count();
    f.chart.unifySelectedTangents();
    EXPECT_EQ(f.doc.undoStack()->count(), steps + 1);
    EXPECT_EQ(type(), core::HandleType::Aligned);
    EXPECT_NEAR(slopes().first, slopes().second, 1e-9);

    // Esc during a handle drag: the curve as before, no undo step.
    const core::Curve unified = *f.chart.editedCurve();
    out = f.chart.keyHandlePosition(key, core::HandleSide::Out);
    steps = f.doc.undoStack()->count();
    drag(f.chart, *out, *out + QPointF(0.0, -60.0), Qt::NoModifier, false);
    EXPECT_NE(slopes().second, unified.keySlopes(key).second);  // the live preview
    QTest::keyClick(&f.chart, Qt::Key_Escape);
    sendMouse(f.chart, QEvent::MouseButtonRelease, *out + QPointF(0.0, -60.0), Qt::LeftButton, Qt::NoButton);
    EXPECT_EQ(f.doc.undoStack()->count(), steps);
    EXPECT_EQ(slopes(), unified.keySlopes(key));
    EXPECT_EQ(type(), core::HandleType::Aligned);

    // Undo twice: the broken tangent, then the first turn's Aligned one.
    f.doc.undoStack()->undo();
    EXPECT_EQ(type(), core::HandleType::Free);
    f.doc.undoStack()->undo();
    EXPECT_EQ(type(), core::HandleType::Aligned);
    EXPECT_NEAR(slopes().second, alignedSlopes.second, 1e-9);
}

}  // namespace
