// Edits over ranges through the document: a curve of one DOF over a span of 1,000+ frames (what the chart's
// Bézier editing will push) updates the effective motion, the poses and the table's analysis as one range,
// exactly as recomputing them from scratch; its undo leaves no trace (motion, poses and analysis bit for bit
// as before); steps of one gesture merge into one undo step.

#include <atomic>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>
#include <QSignalSpy>

#include "UiTestSupport.h"
#include "core/ClinicalEdit.h"
#include "core/DefaultSkeleton.h"
#include "core/Error.h"
#include "support/TestData.h"
#include "ui/document/AnalysisUpdater.h"
#include "ui/panels/DeviationTableModel.h"
#include "ui/document/Document.h"
#include "ui/document/FileLoader.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/NormLibrary.h"
#include "ui/document/SetChannelValuesCommand.h"
#include "ui/document/SetDofCurveCommand.h"
#include "ui/document/UndoCommandIds.h"

using namespace kinema;

namespace {

std::unique_ptr<ui::DocumentContent> load(const QString& source) { return test::loadedContent(source); }

// The poses as plain arrays (PoseCache is not copyable), to compare bit for bit.
struct PoseCopy {
    std::vector<glm::dvec3> positions;
    std::vector<glm::dquat> rotations;
    explicit PoseCopy(const core::PoseCache& p) {
        const std::size_t n = p.frameCount() * static_cast<std::size_t>(p.jointCount());
        if (n == 0) return;
        positions.assign(p.positions(0), p.positions(0) + n);
        rotations.assign(p.rotations(0), p.rotations(0) + n);
    }
    bool operator==(const PoseCopy& o) const {
        return positions.size() == o.positions.size() && rotations.size() == o.rotations.size() &&
               std::memcmp(positions.data(), o.positions.data(), positions.size() * sizeof(glm::dvec3)) ==
                   0 &&
               std::memcmp(rotations.data(), o.rotations.data(), rotations.size() * sizeof(glm::dquat)) == 0;
    }
};

bool sameBits(const core::ClinicalAngleSeries& a, const core::ClinicalAngleSeries& b) {
    if (a.frameCount() != b.frameCount()) return false;
    return a.frameCount() == 0 || std::memcmp(a.frame(0), b.frame(0),
                                              a.frameCount() * core::kAngleColumnCount * sizeof(double)) == 0;
}

void expectAnglesNear(const core::ClinicalAngleSeries& a, const core::ClinicalAngleSeries& b,
                      double tolerance) {
    ASSERT_EQ(a.frameCount(), b.frameCount());
    for (std::size_t f = 0; f < a.frameCount(); ++f)
        for (int c = 0; c < core::kAngleColumnCount; ++c) {
            const double x = a.value(f, c), y = b.value(f, c);
            if (std::isnan(x) && std::isnan(y)) continue;
            ASSERT_NEAR(x, y, tolerance) << "frame " << f << " " << core::columnName(core::dofOfColumn(c));
        }
}

void expectRowNear(const core::DeviationRow& a, const core::DeviationRow& b, double tolerance) {
    const std::string what = core::columnName(a.dof);
    EXPECT_TRUE(a.dof == b.dof) << what;
    EXPECT_EQ(a.frameCount, b.frameCount) << what;
    EXPECT_NEAR(a.minDeg, b.minDeg, tolerance) << what;
    EXPECT_NEAR(a.maxDeg, b.maxDeg, tolerance) << what;
    EXPECT_NEAR(a.rangeDeg, b.rangeDeg, tolerance) << what;
    EXPECT_EQ(a.minFrame, b.minFrame) << what;
    EXPECT_EQ(a.maxFrame, b.maxFrame) << what;
    EXPECT_EQ(a.framesOutside, b.framesOutside) << what;
    EXPECT_NEAR(a.worstExceedanceDeg, b.worstExceedanceDeg, tolerance) << what;
    EXPECT_EQ(a.worstFrame, b.worstFrame) << what;
    EXPECT_EQ(a.episodes.size(), b.episodes.size()) << what;
    EXPECT_EQ(a.severity, b.severity) << what;
}

void expectReportNear(const core::DeviationReport& a, const core::DeviationReport& b, double tolerance) {
    EXPECT_EQ(a.firstFrame, b.firstFrame);
    EXPECT_EQ(a.lastFrame, b.lastFrame);
    ASSERT_EQ(a.rows.size(), b.rows.size());
    for (std::size_t i = 0; i < a.rows.size(); ++i) expectRowNear(a.rows[i], b.rows[i], tolerance);
    ASSERT_EQ(a.summaries.size(), b.summaries.size());
    for (std::size_t i = 0; i < a.summaries.size(); ++i) {
        EXPECT_EQ(a.summaries[i].severity, b.summaries[i].severity);
        EXPECT_NEAR(a.summaries[i].worstExceedanceDeg, b.summaries[i].worstExceedanceDeg, tolerance);
    }
    ASSERT_EQ(a.asymmetries.size(), b.asymmetries.size());
    for (std::size_t i = 0; i < a.asymmetries.size(); ++i)
        EXPECT_NEAR(a.asymmetries[i].rangeDiffDeg, b.asymmetries[i].rangeDiffDeg, tolerance);
}

QString tableText(std::shared_ptr<const ui::MotionAnalysis> analysis) {
    ui::DeviationTableModel model;
    model.setAnalysis(std::move(analysis));
    return model.toText();
}

// A curve for `dof` over [first, first + count): its current angles plus a bump of `bumpDeg` at the middle.
std::vector<double> bumpedCurve(const ui::MotionAnalysis& a, core::DofId dof, std::size_t first,
                                std::size_t count, double bumpDeg) {
    std::vector<double> curve(count);
    for (std::size_t i = 0; i < count; ++i) {
        const double s =
            std::sin(3.14159265358979323846 * static_cast<double>(i) / static_cast<double>(count - 1));
        curve[i] = a.angles().value(first + i, dof) + bumpDeg * s * s;
    }
    return curve;
}

// Opens `source`, edits `dof` over frames [first, first + count) and checks the result against the analysis
// computed again from scratch (same calibration), then that undo gives back every bit.
void checkSpanEdit(const QString& source, core::DofId dof, std::size_t first, std::size_t count,
                   bool alsoCreate) {
    ui::Document doc;
    ui::AnalysisUpdater updater(&doc);
    updater.setNormSet(ui::defaultNormSet());
    doc.setContent(load(source));
    ASSERT_TRUE(doc.hasContent());
    updater.waitForIdle();
    ASSERT_TRUE(doc.analysis()) << doc.analysisError().toStdString();
    ASSERT_GE(static_cast<std::size_t>(doc.frameCount()), first + count);
    const auto before = doc.analysis();
    const core::Motion motionBefore = doc.motion();
    const PoseCopy posesBefore(doc.poses());
    const QString tableBefore = tableText(before);

    QSignalSpy changed(&doc, &ui::Document::framesChanged);
    const std::vector<double> curve = bumpedCurve(*before, dof, first, count, 25.0);
    doc.undoStack()->push(new ui::SetDofCurveCommand(&doc, dof, static_cast<int>(first), curve, "curve"));
    ASSERT_EQ(changed.count(), 1);  // one range, not one signal per frame
    EXPECT_EQ(changed.at(0).at(0).toInt(), static_cast<int>(first));
    EXPECT_EQ(changed.at(0).at(1).toInt(), static_cast<int>(first + count - 1));
    EXPECT_FALSE(doc.analysisIsCurrent());
    updater.waitForIdle();
    ASSERT_TRUE(doc.analysisIsCurrent());
    const auto after = doc.analysis();

    // The effective motion is captured + edits; the captured motion is untouched.
    EXPECT_EQ(doc.capturedMotion(), motionBefore);
    EXPECT_EQ(doc.motion(), doc.edits().effectiveMotion(doc.capturedMotion()));
    EXPECT_EQ(doc.edits().size(), 3 * count);
    EXPECT_EQ(doc.edits().editedFrameCount(), count);
    // The poses are those of the effective motion computed again.
    const core::PoseCache fresh(doc.skeleton(), doc.motion());
    EXPECT_TRUE(PoseCopy(doc.poses()) == PoseCopy(fresh));
    // The analysis is that of the effective motion with the same calibration.
    const core::ClinicalAngleSeries angles =
        core::computeClinicalAngleSeries(after->calibration(), fresh, doc.frameTimeSeconds());
    expectAnglesNear(after->angles(), angles, 1e-9);
    const core::DeviationReport report =
        core::analyzeDeviations(angles, after->norms(), after->clinical().deviationOptions());
    expectReportNear(after->report(), report, 1e-9);
    for (std::size_t i = 0; i < count; ++i)
        ASSERT_NEAR(after->angles().value(first + i, dof), curve[i], 1e-9);
    if (alsoCreate) {
        // Kinema's own skeleton is calibrated by construction: the whole pipeline run again agrees too.
        const ui::AnalysisResult scratch =
            ui::MotionAnalysis::create(doc.skeleton(), doc.motion(), fresh, ui::defaultNormSet());
        ASSERT_TRUE(scratch.analysis) << scratch.error;
        expectAnglesNear(after->angles(), scratch.analysis->angles(), 1e-9);
        expectReportNear(after->report(), scratch.analysis->report(), 1e-9);
        EXPECT_EQ(tableText(after), tableText(scratch.analysis));
    }
    EXPECT_NE(tableText(after), tableBefore);  // a 25 degree bump shows in the table

    // Undo removes it completely.
    doc.undoStack()->undo();
    updater.waitForIdle();
    EXPECT_TRUE(doc.edits().empty());
    EXPECT_EQ(doc.motion(), motionBefore);
    EXPECT_TRUE(PoseCopy(doc.poses()) == posesBefore);
    ASSERT_TRUE(doc.analysis());
    EXPECT_TRUE(sameBits(doc.analysis()->angles(), before->angles()));
    expectReportNear(doc.analysis()->report(), before->report(), 0.0);
    EXPECT_EQ(tableText(doc.analysis()), tableBefore);
    EXPECT_FALSE(doc.isModified());
}

}  // namespace

