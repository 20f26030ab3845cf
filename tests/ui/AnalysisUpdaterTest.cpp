// AnalysisUpdater computes the analysis of a freshly loaded document (the loader leaves it out so that
// the first frame shows sooner), and a document replaced meanwhile gets its own analysis only; a change of
// analysis choices analyses again from scratch, edits made meanwhile included.

#include <atomic>
#include <cmath>

#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "ui/document/AnalysisUpdater.h"
#include "ui/document/Document.h"
#include "ui/document/FileLoader.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/NormLibrary.h"
#include "ui/document/SetChannelValuesCommand.h"

using namespace kinema;

namespace {

std::unique_ptr<ui::DocumentContent> load(const QString& source) { return test::loadedContent(source); }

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

// A change of analysis choices analyses from scratch in the background, reading the document's motion and
// poses in place; an edit made meanwhile waits for that job (never writes under it) and is in the result.
TEST(AnalysisUpdaterTest, AnEditDuringAFullAnalysisWaitsAndIsInTheResult) {
    ui::Document doc;
    ui::AnalysisUpdater updater(&doc);
    updater.setNormSet(ui::defaultNormSet());
    doc.setContent(load(test::bigBvhFile()));
    updater.waitForIdle();
    ASSERT_TRUE(doc.analysis());
    const auto before = doc.analysis();

    ui::AnalysisChoices choices;
    choices.referenceFrame = 10;
    doc.setAnalysisChoices(choices);
    ASSERT_TRUE(updater.isBusy());
    const int frame = 500;
    const int knee = before->jointOf(core::ClinicalJoint::Knee, core::Side::Left);
    ASSERT_GE(knee, 0);
    const int column = doc.skeleton().joint(knee).rotationColumn[0];
    doc.undoStack()->push(new ui::SetChannelValuesCommand(
        &doc, frame, {{column, doc.motion().value(frame, static_cast<std::size_t>(column)) + 25.0}}, "edit"));
    updater.waitForIdle();

    const auto after = doc.analysis();
    ASSERT_TRUE(after);
    EXPECT_EQ(after->choices().referenceFrame, std::optional<std::size_t>(10));
    // The edited frame's angles are those of the edited pose, with the new calibration.
    double expected[core::kAngleColumnCount];
    core::computeClinicalAngles(after->calibration(), doc.poses().rotations(frame), after->angles().frame(frame - 1),
                                expected);
    for (int c = 0; c < core::kAngleColumnCount; ++c) {
        const double v = after->angles().value(frame, c);
        if (std::isnan(expected[c])) continue;
        EXPECT_NEAR(v, expected[c], 1e-9) << core::columnName(core::dofOfColumn(c));
    }
    EXPECT_GT(std::abs(after->angles().value(frame, core::angleColumn(core::ClinicalJoint::Knee, core::Side::Left, 0)) -
                       before->angles().value(frame, core::angleColumn(core::ClinicalJoint::Knee, core::Side::Left, 0))),
              1.0);
}
