// The teaching walkthrough of docs/teaching.md, end to end in the real program (needs OpenGL: xvfb-run -a):
// open the normal demo from the File menu, choose the gait norm, pick the left knee, edit its curve in the
// chart and drag the swing peak down to 30 degrees; the knee row of the table turns to beyond the norm and
// the figure walks stiff-legged; save the curve set and the edited motion through their dialogs; open both
// again and find the same numbers.

#include <algorithm>
#include <cmath>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QMouseEvent>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>
#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "ui/app/MainWindow.h"
#include "ui/chart/ChartView.h"
#include "ui/document/Document.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/ViewState.h"
#include "ui/panels/DeviationPanel.h"
#include "ui/panels/DeviationTableModel.h"

using namespace kinema;
using core::RangeState;

namespace {

constexpr double kTargetPeakDeg = 30.0;
// Stiff-legged: the swing's knee flexion stays below the normal band's lower edge at peak swing (Schwartz
// 2008, free speed: about 60 degrees, SD about 5), i.e. below 45 degrees in every frame. The neighbouring keys
// of the lowered peak keep the curve a little above 30 degrees on either side of it.
constexpr double kStiffKneeMaxDeg = 45.0;
constexpr int kSagittalColumn = 2;  // the table's columns: joint, side, sagittal, frontal, transverse

void mouse(QWidget& w, QEvent::Type type, QPointF at, Qt::MouseButtons buttons) {
    test::sendMouse(w, type, at, type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons);
}

/// Answers the next file dialog (Qt's own, as on a machine without a desktop's file chooser) with `path`.
void answerNextFileDialog(const QString& path) {
    auto* timer = new QTimer;
    timer->setInterval(20);
    QObject::connect(timer, &QTimer::timeout, [timer, path] {
        if (auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
            timer->stop();
            timer->deleteLater();
            dialog->selectFile(path);
            QMetaObject::invokeMethod(dialog, "accept", Qt::QueuedConnection);  // as the Save button does
        }
    });
    timer->start();
}

QAction* actionNamed(QWidget& window, const QString& text) {
    for (QAction* a : window.findChildren<QAction*>())
        if (a->text().remove(QLatin1Char('&')) == text) return a;
    return nullptr;
}

struct KneeRow {
    RangeState left = RangeState::NotAnalysed, right = RangeState::NotAnalysed;
    double maxFlexion = 0.0;  // the larger side's, over the analysed frames
};

KneeRow kneeRow(ui::MainWindow& w) {
    KneeRow k;
    const ui::DeviationTableModel& model = w.deviationPanel().model();
    const int left = model.rowOf(core::ClinicalJoint::Knee, core::Side::Left);
    const int right = model.rowOf(core::ClinicalJoint::Knee, core::Side::Right);
    if (left >= 0) k.left = model.stateAt(model.index(left, kSagittalColumn));
    if (right >= 0) k.right = model.stateAt(model.index(right, kSagittalColumn));
    const auto& angles = w.document().analysis()->angles();
    for (std::size_t f = 0; f < angles.frameCount(); ++f)
        for (core::Side side : {core::Side::Left, core::Side::Right})
            k.maxFlexion = std::max(k.maxFlexion, angles.value(f, {core::ClinicalJoint::Knee, side, 0}));
    return k;
}

bool idle(ui::MainWindow& w) {
    return test::waitUntil([&] { return !w.isBusy() && w.document().analysisIsCurrent(); }, 60000);
}

void chooseGaitNorm(ui::MainWindow& w) {
    QComboBox& chooser = w.deviationPanel().normChooser();
    for (int i = 0; i < chooser.count(); ++i)
        if (chooser.itemText(i).contains(QStringLiteral("Schwartz"))) chooser.setCurrentIndex(i);
    ASSERT_TRUE(w.viewState().normSet() && w.viewState().normSet()->judgesAgainstGaitBand())
        << chooser.currentText().toStdString();
}

}  // namespace