TEST(EditRangeTest, ACurveOverASpanUpdatesPosesAndTheTableAsFromScratchAndUndoLeavesNoTrace) {
    // The demo baked long (Kinema's skeleton), 1,500 frames of the left knee's flexion.
    checkSpanEdit(test::bigBvhFile(), {core::ClinicalJoint::Knee, core::Side::Left, 0}, 2000, 1500, true);
}

TEST(EditRangeTest, ALongCurveIsAnalysedReadingThePosesInPlace) {
    // More frames than AnalysisUpdater copies: the job reads the document's poses (an edit would wait).
    static_assert(ui::AnalysisUpdater::kCopiedFrames < 6000);
    checkSpanEdit(test::bigBvhFile(), {core::ClinicalJoint::Hip, core::Side::Right, 0}, 10000, 6000, true);
}

TEST(EditRangeTest, ACurveOverAWholeRealCapture) {
    // A real capture (segment frames calibrated from the motion): its right knee's flexion over every frame.
    // (Not a DOF near 90 degrees of abduction: there a value read back may be the other, equivalent Cardan
    // triple, 180 - abduction with flexion and rotation turned by 180, which the chart will have to show.)
    const std::filesystem::path file = test::sharedDataDir() / "bvh" / "rokoko_jesse_dance_100fps.bvh";
    std::atomic<bool> cancel{false};
    const auto content = ui::FileLoader::loadNow(QString::fromStdString(file.string()), cancel).content;
    ASSERT_TRUE(content);
    const auto frames = content->poses->frameCount();
    ASSERT_GE(frames, 1000u);
    checkSpanEdit(QString::fromStdString(file.string()), {core::ClinicalJoint::Knee, core::Side::Right, 0}, 0,
                  frames, false);
}

