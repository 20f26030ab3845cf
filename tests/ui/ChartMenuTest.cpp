// The File menu's demo gaits (all five, each opening its own) and the Chart menu's actions, found by the
// user in the menus of the window.
#include <QAction>
#include <QClipboard>
#include <QGuiApplication>
#include <QMenu>
#include <QMenuBar>
#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "io/DemoGaits.h"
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

}  // namespace
