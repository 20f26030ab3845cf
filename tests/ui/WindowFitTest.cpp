// A window size remembered on a larger screen is brought within the screen the program opens on (a laptop
// after a desktop monitor), and so is the first start's default size: the panels and the status bar stay
// reachable. View ▸ Reset layout puts the docks back. (The offscreen platform's one screen is 800x600; the
// remembered table's least height, which needs a laid-out window: GlWindowLayoutTest.cpp.)
#include <map>

#include <QAction>
#include <QDockWidget>
#include <QGuiApplication>
#include <QScreen>
#include <QSettings>
#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "ui/app/MainWindow.h"
#include "ui/app/WindowReactions.h"

using namespace kinema;

TEST(WindowFitTest, ARememberedSizeLargerThanTheScreenIsBroughtWithinIt) {
    const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
    {
        ui::MainWindow big;
        big.resize(available.width() + 900, available.height() + 700);
        QSettings().setValue(QStringLiteral("window/geometry"), big.saveGeometry());
    }
    ui::MainWindow w;
    EXPECT_LE(w.width(), available.width());
    EXPECT_LE(w.height(), available.height());
    EXPECT_TRUE(available.contains(w.geometry().topLeft()));
    QSettings().remove(QStringLiteral("window/geometry"));
}

TEST(WindowFitTest, TheFirstStartsDefaultSizeFitsASmallScreen) {
    QSettings().remove(QStringLiteral("window/geometry"));
    const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
    ASSERT_LT(available.width(), 1560) << "the test needs a screen smaller than the default window";
    ui::MainWindow w;
    EXPECT_LE(w.width(), available.width());
    EXPECT_LE(w.height(), available.height());
}

// The geometry maths: a window saved at scale 2 (3120x1880) comes back within a 1280x800 laptop's
// available area (a 30 px panel at the top), and one left on a screen to the right comes back onto it.
TEST(WindowFitTest, FittedGeometryShrinksAndMovesIntoTheAvailableArea) {
    const QRect laptop(0, 30, 1280, 770);
    const QRect big = ui::fittedGeometry(QRect(40, 60, 3120, 1880), laptop);
    EXPECT_EQ(big, laptop);
    const QRect right = ui::fittedGeometry(QRect(2200, 100, 1000, 600), laptop);
    EXPECT_EQ(right.size(), QSize(1000, 600));
    EXPECT_TRUE(laptop.contains(right)) << right.x() << "," << right.y();
    const QRect inside(100, 100, 800, 500);
    EXPECT_EQ(ui::fittedGeometry(inside, laptop), inside);
    EXPECT_EQ(ui::fittedGeometry(QRect(-500, -400, 600, 400), laptop), QRect(0, 30, 600, 400));
}

TEST(WindowFitTest, AWindowSavedAt3120x1880OffTheScreenComesBackWithinIt) {
    const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
    {
        ui::MainWindow big;
        big.setGeometry(available.right() + 200, available.bottom() + 100, 3120, 1880);
        QSettings().setValue(QStringLiteral("window/geometry"), big.saveGeometry());
    }
    ui::MainWindow w;
    EXPECT_TRUE(available.contains(w.geometry())) << w.x() << "," << w.y() << " " << w.width() << "x" << w.height();
    QSettings().remove(QStringLiteral("window/geometry"));
}

namespace {
struct DockPlace {
    Qt::DockWidgetArea area;
    bool floating, shown;
    bool operator==(const DockPlace& o) const { return area == o.area && floating == o.floating && shown == o.shown; }
};
std::map<QString, DockPlace> dockPlaces(ui::MainWindow& w) {
    std::map<QString, DockPlace> places;
    for (QDockWidget* d : w.findChildren<QDockWidget*>())
        places[d->objectName()] = {w.dockWidgetArea(d), d->isFloating(), d->isVisibleTo(&w)};
    return places;
}
}  // namespace

TEST(WindowFitTest, ResetLayoutPutsTheDocksBackAsTheFirstStartHasThem) {
    QSettings().remove(QStringLiteral("window/state"));
    std::map<QString, DockPlace> first;
    {
        ui::MainWindow fresh;
        first = dockPlaces(fresh);
    }
    ui::MainWindow w;
    ASSERT_EQ(dockPlaces(w), first);
    auto dock = [&](const char* name) { return w.findChild<QDockWidget*>(QString::fromLatin1(name)); };
    dock("dockChart")->hide();
    dock("dockEditor")->setFloating(true);
    w.addDockWidget(Qt::LeftDockWidgetArea, dock("dockInfo"));
    ASSERT_FALSE(dockPlaces(w) == first);
    auto* reset = w.findChild<QAction*>(QStringLiteral("resetLayout"));
    ASSERT_NE(reset, nullptr);
    reset->trigger();
    EXPECT_TRUE(dockPlaces(w) == first);
}