// An edit after which the frames that follow unwrap differently, to the end of the motion: the job that
// analyses the edited frame from a copy of its poses leaves them to a second job, which reads the poses in
// place; the result is the whole series computed again.
TEST(EditRangeTest, AnEditThatChangesTheUnwrappingAfterItIsFollowedToTheEnd) {
    // Kinema's skeleton with the left hip's internal rotation turning 3.6 degrees a frame: 0 .. 716.4.
    auto content = std::make_unique<ui::DocumentContent>();
    content->bvh.skeleton = core::makeDefaultSkeleton();
    const core::Skeleton& s = content->bvh.skeleton;
    const core::SegmentCalibration cal = core::calibrateSegments(s, core::findJointRoles(s));
    core::Motion motion(200, static_cast<std::size_t>(s.channelCount()), 0.01);
    for (std::size_t f = 0; f < 200; ++f)
        core::setClinicalAngles(s, cal, motion.frame(f), core::ClinicalJoint::Hip, core::Side::Left,
                                {20.0, 5.0, 3.6 * static_cast<double>(f)});
    content->bvh.motion = motion;
    *content->effective = motion;
    *content->poses = core::PoseCache(s, motion);
    ui::Document doc;
    ui::AnalysisUpdater updater(&doc);
    updater.setNormSet(ui::defaultNormSet());
    doc.setContent(std::move(content));
    updater.waitForIdle();
    ASSERT_TRUE(doc.analysis()) << doc.analysisError().toStdString();
    const core::DofId rotation{core::ClinicalJoint::Hip, core::Side::Left, 2};
    ASSERT_NEAR(doc.analysis()->angles().value(150, rotation), 540.0, 1e-6);

    // Frame 100 turned to 177.4 (from 360): frame 101 and every one after now read 360 less.
    const auto values =
        core::clinicalFrameEdit(s, doc.analysis()->calibration(), doc.motion().frame(100),
                                core::ClinicalJoint::Hip, core::Side::Left, {20.0, 5.0, 177.4});
    doc.undoStack()->push(new ui::SetChannelValuesCommand(&doc, 100, values, "turn"));
    updater.waitForIdle();
    ASSERT_TRUE(doc.analysisIsCurrent());
    const auto after = doc.analysis();
    EXPECT_NEAR(after->angles().value(100, rotation), 177.4, 1e-6);
    EXPECT_NEAR(after->angles().value(150, rotation), 180.0, 1e-6);
    const core::ClinicalAngleSeries fresh =
        core::computeClinicalAngleSeries(after->calibration(), core::PoseCache(s, doc.motion()), 0.01);
    EXPECT_TRUE(sameBits(after->angles(), fresh));
    const core::DeviationReport report =
        core::analyzeDeviations(fresh, after->norms(), after->clinical().deviationOptions());
    expectReportNear(after->report(), report, 0.0);
}

