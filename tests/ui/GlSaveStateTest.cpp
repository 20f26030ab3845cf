// One notion of modified in the window: after edit, save, undo, the title's `*`, File info and the close
// prompt all say "not saved"; after redo, none of them does. (Before: File info said "Edits: none" while the
// title kept `*` and closing asked to save.)

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QMessageBox>
#include <QTest>
#include <QTextDocument>
#include <QTimer>

#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "WindowTestSupport.h"
#include "support/TestData.h"
#include "ui/app/MainWindow.h"
#include "ui/document/Document.h"
#include "ui/document/Language.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/ViewState.h"
#include "ui/panels/FileInfoPanel.h"
#include "ui/panels/JointEditor.h"

using namespace kinema;

namespace {

/// Closes the window as the user does; answers the unsaved-edits question, if one comes, with Cancel.
/// True when it was asked.
bool closeAsks(ui::MainWindow& w) {
    bool asked = false;
    QTimer poll;
    poll.setInterval(10);
    QObject::connect(&poll, &QTimer::timeout, [&] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
            asked = true;
            box->button(QMessageBox::Cancel)->click();
        }
    });
    poll.start();
    const bool closed = w.close();
    poll.stop();
    EXPECT_NE(closed, asked);  // Cancel keeps it open
    return asked;
}

std::string infoText(ui::MainWindow& w) { return w.fileInfo().document()->toPlainText().toStdString(); }

}  // namespace

TEST(GlSaveStateTest, TitleFileInfoAndClosePromptAgreeAfterUndoingPastASave) {
    ui::Translations english;  // "1 edit", not "1 edit(s)"
    english.load(QStringLiteral("en"));
    english.install();
    ui::MainWindow w;
    ASSERT_TRUE(test::showRealWalk(w));
    test::lowerLeftKnee(w, 5.0);
    EXPECT_TRUE(w.isWindowModified());
    const auto out = test::scratchDir("ui-save-state") / "edited.bvh";
    ASSERT_TRUE(w.saveEditedMotion(QString::fromStdString(out.string())));
    EXPECT_FALSE(w.isWindowModified());
    EXPECT_NE(infoText(w).find("yes, as edited.bvh"), std::string::npos) << infoText(w);

    w.findChild<QAction*>(QStringLiteral("undo"))->trigger();
    EXPECT_TRUE(w.isWindowModified());
    EXPECT_NE(infoText(w).find("no: 1 edit undone since saved as edited.bvh"), std::string::npos) << infoText(w);
    EXPECT_TRUE(closeAsks(w));

    w.findChild<QAction*>(QStringLiteral("redo"))->trigger();
    EXPECT_FALSE(w.isWindowModified());
    EXPECT_NE(infoText(w).find("yes, as edited.bvh"), std::string::npos) << infoText(w);
    EXPECT_FALSE(closeAsks(w));
    english.uninstall();
}