TEST(GlTeachingWalkthroughTest, DragTheKneesSwingPeakDownSaveAndOpenBothAgain) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    ui::MainWindow w;
    w.resize(1280, 800);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));

    // 1. File > Demo gaits > Normal walking.
    QAction* normal = actionNamed(w, QStringLiteral("Normal walking"));
    ASSERT_TRUE(normal);
    normal->trigger();
    ASSERT_TRUE(idle(w));
    ASSERT_TRUE(w.document().gaitSet());

    // 2. Against the gait norm the normal demo's knees are within.
    chooseGaitNorm(w);
    ASSERT_TRUE(idle(w));
    const KneeRow before = kneeRow(w);
    EXPECT_EQ(before.left, RangeState::Within);
    EXPECT_EQ(before.right, RangeState::Within);
    EXPECT_GT(before.maxFlexion, 55.0) << "a normal swing bends the knee about 60 degrees";

    // 3. The left knee's flexion, edited in the chart (E): drag its swing peak down to 30 degrees.
    w.viewState().selectDof({core::ClinicalJoint::Knee, core::Side::Left, 0});
    ui::ChartView& chart = w.chartView();
    // The chart's dock in front (its tab), as a teacher clicks it.
    if (auto* dock = qobject_cast<QDockWidget*>(chart.parentWidget())) dock->raise();
    chart.setFocus();
    QTest::keyClick(&chart, Qt::Key_E);
    ASSERT_TRUE(chart.isEditing()) << chart.lastMessage().toStdString();
    const core::Curve curve = *chart.editedCurve();
    std::size_t peak = 0;
    for (std::size_t i = 0; i < curve.size(); ++i)
        if (curve.keys()[i].value > curve.keys()[peak].value) peak = i;
    int lane = -1;
    for (std::size_t i = 0; i < chart.lanes().size(); ++i)
        if (chart.lanes()[i].joint == core::ClinicalJoint::Knee && chart.lanes()[i].slot == 0) lane = static_cast<int>(i);
    ASSERT_GE(lane, 0);
    const double t = curve.keys()[peak].time / 100.0 * w.document().gaitCycleSeconds();
    const QPointF from = chart.toPixel(lane, t, curve.keys()[peak].value);
    const QPointF to = chart.toPixel(lane, t, kTargetPeakDeg);
    mouse(chart, QEvent::MouseButtonPress, from, Qt::LeftButton);
    for (int step = 1; step <= 8; ++step)
        mouse(chart, QEvent::MouseMove, from + (to - from) * (step / 8.0), Qt::LeftButton);
    mouse(chart, QEvent::MouseButtonRelease, to, Qt::NoButton);
    EXPECT_EQ(w.document().undoStack()->count(), 1) << "one gesture, one undo step";
    EXPECT_NEAR(chart.editedCurve()->keys()[peak].value, kTargetPeakDeg, 0.5);
    ASSERT_TRUE(idle(w));

    // 4. The knee row turns to beyond the norm; the figure walks stiff-legged.
    const KneeRow edited = kneeRow(w);
    EXPECT_EQ(edited.left, RangeState::Outside);
    EXPECT_EQ(edited.right, RangeState::Outside) << "the demo's knee curve drives both knees";
    EXPECT_LT(edited.maxFlexion, kStiffKneeMaxDeg);
    EXPECT_LT(edited.maxFlexion, before.maxFlexion - 15.0);
    // The picture of docs/teaching.md: the lowered knee curve over its ghost, marked outside the norm.
    QDir().mkpath(QStringLiteral(KINEMA_TEST_OUTPUT_DIR "/teaching"));
    EXPECT_TRUE(w.grab().save(QStringLiteral(KINEMA_TEST_OUTPUT_DIR "/teaching/stiff-knee-lesson.png")));

    // 5. Save the curve set and export the edited motion as BVH, through their dialogs.
    const QString cset = QDir(dir.path()).filePath(QStringLiteral("stiff-knee-lesson.cset"));
    const QString bvh = QDir(dir.path()).filePath(QStringLiteral("stiff-knee-lesson.bvh"));
    QAction* saveSet = actionNamed(w, QStringLiteral("Save gait curve set as…"));
    QAction* saveMotion = actionNamed(w, QStringLiteral("Save edited motion as…"));
    ASSERT_TRUE(saveSet && saveMotion);
    answerNextFileDialog(cset);
    saveSet->trigger();
    answerNextFileDialog(bvh);
    saveMotion->trigger();
    ASSERT_TRUE(QFileInfo::exists(cset));
    ASSERT_TRUE(QFileInfo::exists(bvh));

    // 6. Open both again: the same numbers.
    for (const QString& file : {cset, bvh}) {
        SCOPED_TRACE(file.toStdString());
        w.openFile(file);
        ASSERT_TRUE(idle(w));
        EXPECT_EQ(w.document().gaitSet() != nullptr, file == cset);
        const KneeRow reopened = kneeRow(w);
        EXPECT_EQ(reopened.left, RangeState::Outside);
        EXPECT_EQ(reopened.right, RangeState::Outside);
        EXPECT_NEAR(reopened.maxFlexion, edited.maxFlexion, 0.01);
    }
}