TEST(EditRangeTest, StepsOfOneGestureMergeIntoOneUndoStep) {
    ui::Document doc;
    doc.setContent(test::demoContent());
    ASSERT_TRUE(doc.analysis());
    const auto before = doc.motion();
    const core::DofId dof{core::ClinicalJoint::Hip, core::Side::Left, 0};
    // A drag: three steps over frames that overlap, then a step of another gesture.
    for (int step = 1; step <= 3; ++step) {
        const std::size_t first = 40 + 10 * static_cast<std::size_t>(step);
        const auto curve = bumpedCurve(*doc.analysis(), dof, first, 60, 3.0 * step);
        doc.undoStack()->push(
            new ui::SetDofCurveCommand(&doc, dof, static_cast<int>(first), curve, "drag", 11));
    }
    EXPECT_EQ(doc.undoStack()->count(), 1);
    const auto* merged = static_cast<const ui::SetDofCurveCommand*>(doc.undoStack()->command(0));
    EXPECT_EQ(merged->id(), ui::kUndoSetDofCurve);
    EXPECT_EQ(merged->after().first, 50u);
    EXPECT_EQ(merged->after().last, 129u);
    const auto afterDrag = doc.motion();
    doc.undoStack()->push(new ui::SetDofCurveCommand(
        &doc, dof, 200, bumpedCurve(*doc.analysis(), dof, 200, 20, 5.0), "another", 12));
    EXPECT_EQ(doc.undoStack()->count(), 2);
    doc.undoStack()->undo();
    EXPECT_EQ(doc.motion(), afterDrag);
    doc.undoStack()->undo();  // the whole drag at once
    EXPECT_EQ(doc.motion(), before);
    EXPECT_TRUE(doc.edits().empty());
    doc.undoStack()->redo();
    EXPECT_EQ(doc.motion(), afterDrag);
}

