// Help ▸ About and Help ▸ User guide (ui/app/HelpReactions.h): what the About box names, the guide's pages,
// links and pictures, and the Help menu's actions (no OpenGL).

#include <QAction>
#include <QImage>
#include <QMenu>
#include <QTextBlock>
#include <QTextDocument>
#include <QUrl>
#include <QWidget>
#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "core/Version.h"
#include "io/GaitBandFile.h"
#include "io/NormSetFile.h"
#include "io/ResourcePaths.h"
#include "support/TestData.h"
#include "ui/app/HelpReactions.h"
#include "ui/scene/SceneVersion.h"

using namespace kinema;

namespace {

/// QTextDocument keeps text HTML-escaped; the test compares with the escaped form.
QString escaped(const std::string& text) { return QString::fromStdString(text).toHtmlEscaped(); }

}  // namespace

TEST(HelpReactions, AboutNamesTheVersionLibrariesAndEveryNormSetsCitation) {
    const QString html = ui::aboutHtml();
    EXPECT_TRUE(html.contains(QStringLiteral("Kinema ") + QString::fromLatin1(core::kVersion)));
    EXPECT_TRUE(html.contains(QStringLiteral("Licence:")));
    EXPECT_TRUE(html.contains(QString::fromLatin1(qVersion())));
    EXPECT_FALSE(ui::vtkVersionText().isEmpty());
    EXPECT_TRUE(html.contains(QStringLiteral("<td>VTK</td><td>") + ui::vtkVersionText()));
    EXPECT_TRUE(html.contains(QStringLiteral("<td>OpenImageIO</td><td>2.")));
    for (const auto& n : io::builtInNormSets()) {
        EXPECT_TRUE(html.contains(escaped(n.citation))) << n.id;
    }
    const auto bands = io::builtInGaitBandSets();
    ASSERT_FALSE(bands.empty());
    for (const auto& g : bands) {
        EXPECT_TRUE(html.contains(escaped(g.citation))) << g.id;
        EXPECT_TRUE(html.contains(escaped(g.licence))) << g.id;
    }
    EXPECT_TRUE(html.contains(QStringLiteral("(build tree)")));
}

TEST(HelpReactions, AboutSaysWhenTheNormSetsCannotBeRead) {
    const auto dir = test::scratchDir("HelpReactions.BrokenNorms");
    std::ofstream(dir / "broken.json") << "{ not json";
    ::setenv("KINEMA_NORMS_DIR", dir.c_str(), 1);
    const QString html = ui::aboutHtml();
    ::unsetenv("KINEMA_NORMS_DIR");
    EXPECT_TRUE(html.contains(QStringLiteral("The built-in norm sets cannot be read:")));
    EXPECT_TRUE(html.contains(QStringLiteral("broken.json")));
}

// The dialog as the user sees it; the picture is kept for docs/images/about.png.
TEST(HelpReactions, AboutDialogShowsTheText) {
    ui::AboutDialog dialog(nullptr);
    dialog.show();
    auto* text = dialog.findChild<QTextBrowser*>(QStringLiteral("aboutText"));
    ASSERT_NE(text, nullptr);
    EXPECT_TRUE(text->toPlainText().contains(QStringLiteral("Norm sets and their sources")));
    const QImage picture = dialog.grab().toImage();
    EXPECT_FALSE(picture.isNull());
    picture.save(QString::fromStdString((test::sharedOutputDir("ui-screenshots") / "about.png").string()));
}

TEST(HelpReactions, TheUserGuideOpensOnTheReadmeFollowsLinksAndFitsItsPictures) {
    const QString page = QString::fromStdString(io::userGuidePath().string());
    ui::UserGuideWindow window(page, nullptr);
    window.show();
    ui::GuideBrowser& browser = window.browser();
    EXPECT_TRUE(browser.toPlainText().contains(QStringLiteral("Kinema shows how a person walks")));
    // A screenshot 1600 pixels wide comes back at the window's width.
    const QUrl picture = browser.source().resolved(QUrl(QStringLiteral("docs/images/real-capture-side.png")));
    const QImage original(picture.toLocalFile());
    ASSERT_FALSE(original.isNull());
    const QVariant loaded = browser.loadResource(QTextDocument::ImageResource, picture);
    const QImage fitted = loaded.value<QImage>();
    ASSERT_FALSE(fitted.isNull());
    EXPECT_LT(fitted.width(), original.width());
    EXPECT_LE(fitted.width(), browser.viewport()->width());
    // A link to another page of the guide (resolved against the page, as a click does) opens it as Markdown.
    browser.setSource(browser.source().resolved(QUrl(QStringLiteral("docs/gait.md"))));
    EXPECT_TRUE(browser.source().toLocalFile().endsWith(QStringLiteral("docs/gait.md")));
    EXPECT_EQ(browser.document()->firstBlock().blockFormat().headingLevel(), 1);  // Markdown, not plain text
    EXPECT_TRUE(browser.isBackwardAvailable());
}

TEST(HelpReactions, TheHelpMenuHasTheUserGuideAndAbout) {
    QWidget window;
    QMenu menu;
    ui::populateHelpMenu(menu, window);
    ASSERT_EQ(menu.actions().size(), 2);
    EXPECT_EQ(menu.actions().at(0)->objectName(), QStringLiteral("userGuide"));
    EXPECT_EQ(menu.actions().at(0)->shortcut(), QKeySequence(QKeySequence::HelpContents));
    EXPECT_EQ(menu.actions().at(1)->objectName(), QStringLiteral("about"));
    menu.actions().at(0)->trigger();
    auto* guide = window.findChild<ui::UserGuideWindow*>();
    ASSERT_NE(guide, nullptr);
    menu.actions().at(0)->trigger();  // a second time: the same window, raised
    EXPECT_EQ(window.findChildren<ui::UserGuideWindow*>().size(), 1);
}
