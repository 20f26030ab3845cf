// The File menu's demo gaits (all five, each opening its own) and the Chart menu's actions, found by the
// user in the menus of the window; File ▸ Export baked motion as BVH and Edit ▸ Copy chart as image (its
// Ctrl+Shift+C used by no other action); the cursor lock, key copy/paste and tangents in the Chart menu.
#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QKeyEvent>
#include <QTemporaryDir>
#include <QGuiApplication>
#include <QMenu>
#include <QMenuBar>
#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "io/Bvh.h"
#include "io/DemoGaits.h"
#include "ui/app/Reactions.h"
#include "ui/app/MainWindow.h"
#include "ui/chart/ChartView.h"
#include "ui/document/Document.h"
#include "ui/document/ViewState.h"

using namespace kinema;

namespace {

QAction* findAction(QWidget& menuOwner, const QString& text) {
    for (QAction* a : menuOwner.findChildren<QAction*>())
        if (a->text().remove(QLatin1Char('&')) == text) return a;
    return nullptr;
}

TEST(ChartMenuTest, EveryDemoGaitIsInTheFileMenuAndOpensItself) {
    ui::MainWindow w;
    auto* demos = w.findChild<QMenu*>(QStringLiteral("demoGaits"));
    ASSERT_TRUE(demos);
    const auto infos = io::demoGaits();
    ASSERT_GE(infos.size(), 5u);
    ASSERT_EQ(demos->actions().size(), static_cast<int>(infos.size()));
    for (const io::DemoGaitInfo& info : infos) {
        QAction* a = findAction(*demos, QString::fromStdString(info.title));
        ASSERT_TRUE(a) << info.title;
        EXPECT_EQ(a->toolTip().toStdString(), info.description);
    }
    QAction* stiff = findAction(*demos, QString::fromStdString(infos.back().title));
    stiff->trigger();
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy() && w.document().hasContent(); }));
    EXPECT_EQ(w.document().displayName().toStdString(), "Demo: " + infos.back().title);
}

TEST(ChartMenuTest, TheChartMenuEditsFramesAndCopiesTheChart) {
    ui::MainWindow w;
    w.resize(1280, 800);
    w.openDemo();
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy() && w.document().analysisIsCurrent(); }));
    QAction* edit = findAction(w, QStringLiteral("Edit curve"));
    ASSERT_TRUE(edit);
    EXPECT_FALSE(edit->isEnabled());  // no joint chosen yet
    w.viewState().selectDof({core::ClinicalJoint::Knee, core::Side::Left, 0});
    EXPECT_TRUE(edit->isEnabled());
    edit->trigger();
    EXPECT_TRUE(w.chartView().isEditing());
    EXPECT_TRUE(edit->isChecked());
    QAction* del = findAction(w, QStringLiteral("Delete selected keys"));
    ASSERT_TRUE(del);
    EXPECT_FALSE(del->isEnabled());  // no key selected
    w.chartView().zoomTime(0.5, 1.0);
    findAction(w, QStringLiteral("Frame all"))->trigger();
    EXPECT_NEAR(w.chartView().viewStart(), 0.0, 1e-12);
    QGuiApplication::clipboard()->clear();
    findAction(w, QStringLiteral("Copy chart as image"))->trigger();
    EXPECT_FALSE(QGuiApplication::clipboard()->image().isNull());
}

TEST(ChartMenuTest, FileExportsTheBakedMotionAndEditCopiesTheChart) {
    ui::MainWindow w;
    w.resize(1280, 800);
    w.openDemo();
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy() && w.document().analysisIsCurrent(); }));
    auto* exportBaked = w.findChild<QAction*>(QStringLiteral("exportBakedMotion"));
    ASSERT_TRUE(exportBaked);
    EXPECT_TRUE(exportBaked->isEnabled());  // a demo: a gait baked from its curve set
    EXPECT_FALSE(exportBaked->toolTip().isEmpty());
    EXPECT_TRUE(ui::suggestedBakedPath(QString(), w.document().displayName()).endsWith(QStringLiteral("-baked.bvh")));
    EXPECT_EQ(ui::suggestedBakedPath(QStringLiteral("/data/crouch.cset"), QString()).toStdString(), "/data/crouch-baked.bvh");
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("normal-baked.bvh"));
    ASSERT_TRUE(ui::exportBakedMotion(w, path));
    const io::BvhDocument back = io::readBvhFile(path.toStdString());
    const core::Motion& motion = w.document().motion();
    ASSERT_EQ(back.motion.frameCount(), motion.frameCount());
    ASSERT_EQ(back.motion.channelCount(), motion.channelCount());
    for (std::size_t f = 0; f < motion.frameCount(); f += 17)
        for (std::size_t c = 0; c < motion.channelCount(); ++c)
            EXPECT_NEAR(back.motion.frame(f)[c], motion.frame(f)[c], 1e-4) << f << " " << c;

    // Edit ▸ Copy chart as image, with Ctrl+Shift+C, which no other action of the window uses.
    auto* copyChart = w.findChild<QAction*>(QStringLiteral("copyChartImage"));
    ASSERT_TRUE(copyChart);
    EXPECT_EQ(copyChart->shortcut(), QKeySequence(QStringLiteral("Ctrl+Shift+C")));
    for (QAction* a : w.findChildren<QAction*>())
        if (a != copyChart) {
            EXPECT_FALSE(a->shortcuts().contains(copyChart->shortcut())) << a->text().toStdString();
        }
    QGuiApplication::clipboard()->clear();
    ASSERT_TRUE(copyChart->isEnabled());
    copyChart->trigger();
    EXPECT_FALSE(QGuiApplication::clipboard()->image().isNull());
}

