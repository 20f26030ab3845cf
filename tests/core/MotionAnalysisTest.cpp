// core::MotionAnalysis: the update after an edit recomputes the edited frames' clinical angles once per range
// and re-unwraps the frames after a range when the edit changed their unwrapping, bit for bit what the whole
// series computed again gives; a curve of one DOF over a span (core/ClinicalEdit.h) sets that DOF and keeps
// the other two.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/ClinicalEdit.h"
#include "core/DefaultSkeleton.h"
#include "core/EditLayer.h"
#include "core/Error.h"
#include "core/MotionAnalysis.h"

using namespace kinema::core;

namespace {

constexpr std::size_t kFrames = 200;
const int kHipRotation = angleColumn(ClinicalJoint::Hip, Side::Left, 2);

// Kinema's skeleton walking nowhere: left hip flexed 20, abducted 5, its internal rotation turning 3.6
// degrees a frame (two whole turns: the series unwraps it to 0 .. 716.4); the left knee bending.
struct Fixture {
    Skeleton skeleton = makeDefaultSkeleton();
    SegmentCalibration cal = calibrateSegments(skeleton, findJointRoles(skeleton));
    Motion motion{kFrames, static_cast<std::size_t>(skeleton.channelCount()), 0.01};
    PoseCache poses;
    MotionAnalysis analysis;

    Fixture() {
        for (std::size_t f = 0; f < kFrames; ++f) {
            setClinicalAngles(skeleton, cal, motion.frame(f), ClinicalJoint::Hip, Side::Left,
                              {20.0, 5.0, 3.6 * static_cast<double>(f)});
            setClinicalAngles(skeleton, cal, motion.frame(f), ClinicalJoint::Knee, Side::Left,
                              {30.0 + 20.0 * std::sin(0.05 * static_cast<double>(f)), 0.0, 0.0});
        }
        poses = PoseCache(skeleton, motion);
        ClinicalAnalysis clinical;
        clinical.calibration = cal;
        clinical.angles = computeClinicalAngleSeries(cal, poses, motion.frameTimeSeconds());
        analysis = MotionAnalysis(std::move(clinical), nullptr, skeleton.jointCount());
    }
    // Gives the left hip these angles at `frame` and recomputes its pose.
    void setHip(std::size_t frame, const glm::dvec3& deg) {
        setClinicalAngles(skeleton, cal, motion.frame(frame), ClinicalJoint::Hip, Side::Left, deg);
        poses.update(skeleton, motion, frame, frame + 1);
    }
    ClinicalAngleSeries fromScratch() const {
        return computeClinicalAngleSeries(cal, PoseCache(skeleton, motion), motion.frameTimeSeconds());
    }
};

FrameRanges frames(std::initializer_list<FrameRange> ranges) {
    FrameRanges r;
    for (const FrameRange& range : ranges) r.add(range);
    return r;
}

// Bit for bit (NaN columns of unavailable joint-sides included).
::testing::AssertionResult sameAngles(const ClinicalAngleSeries& a, const ClinicalAngleSeries& b) {
    if (a.frameCount() != b.frameCount()) return ::testing::AssertionFailure() << "frame counts differ";
    for (std::size_t f = 0; f < a.frameCount(); ++f)
        if (std::memcmp(a.frame(f), b.frame(f), kAngleColumnCount * sizeof(double)) != 0)
            for (int c = 0; c < kAngleColumnCount; ++c)
                if (std::memcmp(a.frame(f) + c, b.frame(f) + c, sizeof(double)) != 0)
                    return ::testing::AssertionFailure() << "frame " << f << " " << columnName(dofOfColumn(c))
                                                         << ": " << a.value(f, c) << " vs " << b.value(f, c);
    return ::testing::AssertionSuccess();
}

}  // namespace

TEST(MotionAnalysisUpdate, TheFixtureUnwrapsTheHipRotation) {
    Fixture fx;
    EXPECT_NEAR(fx.analysis.angles().value(199, kHipRotation), 716.4, 1e-6);
}

