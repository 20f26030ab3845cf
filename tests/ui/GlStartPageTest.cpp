// The start page as the user clicks it (the window shown: needs OpenGL, run under xvfb-run -a): a demo's
// button opens that demo; a recent file opens on a click.
#include <QFileInfo>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QTest>
#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "support/TestData.h"
#include "ui/app/MainWindow.h"
#include "ui/app/StartPage.h"
#include "ui/document/Document.h"
#include "ui/scene/SceneView.h"

using namespace kinema;

TEST(GlStartPageTest, ADemosButtonOpensThatDemo) {
    ui::MainWindow w;
    w.resize(1100, 760);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    ASSERT_TRUE(w.startPage().isVisible());
    auto* crouch = w.startPage().findChild<QPushButton*>(QStringLiteral("startDemo-crouch"));
    ASSERT_NE(crouch, nullptr);
    ASSERT_TRUE(crouch->isVisible());
    QTest::mouseClick(crouch, Qt::LeftButton);
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy(); }, 60000));
    ASSERT_TRUE(w.document().hasContent());
    EXPECT_TRUE(w.document().isDemo());
    EXPECT_TRUE(w.document().displayName().contains(QStringLiteral("rouch"))) << w.document().displayName().toStdString();
    EXPECT_FALSE(w.startPage().isVisible());
    EXPECT_TRUE(w.sceneView().isVisible());
}

TEST(GlStartPageTest, ARecentFileOpensOnAClick) {
    const QString file = QString::fromStdString(test::realWalkingFiles().front().string());
    QSettings().setValue(QStringLiteral("recentFiles"), QStringList{file});
    ui::MainWindow w;
    w.resize(1100, 760);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    auto* recent = w.startPage().findChild<QListWidget*>(QStringLiteral("startRecent"));
    ASSERT_NE(recent, nullptr);
    ASSERT_EQ(recent->count(), 1);
    QTest::mouseClick(recent->viewport(), Qt::LeftButton, {}, recent->visualItemRect(recent->item(0)).center());
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy(); }, 60000));
    EXPECT_TRUE(QFileInfo(w.document().filePath()) == QFileInfo(file)) << w.document().filePath().toStdString();
    EXPECT_FALSE(w.startPage().isVisible());
    QSettings().remove(QStringLiteral("recentFiles"));
}