TEST(EditRangeTest, EditsOfDifferentKindsOrGesturesDoNotMerge) {
    ui::Document doc;
    doc.setContent(test::demoContent());
    const int knee = doc.analysis()->jointOf(core::ClinicalJoint::Knee, core::Side::Left);
    const int column = doc.skeleton().joint(knee).rotationColumn[0];
    doc.undoStack()->push(new ui::SetChannelValuesCommand(&doc, 10, {{column, 5.0}}, "value", 3));
    doc.undoStack()->push(new ui::SetChannelValuesCommand(&doc, 10, {{column, 6.0}}, "value", 4));
    const core::DofId dof{core::ClinicalJoint::Knee, core::Side::Left, 0};
    doc.undoStack()->push(new ui::SetDofCurveCommand(&doc, dof, 10, {20.0, 21.0}, "curve", 4));
    EXPECT_EQ(doc.undoStack()->count(), 3);
    EXPECT_NE(ui::kUndoSetChannelValues, ui::kUndoSetDofCurve);
}

TEST(EditRangeTest, ACurveNeedsAnAnalysisAndFramesInTheMotion) {
    ui::Document doc;
    auto content = test::demoContent();
    const int frames = static_cast<int>(content->poses->frameCount());
    doc.setContent(std::move(content));
    const core::DofId dof{core::ClinicalJoint::Knee, core::Side::Left, 0};
    EXPECT_THROW(ui::SetDofCurveCommand(&doc, dof, frames - 1, {1.0, 2.0}, "beyond"), Error);
    EXPECT_THROW(ui::SetDofCurveCommand(&doc, dof, -1, {1.0}, "before"), Error);
    doc.setAnalysis(nullptr, QStringLiteral("none"));
    EXPECT_THROW(ui::SetDofCurveCommand(&doc, dof, 0, {1.0}, "no analysis"), Error);
}

// While an edit is not analysed yet, a curve's other DOFs come from the poses: the same as from the analysis.
TEST(EditRangeTest, ACurveBeforeTheAnalysisCaughtUpKeepsTheOtherDofsAsEdited) {
    ui::Document doc;
    doc.setContent(test::demoContent());
    ASSERT_TRUE(doc.analysisIsCurrent());
    const core::DofId flexion{core::ClinicalJoint::Knee, core::Side::Left, 0};
    const core::DofId rotation{core::ClinicalJoint::Knee, core::Side::Left, 2};
    // A curve on the rotation, not analysed (no updater here), then one on the flexion.
    doc.undoStack()->push(
        new ui::SetDofCurveCommand(&doc, rotation, 30, std::vector<double>(20, 12.0), "rotation"));
    EXPECT_FALSE(doc.analysisIsCurrent());
    doc.undoStack()->push(
        new ui::SetDofCurveCommand(&doc, flexion, 30, std::vector<double>(20, 40.0), "flexion"));
    const core::ClinicalAngleSeries angles =
        core::computeClinicalAngleSeries(doc.analysis()->calibration(), doc.poses(), doc.frameTimeSeconds());
    for (std::size_t f = 30; f < 50; ++f) {
        EXPECT_NEAR(angles.value(f, flexion), 40.0, 1e-9);
        EXPECT_NEAR(angles.value(f, rotation), 12.0, 1e-9);
    }
}
