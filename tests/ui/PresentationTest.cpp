// View ▸ Presentation and View ▸ Full screen (ui/app/WindowReactions.h), without OpenGL (the window is not
// shown): presentation hides the docks and the toolbar, enlarges the application font and the chart's
// text, and leaving it restores the docks shown, the font and the chart exactly. The shown window (the 3D
// view's height, every dock's size after): GlWindowLayoutTest.cpp.
#include <map>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QSettings>
#include <QToolBar>
#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "ui/app/MainWindow.h"
#include "ui/app/WindowReactions.h"
#include "ui/chart/ChartView.h"
#include "ui/panels/TimelineWidget.h"
#include "ui/scene/Scene.h"
#include "ui/scene/SceneView.h"

using namespace kinema;

namespace {
std::map<QString, bool> shownDocks(ui::MainWindow& w) {
    std::map<QString, bool> shown;
    for (QDockWidget* d : w.findChildren<QDockWidget*>()) shown[d->objectName()] = d->isVisibleTo(&w);
    for (QToolBar* t : w.findChildren<QToolBar*>()) shown[t->objectName()] = t->isVisibleTo(&w);
    return shown;
}
}  // namespace

TEST(PresentationTest, PresentationCollapsesToTheViewAndLeavingRestoresEverything) {
    QSettings().remove(QStringLiteral("chart/large"));
    ui::MainWindow w;
    w.document().setContent(test::loadedContent(QStringLiteral("demo:normal")));
    // A layout of the user's own first: the chart dock closed.
    w.findChild<QDockWidget*>(QStringLiteral("dockChart"))->hide();
    const auto before = shownDocks(w);
    const QFont fontBefore = QApplication::font();
    ASSERT_GT(fontBefore.pointSizeF(), 0.0);
    ASSERT_FALSE(w.chartView().isLarge());
    w.sceneView().scene().setPixelScale(1.25);  // not the default: leaving must bring back this one

    auto* present = w.findChild<QAction*>(QStringLiteral("presentation"));
    ASSERT_NE(present, nullptr);
    EXPECT_TRUE(present->isCheckable());
    EXPECT_FALSE(present->shortcut().isEmpty());
    present->trigger();
    EXPECT_TRUE(present->isChecked());
    for (const auto& [name, shown] : shownDocks(w)) EXPECT_FALSE(shown) << name.toStdString();
    EXPECT_TRUE(w.timeline().isVisibleTo(&w));
    EXPECT_DOUBLE_EQ(QApplication::font().pointSizeF(), fontBefore.pointSizeF() * ui::kPresentationFontScale);
    EXPECT_TRUE(w.chartView().isLarge());
    EXPECT_DOUBLE_EQ(w.sceneView().scene().pixelScale(), ui::kPresentationPixelScale);

    present->trigger();
    EXPECT_FALSE(present->isChecked());
    EXPECT_EQ(shownDocks(w), before);
    EXPECT_EQ(QApplication::font(), fontBefore);
    EXPECT_FALSE(w.chartView().isLarge());
    EXPECT_DOUBLE_EQ(w.sceneView().scene().pixelScale(), 1.25);
    EXPECT_FALSE(QSettings().value(QStringLiteral("chart/large")).toBool());
}

TEST(PresentationTest, TheShortcutsDoNotClashWithAnyOtherAction) {
    ui::MainWindow w;
    std::map<QString, QString> owner;
    for (QAction* a : w.findChildren<QAction*>()) {
        for (const QKeySequence& key : a->shortcuts()) {
            const QString k = key.toString();
            // The chart's keys work only while the chart has the focus (Qt::WidgetWithChildrenShortcut).
            if (a->shortcutContext() == Qt::WidgetWithChildrenShortcut || a->shortcutContext() == Qt::WidgetShortcut) continue;
            EXPECT_TRUE(owner.find(k) == owner.end()) << k.toStdString() << ": " << a->text().toStdString() << " and "
                                                      << owner[k].toStdString();
            owner[k] = a->text();
        }
    }
    EXPECT_EQ(owner[QKeySequence(Qt::Key_F11).toString()].remove(QLatin1Char('&')), QStringLiteral("Full screen"));
    EXPECT_EQ(owner[QKeySequence(Qt::Key_F5).toString()].remove(QLatin1Char('&')), QStringLiteral("Presentation"));
}