TEST(MotionAnalysisUpdate, ARangeIsRecomputedAsTheWholeSeriesWouldBe) {
    Fixture fx;
    const ClinicalAngleSeries before = fx.analysis.angles();
    for (std::size_t f = 50; f <= 80; ++f) fx.setHip(f, {35.0, 12.0, 3.6 * static_cast<double>(f) + 10.0});
    fx.analysis.updateFrames(frames({{50, 80}}), fx.poses);
    EXPECT_TRUE(sameAngles(fx.analysis.angles(), fx.fromScratch()));
    EXPECT_NEAR(fx.analysis.angles().value(60, kHipRotation), 226.0, 1e-6);
    // The frames after keep their angles (no re-unwrapping was needed).
    for (std::size_t f = 81; f < kFrames; ++f)
        EXPECT_EQ(
            std::memcmp(fx.analysis.angles().frame(f), before.frame(f), kAngleColumnCount * sizeof(double)),
            0);
}

TEST(MotionAnalysisUpdate, FramesAfterTheRangeAreReUnwrappedWhenTheEditChangedTheirUnwrapping) {
    Fixture fx;
    // Frame 99 reads 356.4; frame 100 turned to 177.4 (within 180 of it: it stays 177.4), so frame 101's
    // 3.6 now unwraps to 3.6 rather than 363.6, and so on to the end: every later frame reads 360 less.
    fx.setHip(100, {20.0, 5.0, 177.4});
    fx.analysis.updateFrames(frames({{100, 100}}), fx.poses);
    EXPECT_NEAR(fx.analysis.angles().value(100, kHipRotation), 177.4, 1e-6);
    EXPECT_NEAR(fx.analysis.angles().value(150, kHipRotation), 540.0 - 360.0, 1e-6);
    EXPECT_TRUE(sameAngles(fx.analysis.angles(), fx.fromScratch()));
}

TEST(MotionAnalysisUpdate, WithoutTheRotationsAfterTheRangeTheFrameToGoOnFromIsReturned) {
    Fixture fx;
    fx.setHip(100, {20.0, 5.0, 177.4});
    const std::vector<std::size_t> left = fx.analysis.updateFrames(
        frames({{100, 100}}), [&](std::size_t f) { return f == 100 ? fx.poses.rotations(f) : nullptr; });
    EXPECT_EQ(left, (std::vector<std::size_t>{101}));
    EXPECT_TRUE(
        fx.analysis.updateFrames(frames({{101, 101}}), [&](std::size_t f) { return fx.poses.rotations(f); })
            .empty());
    EXPECT_TRUE(sameAngles(fx.analysis.angles(), fx.fromScratch()));
}

TEST(MotionAnalysisUpdate, SeveralRangesAndTheirUndoGiveBackTheSameBits) {
    Fixture fx;
    const ClinicalAngleSeries original = fx.analysis.angles();
    const Motion captured = fx.motion;
    fx.setHip(10, {50.0, -20.0, 200.0});
    for (std::size_t f = 100; f <= 120; ++f) fx.setHip(f, {20.0, 5.0, 177.4 + static_cast<double>(f - 100)});
    fx.setHip(190, {0.0, 0.0, 0.0});
    fx.analysis.updateFrames(frames({{10, 10}, {100, 120}, {190, 190}}), fx.poses);
    EXPECT_TRUE(sameAngles(fx.analysis.angles(), fx.fromScratch()));
    // Undo: the captured rows back, the same frames again.
    fx.motion = captured;
    fx.poses.update(fx.skeleton, fx.motion, 0, kFrames);
    fx.analysis.updateFrames(frames({{10, 10}, {100, 120}, {190, 190}}), fx.poses);
    EXPECT_TRUE(sameAngles(fx.analysis.angles(), original));
}

