// The window's layout as laid out on screen (needs OpenGL: run under xvfb-run -a): a remembered state with
// a table two rows tall comes back with at least MainWindow::kMinTableRows rows; Reset layout gives the
// first start's dock sizes back; presentation mode gives the 3D view the room and leaving it restores
// every dock's size.
#include <map>
#include <string>

#include <QAction>
#include <QDockWidget>
#include <QHeaderView>
#include <QSettings>
#include <QTableView>
#include <QTest>
#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "ui/app/MainWindow.h"
#include "ui/panels/DeviationPanel.h"
#include "ui/scene/SceneView.h"

using namespace kinema;

namespace {
constexpr int kWidth = 1280, kHeight = 760;  ///< a laptop's available area

void showAt(ui::MainWindow& w) {
    w.setGeometry(0, 0, kWidth, kHeight);
    w.show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(&w));
    QApplication::processEvents();
}

/// The size of each dock on screen ("dockEditor" → "340x300"); the tabs behind the current one are left out.
std::map<std::string, std::string> dockSizes(ui::MainWindow& w) {
    std::map<std::string, std::string> sizes;
    for (QDockWidget* d : w.findChildren<QDockWidget*>())
        if (d->isVisible() && !d->visibleRegion().isEmpty())
            sizes[d->objectName().toStdString()] = std::to_string(d->width()) + "x" + std::to_string(d->height());
    return sizes;
}

int tableRowsShown(ui::MainWindow& w) {
    QTableView& t = w.deviationPanel().view();
    return t.viewport()->height() / t.verticalHeader()->defaultSectionSize();
}
}  // namespace

TEST(GlWindowLayoutTest, ARememberedTableTwoRowsTallComesBackWithItsLeastRows) {
    QSettings().remove(QStringLiteral("window/state"));
    {
        ui::MainWindow w;
        showAt(w);
        // The table in a dock area of its own (in the bottom tabs, the gait cycles' least height keeps it
        // tall), made as small as the layout lets it be.
        auto* table = w.findChild<QDockWidget*>(QStringLiteral("dockDeviations"));
        w.addDockWidget(Qt::TopDockWidgetArea, table);
        QApplication::processEvents();
        w.resizeDocks({table}, {20}, Qt::Vertical);
        QApplication::processEvents();
        QSettings().setValue(QStringLiteral("window/state"), w.saveState());
    }
    ui::MainWindow w;
    showAt(w);
    EXPECT_GE(tableRowsShown(w), ui::MainWindow::kMinTableRows);
    QSettings().remove(QStringLiteral("window/state"));
}

TEST(GlWindowLayoutTest, ResetLayoutGivesTheFirstSizesBack) {
    QSettings().remove(QStringLiteral("window/state"));
    ui::MainWindow fresh;
    showAt(fresh);
    const auto first = dockSizes(fresh);
    fresh.close();
    ui::MainWindow w;
    showAt(w);
    auto* table = w.findChild<QDockWidget*>(QStringLiteral("dockDeviations"));
    auto* editor = w.findChild<QDockWidget*>(QStringLiteral("dockEditor"));
    w.resizeDocks({table, editor}, {500, 200}, Qt::Vertical);
    w.resizeDocks({editor}, {520}, Qt::Horizontal);
    QApplication::processEvents();
    ASSERT_NE(dockSizes(w), first);
    w.findChild<QAction*>(QStringLiteral("resetLayout"))->trigger();
    QApplication::processEvents();
    EXPECT_EQ(dockSizes(w), first);
}

TEST(GlWindowLayoutTest, PresentationGivesTheViewTheRoomAndLeavingRestoresEveryDocksSize) {
    QSettings().remove(QStringLiteral("window/state"));
    ui::MainWindow w;
    showAt(w);
    w.openDemo();
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy(); }, 60000));
    QApplication::processEvents();
    const auto before = dockSizes(w);
    const QSize viewBefore = w.sceneView().size();
    auto* present = w.findChild<QAction*>(QStringLiteral("presentation"));
    present->trigger();
    QApplication::processEvents();
    EXPECT_TRUE(dockSizes(w).empty());
    EXPECT_GT(w.sceneView().height(), viewBefore.height() * 3 / 2);
    present->trigger();
    QApplication::processEvents();
    EXPECT_EQ(dockSizes(w), before);
    EXPECT_EQ(w.sceneView().size(), viewBefore);
}

TEST(GlWindowLayoutTest, FullScreenTogglesAndComesBackToTheWindowAsItWas) {
    ui::MainWindow w;
    showAt(w);
    auto* full = w.findChild<QAction*>(QStringLiteral("fullScreen"));
    ASSERT_NE(full, nullptr);
    EXPECT_EQ(full->shortcut(), QKeySequence(Qt::Key_F11));
    EXPECT_FALSE(full->isChecked());
    w.activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(&w));  // a window shortcut needs the active window
    QTest::keyClick(&w, Qt::Key_F11);
    EXPECT_TRUE(w.isFullScreen());
    EXPECT_TRUE(full->isChecked());
    QTest::keyClick(&w, Qt::Key_F11);
    EXPECT_FALSE(w.isFullScreen());
    EXPECT_FALSE(w.isMaximized());
    EXPECT_FALSE(full->isChecked());
}
