// Deviation analysis on a synthetic series that crosses a limit in known places.

#include <gtest/gtest.h>

#include <cmath>

#include "core/DeviationAnalysis.h"
#include "core/Error.h"

using namespace kinema::core;

namespace {

// Knee left flexion: 0..99 frames, value = frame for 0..49, then 100 - frame (a triangle peaking at 50).
ClinicalAngleSeries triangle() {
    ClinicalAngleSeries s(100, 0.01);
    s.setAvailable(ClinicalJoint::Knee, Side::Left, true);
    s.setAvailable(ClinicalJoint::Knee, Side::Right, true);
    for (std::size_t f = 0; f < 100; ++f) {
        const double v = f < 50 ? static_cast<double>(f) : 100.0 - static_cast<double>(f);
        s.frame(f)[angleColumn(ClinicalJoint::Knee, Side::Left, 0)] = v;
        s.frame(f)[angleColumn(ClinicalJoint::Knee, Side::Right, 0)] = 0.5 * v;
        s.frame(f)[angleColumn(ClinicalJoint::Knee, Side::Left, 1)] = f == 10 ? 6.0 : (f == 20 ? 4.0 : 0.0);
    }
    return s;
}

NormSet norms() {
    NormSet n;
    n.id = "test";
    n.zeroToleranceDeg = 5.0;
    n.setLimit(ClinicalJoint::Knee, 0, {-5.0, 40.0});
    n.setLimit(ClinicalJoint::Knee, 1, {0.0, 0.0});
    return n;
}

const DeviationRow& row(const DeviationReport& r, Side side, int slot) {
    for (const auto& x : r.rows)
        if (x.dof.joint == ClinicalJoint::Knee && x.dof.side == side && x.dof.slot == slot) return x;
    throw std::runtime_error("row missing");
}

}  // namespace

TEST(DeviationAnalysis, EpisodesPeakAndPercentAreExact) {
    const DeviationReport r = analyzeDeviations(triangle(), norms());
    const DeviationRow& k = row(r, Side::Left, 0);
    // Above 40 at frames 41..59 (values 41..50..41): 19 frames.
    EXPECT_EQ(k.framesOutside, 19u);
    EXPECT_DOUBLE_EQ(k.framesOutsidePct, 19.0);
    ASSERT_EQ(k.episodes.size(), 1u);
    EXPECT_EQ(k.episodes[0].startFrame, 41u);
    EXPECT_EQ(k.episodes[0].endFrame, 59u);
    EXPECT_EQ(k.episodes[0].peakFrame, 50u);
    EXPECT_DOUBLE_EQ(k.episodes[0].peakValueDeg, 50.0);
    EXPECT_DOUBLE_EQ(k.worstExceedanceDeg, 10.0);
    EXPECT_EQ(k.worstFrame, 50u);
    EXPECT_DOUBLE_EQ(k.worstTimeSeconds, 0.5);
    EXPECT_DOUBLE_EQ(k.minDeg, 0.0);
    EXPECT_DOUBLE_EQ(k.maxDeg, 50.0);
    EXPECT_DOUBLE_EQ(k.rangeDeg, 50.0);
    EXPECT_EQ(k.severity, Severity::Outside);
    const DeviationRow& right = row(r, Side::Right, 0);  // peaks at 25: within
    EXPECT_EQ(right.severity, Severity::Within);
    EXPECT_EQ(right.framesOutside, 0u);
    EXPECT_TRUE(right.episodes.empty());
}

TEST(DeviationAnalysis, ZeroEntryUsesToleranceAndBorderlineMargin) {
    const DeviationReport r = analyzeDeviations(triangle(), norms());
    const DeviationRow& a = row(r, Side::Left, 1);  // 6 at frame 10 (1 beyond +-5), 4 at frame 20 (inside)
    EXPECT_EQ(a.framesOutside, 1u);
    EXPECT_DOUBLE_EQ(a.worstExceedanceDeg, 1.0);
    EXPECT_EQ(a.severity, Severity::Borderline);
    EXPECT_DOUBLE_EQ(*a.effective.maxDeg, 5.0);
    EXPECT_DOUBLE_EQ(*a.normal.maxDeg, 0.0);
    DeviationOptions strict;
    strict.borderlineMarginDeg = 0.5;
    EXPECT_EQ(row(analyzeDeviations(triangle(), norms(), strict), Side::Left, 1).severity, Severity::Outside);
}

TEST(DeviationAnalysis, FrameRangeSummaryAndAsymmetry) {
    DeviationOptions o;
    o.firstFrame = 55;
    o.lastFrame = 70;
    const DeviationReport r = analyzeDeviations(triangle(), norms(), o);
    const DeviationRow& k = row(r, Side::Left, 0);
    EXPECT_EQ(k.frameCount, 15u);
    EXPECT_EQ(k.framesOutside, 5u);  // 55..59
    ASSERT_EQ(k.episodes.size(), 1u);
    EXPECT_EQ(k.episodes[0].startFrame, 55u);
    EXPECT_EQ(k.episodes[0].peakFrame, 55u);
    bool found = false;
    for (const auto& s : r.summaries)
        if (s.joint == ClinicalJoint::Knee && s.side == Side::Left) {
            found = true;
            EXPECT_EQ(s.worstSlot, 0);
            EXPECT_EQ(s.severity,
                      Severity::Borderline);  // 45 at frame 55: 5 beyond 40, within the 5-degree margin
            EXPECT_DOUBLE_EQ(s.worstExceedanceDeg, 5.0);
        }
    EXPECT_TRUE(found);
    const DeviationReport full = analyzeDeviations(triangle(), norms());
    for (const auto& a : full.asymmetries)
        if (a.joint == ClinicalJoint::Knee && a.slot == 0) {
            EXPECT_DOUBLE_EQ(a.rangeDiffDeg, 25.0);
            EXPECT_DOUBLE_EQ(a.peakDiffDeg, 25.0);
        }
    o.firstFrame = 100;
    EXPECT_THROW(analyzeDeviations(triangle(), norms(), o), kinema::Error);
}

TEST(DeviationAnalysis, LeadingTPoseFramesAreCounted) {
    std::vector<Joint> js(2);
    js[0].name = "Hips";
    js[0].channels = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
    js[1].name = "Leg";
    js[1].parent = 0;
    js[1].channels = js[0].channels;
    const Skeleton s(js);
    Motion m(10, 6, 0.01);
    for (std::size_t f = 3; f < 10; ++f) m.value(f, 3) = 40.0 + static_cast<double>(f);
    EXPECT_EQ(countLeadingReferenceFrames(s, m), 3u);
    Motion smooth(10, 6, 0.01);
    for (std::size_t f = 0; f < 10; ++f) smooth.value(f, 3) = static_cast<double>(f);
    EXPECT_EQ(countLeadingReferenceFrames(s, smooth), 0u);
}