TEST(ChartMenuTest, TheChartMenuLocksTheCursorsCopiesPastesKeysAndUnifiesTangents) {
    ui::MainWindow w;
    w.resize(1280, 800);
    w.openDemo();
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy() && w.document().analysisIsCurrent(); }));
    ui::ChartView& chart = w.chartView();
    QAction* lock = findAction(w, QStringLiteral("Lock right cursor to left + 50 %"));
    ASSERT_TRUE(lock);
    EXPECT_TRUE(lock->isCheckable());
    EXPECT_FALSE(lock->toolTip().isEmpty());
    const bool was = chart.cursorsLocked();
    lock->trigger();
    EXPECT_EQ(chart.cursorsLocked(), !was);
    EXPECT_EQ(lock->isChecked(), !was);
    lock->trigger();
    EXPECT_EQ(chart.cursorsLocked(), was);
    for (const char* text : {"Right cursor line 1 % earlier", "Right cursor line 1 % later"}) {
        QAction* a = findAction(w, QString::fromUtf8(text));
        ASSERT_TRUE(a) << text;
        EXPECT_TRUE(a->isEnabled()) << text;
    }
    QAction* copy = findAction(w, QStringLiteral("Copy keys"));
    QAction* paste = findAction(w, QStringLiteral("Paste keys"));
    QAction* unify = findAction(w, QStringLiteral("Unify tangents"));
    ASSERT_TRUE(copy && paste && unify);
    EXPECT_EQ(copy->shortcut(), QKeySequence(QKeySequence::Copy));
    EXPECT_EQ(copy->shortcutContext(), Qt::WidgetWithChildrenShortcut);
    EXPECT_EQ(paste->shortcut(), QKeySequence(QKeySequence::Paste));
    EXPECT_FALSE(copy->isEnabled());
    EXPECT_FALSE(paste->isEnabled());
    w.viewState().selectDof({core::ClinicalJoint::Knee, core::Side::Left, 0});
    ASSERT_TRUE(chart.startEditing());
    // Select a key the way the keys are picked: a click where it is drawn (the second cycle in view).
    chart.setTimeView(w.document().gaitCycleSeconds(), 2.0 * w.document().gaitCycleSeconds());
    const core::Key k = chart.editedCurve()->keys()[1];
    const QPointF at = chart.toPixel(0, (1.0 + k.time / 100.0) * w.document().gaitCycleSeconds(), k.value);
    QMouseEvent press(QEvent::MouseButtonPress, at, chart.mapToGlobal(at.toPoint()), Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&chart, &press);
    QMouseEvent up(QEvent::MouseButtonRelease, at, chart.mapToGlobal(at.toPoint()), Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(&chart, &up);
    ASSERT_EQ(chart.selectedKeys().size(), 1u);
    EXPECT_TRUE(copy->isEnabled());
    EXPECT_TRUE(unify->isEnabled());
    copy->trigger();
    EXPECT_TRUE(paste->isEnabled());
    const std::size_t keys = chart.editedCurve()->size();
    w.viewState().setFrame(w.viewState().frame() + 20);
    paste->trigger();
    EXPECT_GE(chart.editedCurve()->size(), keys);
    EXPECT_EQ(w.document().undoStack()->undoText().toStdString(), "Paste keys");
    unify->trigger();
    EXPECT_EQ(w.document().undoStack()->undoText().toStdString(), "Unify tangents");
    for (std::size_t i : chart.selectedKeys()) EXPECT_EQ(chart.editedCurve()->keys()[i].handleType, core::HandleType::Aligned);
}

}  // namespace
