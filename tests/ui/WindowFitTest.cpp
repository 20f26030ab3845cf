// A window size remembered on a larger screen is brought within the screen the program opens on (a laptop
// after a desktop monitor), and so is the first start's default size: the panels and the status bar stay
// reachable.
#include <QGuiApplication>
#include <QScreen>
#include <QSettings>
#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "ui/app/MainWindow.h"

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
