// An edit made while the first analysis of a freshly loaded file runs (that job reads the document's motion
// and poses in place) waits for the job and is analysed by the next one. Under ThreadSanitizer (preset tsan)
// this shows that no edit writes the poses or the motion under a running job.

#include <atomic>
#include <chrono>
#include <cmath>

#include <QCoreApplication>

#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "ui/document/AnalysisUpdater.h"
#include "ui/document/Document.h"
#include "ui/document/FileLoader.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/NormLibrary.h"
#include "ui/document/SetChannelValuesCommand.h"

using namespace kinema;

TEST(EditDuringAnalysisTest, AnEditDuringTheFirstAnalysisOfALoadedFileWaitsAndIsInTheResult) {
    ui::Document doc;
    ui::AnalysisUpdater updater(&doc);
    updater.setNormSet(ui::defaultNormSet());
    std::atomic<bool> cancel{false};
    ui::LoadOutcome loaded = ui::FileLoader::loadNow(test::bigBvhFile(), cancel);  // 300 gait cycles
    ASSERT_TRUE(loaded.content) << loaded.error.toStdString();
    doc.setContent(std::move(loaded.content));
    ASSERT_FALSE(doc.analysis());
    // The first analysis starts once the event loop turns (after the first frame is drawn); from then on
    // the updater is busy until the result is installed, which needs the event loop again.
    QCoreApplication::processEvents();
    ASSERT_TRUE(updater.isBusy());

    // A raw channel edit (no analysis needed): the left knee's first rotation channel, +25 degrees.
    const int frame = 500;
    const int knee = doc.skeleton().find("LeftLeg");
    ASSERT_GE(knee, 0);
    const int column = doc.skeleton().joint(knee).rotationColumn[0];
    const double captured = doc.capturedMotion().value(frame, static_cast<std::size_t>(column));
    const auto start = std::chrono::steady_clock::now();
    doc.undoStack()->push(new ui::SetChannelValuesCommand(&doc, frame, {{column, captured + 25.0}}, "edit"));
    const auto waitedMs =
        std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start).count();
    ::testing::Test::RecordProperty("edit_waited_ms", static_cast<int>(waitedMs));
    // The edit waited for the job that reads the document's poses (without the wait the job was still
    // working here and read the poses the edit rewrote).
    EXPECT_FALSE(updater.isJobWorking()) << "the edit did not wait for the analysis reading the document";
    EXPECT_DOUBLE_EQ(doc.motion().value(frame, static_cast<std::size_t>(column)), captured + 25.0);

    updater.waitForIdle();
    const auto analysis = doc.analysis();
    ASSERT_TRUE(analysis) << doc.analysisError().toStdString();
    // The edited frame's angles are those of the edited pose.
    double expected[core::kAngleColumnCount];
    core::computeClinicalAngles(analysis->calibration(), doc.poses().rotations(frame),
                                analysis->angles().frame(frame - 1), expected);
    int compared = 0;
    for (int c = 0; c < core::kAngleColumnCount; ++c) {
        if (std::isnan(expected[c])) continue;
        EXPECT_NEAR(analysis->angles().value(frame, c), expected[c], 1e-9) << core::columnName(core::dofOfColumn(c));
        ++compared;
    }
    EXPECT_GT(compared, 0);
}
