// Honest empty states of the main window (no OpenGL: the window is not shown): the messages after a file
// fails to open, with and without a document open, name the file and say what is open; the start page
// takes the centre while no document is open (File ▸ Close, a failed first file). Clicking its buttons:
// GlStartPageTest.cpp.
#include <QAction>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "ui/app/MainWindow.h"
#include "ui/app/StartPage.h"
#include "ui/document/Document.h"
#include "ui/scene/SceneView.h"

using namespace kinema;

namespace {

const QString kMissing = QStringLiteral("/nonexistent/folder/missing-walk.bvh");

void openAndWait(ui::MainWindow& w, const QString& path) {
    w.openFile(path);
    ASSERT_TRUE(test::waitUntil([&] { return !w.isBusy(); }, 60000));
}

}  // namespace

TEST(StartPageTest, AFailedOpenWithNoDocumentNamesTheFileAndClaimsNoPreviousDocument) {
    ui::MainWindow w;
    ASSERT_FALSE(w.document().hasContent());
    openAndWait(w, kMissing);
    EXPECT_TRUE(w.statusText().contains(QStringLiteral("missing-walk.bvh"))) << w.statusText().toStdString();
    EXPECT_FALSE(w.statusText().contains(QStringLiteral("stays open"))) << w.statusText().toStdString();
    EXPECT_FALSE(w.statusText().contains(QStringLiteral(";  "))) << w.statusText().toStdString();
    ASSERT_NE(w.errorDialog(), nullptr);
    EXPECT_TRUE(w.errorDialog()->windowTitle().contains(QStringLiteral("missing-walk.bvh")));
    EXPECT_FALSE(w.errorDialog()->informativeText().contains(QStringLiteral("previous document")));
    EXPECT_TRUE(w.errorDialog()->informativeText().contains(QStringLiteral("No motion is open")));
    // The centre says the same: the start page, with why.
    EXPECT_FALSE(w.startPage().isHidden());
    EXPECT_TRUE(w.sceneView().isHidden());
    EXPECT_TRUE(w.startPage().message().contains(QStringLiteral("missing-walk.bvh")));
}

TEST(StartPageTest, AFailedOpenWithADocumentSaysThatDocumentStaysOpen) {
    ui::MainWindow w;
    w.document().setContent(test::loadedContent(QStringLiteral("demo:normal")));
    ASSERT_TRUE(w.document().hasContent());
    const QString open = w.document().displayName();
    openAndWait(w, kMissing);
    EXPECT_TRUE(w.statusText().contains(QStringLiteral("missing-walk.bvh"))) << w.statusText().toStdString();
    EXPECT_TRUE(w.statusText().contains(open + QStringLiteral(" stays open"))) << w.statusText().toStdString();
    ASSERT_NE(w.errorDialog(), nullptr);
    EXPECT_TRUE(w.errorDialog()->informativeText().contains(open));
    EXPECT_TRUE(w.document().hasContent());
    EXPECT_TRUE(w.startPage().isHidden());
    EXPECT_FALSE(w.sceneView().isHidden());
}

TEST(StartPageTest, FileCloseShowsTheStartPageWithTheDemosAndRecentFiles) {
    QSettings().setValue(QStringLiteral("recentFiles"), QStringList{QStringLiteral("/data/patients/anna-walk.bvh")});
    ui::MainWindow w;
    w.document().setContent(test::loadedContent(QStringLiteral("demo:normal")));
    EXPECT_TRUE(w.startPage().isHidden());
    auto* close = w.findChild<QAction*>(QStringLiteral("closeDocument"));
    ASSERT_NE(close, nullptr);
    EXPECT_TRUE(close->isEnabled());
    close->trigger();
    EXPECT_FALSE(w.document().hasContent());
    EXPECT_FALSE(close->isEnabled());
    EXPECT_FALSE(w.startPage().isHidden());
    EXPECT_TRUE(w.sceneView().isHidden());
    // The five demos, each a button beside its description; the recent file as a list entry.
    const auto demos = w.startPage().findChildren<QPushButton*>(QRegularExpression(QStringLiteral("^startDemo-")));
    EXPECT_EQ(demos.size(), 5);
    auto* recent = w.startPage().findChild<QListWidget*>(QStringLiteral("startRecent"));
    ASSERT_NE(recent, nullptr);
    ASSERT_EQ(recent->count(), 1);
    EXPECT_TRUE(recent->item(0)->text().contains(QStringLiteral("anna-walk.bvh")));
    QSettings().remove(QStringLiteral("recentFiles"));
}
