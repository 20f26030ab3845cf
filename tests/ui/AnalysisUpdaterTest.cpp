// AnalysisUpdater computes the analysis of a freshly loaded document (the loader leaves it out so that
// the first frame shows sooner), and a document replaced meanwhile gets its own analysis only.

#include <atomic>

#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "ui/AnalysisUpdater.h"
#include "ui/Document.h"
#include "ui/FileLoader.h"
#include "ui/MotionAnalysis.h"
#include "ui/NormLibrary.h"

using namespace kinema;

namespace {

std::unique_ptr<ui::DocumentContent> load(const QString& source) {
    std::atomic<bool> cancel{false};
    ui::LoadOutcome outcome = ui::FileLoader::loadNow(source, cancel);
    EXPECT_TRUE(outcome.content) << outcome.error.toStdString();
    return std::move(outcome.content);
}

TEST(AnalysisUpdaterTest, ALoadedDocumentGetsItsAnalysisInTheBackground) {
    ui::Document doc;
    ui::AnalysisUpdater updater(&doc);
    updater.setNormSet(ui::defaultNormSet());
    auto content = load(QStringLiteral("demo:normal"));
    ASSERT_TRUE(content);
    EXPECT_FALSE(content->analysis);  // not part of loading
    const auto frames = content->poses->frameCount();
    doc.setContent(std::move(content));
    EXPECT_TRUE(updater.isBusy());
    EXPECT_FALSE(doc.analysis());
    ASSERT_TRUE(test::waitUntil([&] { return doc.analysis() != nullptr; }));
    EXPECT_FALSE(updater.isBusy());  // busy until the result is installed, not only computed
    EXPECT_EQ(doc.analysis()->angles().frameCount(), frames);
    EXPECT_FALSE(doc.analysis()->report().rows.empty());
}

TEST(AnalysisUpdaterTest, ReplacingTheDocumentDuringTheAnalysisKeepsOnlyTheNewOnesResult) {
    ui::Document doc;
    ui::AnalysisUpdater updater(&doc);
    updater.setNormSet(ui::defaultNormSet());
    doc.setContent(load(test::bigBvhFile()));  // long enough to still run below
    ASSERT_TRUE(updater.isBusy());
    auto demo = load(QStringLiteral("demo:normal"));
    const auto demoFrames = demo->poses->frameCount();
    doc.setContent(std::move(demo));  // frees the big file's content while its analysis still reads it
    updater.waitForIdle();
    ASSERT_TRUE(doc.analysis());
    EXPECT_EQ(doc.analysis()->angles().frameCount(), demoFrames);
}

}  // namespace
