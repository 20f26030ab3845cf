// The program in Simplified Chinese (translations/kinema_zh_CN.ts, built by kinema_translations): what
// start-up does when the Settings' language is zh_CN, then a new main window (the language applies at the
// next start, not live: the Settings dialog says so). Needs OpenGL for the window's 3D view.

#include <QCoreApplication>
#include <QMenuBar>
#include <QSettings>
#include <QTest>

#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "app/cli/Translate.h"
#include "ui/app/MainWindow.h"
#include "ui/app/SettingsDialog.h"
#include "ui/document/Language.h"
#include "ui/document/RangeStateStyle.h"
#include "ui/document/Vocabulary.h"

using namespace kinema;

namespace {

QStringList menuTitles(const QMainWindow& w) {
    QStringList out;
    for (QAction* a : w.menuBar()->actions()) out << a->text();
    return out;
}

}  // namespace

TEST(GlTranslationTest, TheSettingsChoiceOfChineseGivesChineseMenusAtTheNextStart) {
    ui::setChosenLanguage(QStringLiteral("zh_CN"));
    EXPECT_EQ(ui::chosenLanguage(), QStringLiteral("zh_CN"));
    EXPECT_EQ(ui::resolvedLanguage(ui::chosenLanguage()), QStringLiteral("zh_CN"));
    {
        ui::Translations t;
        ASSERT_TRUE(t.load(ui::resolvedLanguage(ui::chosenLanguage())));
        t.install();
        ui::MainWindow w;
        const QStringList titles = menuTitles(w);
        EXPECT_TRUE(titles.contains(QStringLiteral("文件(&F)"))) << titles.join(QLatin1Char(' ')).toStdString();
        EXPECT_TRUE(titles.contains(QStringLiteral("步态(&G)")));
        EXPECT_FALSE(titles.contains(QStringLiteral("&File")));
        // The words of core, where shown; the files keep theirs.
        EXPECT_EQ(ui::shownJointSide(core::ClinicalJoint::Hip, core::Side::Left), QStringLiteral("左髋"));
        EXPECT_EQ(ui::shownDofName(core::ClinicalJoint::Ankle, 0), QStringLiteral("背屈"));
        EXPECT_EQ(ui::rangeStateName(core::RangeState::Outside), QStringLiteral("超出常模范围"));
        EXPECT_EQ(t.translate("kinema::cli", "warning: "), QStringLiteral("警告："));
        // Why the gait analysis left frames out (an id of core, shown in the gait panel).
        EXPECT_EQ(ui::vocabulary("turning"), QStringLiteral("转身"));
        EXPECT_EQ(t.translate("QObject", "%n frame(s)", nullptr, 3), QStringLiteral("3 帧"));
        t.uninstall();  // the other tests stay in English
        ui::Translations english;
        ASSERT_TRUE(english.load(QStringLiteral("en")));
        EXPECT_EQ(english.translate("QObject", "%n frame(s)", nullptr, 1), QStringLiteral("1 frame"));
        EXPECT_EQ(english.translate("QObject", "%n frame(s)", nullptr, 2), QStringLiteral("2 frames"));
    }
    ui::setChosenLanguage(QString());
    EXPECT_TRUE(ui::chosenLanguage().isEmpty());
}

TEST(GlTranslationTest, WithoutATranslationEverythingStaysEnglish) {
    ui::MainWindow w;
    EXPECT_TRUE(menuTitles(w).contains(QStringLiteral("&File")));
    EXPECT_EQ(ui::shownJointSide(core::ClinicalJoint::Hip, core::Side::Left), QStringLiteral("left hip"));
    EXPECT_EQ(cli::translate("kinema::cli", "warning: "), "warning: ");
    EXPECT_EQ(cli::padded("文件：", 8), "文件：  ");  // three wide characters: six of the eight columns
}

TEST(GlTranslationTest, TheSettingsDialogStoresTheChosenLanguage) {
    ui::SettingsDialog dialog;
    ASSERT_TRUE(dialog.setLanguage(QStringLiteral("zh_CN")));
    EXPECT_TRUE(dialog.apply());
    EXPECT_EQ(QSettings().value(QLatin1String(ui::kLanguageKey)).toString(), QStringLiteral("zh_CN"));
    ASSERT_TRUE(dialog.setLanguage(QString()));
    EXPECT_TRUE(dialog.apply());
    EXPECT_FALSE(QSettings().contains(QLatin1String(ui::kLanguageKey)));
    EXPECT_FALSE(dialog.setLanguage(QStringLiteral("xx_XX")));
}
