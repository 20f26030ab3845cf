// Edit ▸ Settings… "Restart now": shown while the chosen language is not the one the program runs in; it
// closes the window (asking about unsaved edits first) and starts Kinema again on the file that was open.
// The program is not really started: the test's launcher records what would have been.

#include <QAbstractButton>
#include <QApplication>
#include <QMessageBox>
#include <QPushButton>
#include <QTest>
#include <QTimer>

#include <gtest/gtest.h>

#include "WindowTestSupport.h"
#include "ui/app/SettingsDialog.h"

using namespace kinema;

namespace {

struct Launched {
    int count = 0;
    QString program;
    QStringList arguments;
    ui::ProgramLauncher launcher() {
        return [this](const QString& p, const QStringList& a) {
            ++count;
            program = p;
            arguments = a;
            return true;
        };
    }
};

/// Answers the unsaved-edits question, when it comes, with Cancel.
struct CancelUnsavedQuestion {
    QTimer poll;
    bool asked = false;
    CancelUnsavedQuestion() {
        poll.setInterval(10);
        QObject::connect(&poll, &QTimer::timeout, [this] {
            if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
                asked = true;
                box->button(QMessageBox::Cancel)->click();
            }
        });
        poll.start();
    }
};

}  // namespace

TEST(GlSettingsRestartTest, RestartNowIsOfferedOnlyForAnotherLanguage) {
    ui::SettingsDialog dialog;
    // The tests run in English: choosing it changes nothing, Chinese needs a restart.
    ASSERT_TRUE(dialog.setLanguage(QStringLiteral("en")));
    EXPECT_TRUE(dialog.restartButton()->isHidden());
    ASSERT_TRUE(dialog.setLanguage(QStringLiteral("zh_CN")));
    EXPECT_FALSE(dialog.restartButton()->isHidden());
    EXPECT_FALSE(dialog.restartChosen());
}

TEST(GlSettingsRestartTest, RestartClosesTheWindowAndStartsKinemaOnTheOpenFile) {
    ui::MainWindow w;
    ASSERT_TRUE(test::showRealWalk(w));
    const QString file = QString::fromStdString(test::realWalkingFiles().front().string());
    Launched launched;
    EXPECT_TRUE(ui::restartProgram(w, launched.launcher()));
    EXPECT_FALSE(w.isVisible());
    EXPECT_EQ(launched.count, 1);
    EXPECT_EQ(launched.program, QCoreApplication::applicationFilePath());
    EXPECT_EQ(launched.arguments, QStringList{file});
}

TEST(GlSettingsRestartTest, UnsavedEditsKeptOpenMeanNoRestart) {
    ui::MainWindow w;
    ASSERT_TRUE(test::showRealWalk(w));
    test::lowerLeftKnee(w, 5.0);
    ASSERT_TRUE(w.document().isModified());
    Launched launched;
    CancelUnsavedQuestion cancel;
    EXPECT_FALSE(ui::restartProgram(w, launched.launcher()));
    EXPECT_TRUE(cancel.asked);
    EXPECT_TRUE(w.isVisible());
    EXPECT_EQ(launched.count, 0);
}

TEST(GlSettingsRestartTest, ADemoStartsAgainOnTheDemo) {
    ui::MainWindow w;
    w.show();
    w.openDemo();
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy(); }, 60000));
    Launched launched;
    EXPECT_TRUE(ui::restartProgram(w, launched.launcher()));
    EXPECT_EQ(launched.count, 1);
    EXPECT_TRUE(launched.arguments.isEmpty());
}