TEST(MotionAnalysisUpdate, TheNextFrameMayChangeOnlyWhenItsUnwrappingCan) {
    double before[kAngleColumnCount], after[kAngleColumnCount], next[kAngleColumnCount];
    for (int c = 0; c < kAngleColumnCount; ++c) before[c] = after[c] = next[c] = 10.0;
    EXPECT_FALSE(nextFrameMayChange(before, after, next));
    after[kHipRotation] = 150.0;  // 140 from the next frame's 10: unwraps as before
    EXPECT_FALSE(nextFrameMayChange(before, after, next));
    after[kHipRotation] = 195.0;  // 185 away: the next frame now unwraps to 370
    EXPECT_TRUE(nextFrameMayChange(before, after, next));
    after[kHipRotation] = 10.0;
    after[kHipRotation - 1] = 95.0;  // frontal angle past 90: the other Cardan branch may win
    EXPECT_TRUE(nextFrameMayChange(before, after, next));
}

TEST(MotionAnalysisUpdate, JointSidesAndStates) {
    Fixture fx;
    const int knee = fx.skeleton.find("LeftLeg");
    ASSERT_GE(knee, 0);
    EXPECT_EQ(fx.analysis.jointOf(ClinicalJoint::Knee, Side::Left), knee);
    ASSERT_TRUE(fx.analysis.targetOf(knee));
    EXPECT_EQ(fx.analysis.targetOf(knee)->joint, ClinicalJoint::Knee);
    EXPECT_FALSE(fx.analysis.targetOf(0));  // the hips carry no clinical joint-side
    // No norm set: nothing is analysed.
    EXPECT_EQ(fx.analysis.dofState({ClinicalJoint::Knee, Side::Left, 0}, 200.0), RangeState::NotAnalysed);
    EXPECT_EQ(fx.analysis.jointStates(5).size(), static_cast<std::size_t>(fx.skeleton.jointCount()));
    EXPECT_EQ(clinicalName(ClinicalJoint::Knee, Side::Left), "left knee");
    EXPECT_EQ(dofLabel(ClinicalJoint::Hip, 2), "internal rotation");
}

TEST(ClinicalEdit, ACurveOverASpanSetsItsDofAndKeepsTheOtherTwo) {
    Fixture fx;
    const Motion captured = fx.motion;
    const DofId flexion{ClinicalJoint::Knee, Side::Left, 0};
    const std::size_t first = 20, count = 41;
    std::vector<double> curve(count);
    for (std::size_t i = 0; i < count; ++i) curve[i] = 5.0 + static_cast<double>(i);
    const EditRegion region = dofCurveEdit(fx.skeleton, fx.cal, fx.motion, flexion, first, curve.data(),
                                           count, fx.analysis.angles().frame(first));
    EXPECT_EQ(region.first, first);
    EXPECT_EQ(region.last, first + count - 1);
    EXPECT_EQ(region.columns.size(), 3u);  // the knee joint's three rotation channels

    EditLayer layer;
    layer.restore(region);
    const Motion effective = layer.effectiveMotion(captured);
    const ClinicalAngleSeries angles =
        computeClinicalAngleSeries(fx.cal, PoseCache(fx.skeleton, effective), effective.frameTimeSeconds());
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t f = first + i;
        EXPECT_NEAR(angles.value(f, flexion), curve[i], 1e-9);
        for (int slot = 1; slot < 3; ++slot) {
            const DofId other{ClinicalJoint::Knee, Side::Left, slot};
            EXPECT_NEAR(angles.value(f, other), fx.analysis.angles().value(f, other), 1e-9);
        }
        // Other joints untouched.
        EXPECT_NEAR(angles.value(f, kHipRotation), fx.analysis.angles().value(f, kHipRotation), 1e-9);
    }
    EXPECT_EQ(captured, fx.motion);
    EXPECT_THROW(dofCurveEdit(fx.skeleton, fx.cal, fx.motion, flexion, kFrames - 2, curve.data(), 5,
                              fx.analysis.angles().frame(0)),
                 kinema::Error);
}
