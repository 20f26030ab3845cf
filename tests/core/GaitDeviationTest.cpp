// Clinical angles judged against a gait band: per frame at its percent of the cycle, in Kinema's signs,
// only inside cycles, severity by how far and for how long.

#include <gtest/gtest.h>

#include <cmath>

#include "core/Error.h"
#include "core/GaitDeviation.h"

using namespace kinema;
using core::ClinicalJoint;
using core::GaitVariable;
using core::Severity;
using core::Side;

namespace {

double kneeMean(double p) {
    return 30.0 + 20.0 * std::sin(2.0 * M_PI * p / 100.0);
}

// Plug-in Gait signs: hip adduction 5 +- 1, knee flexion a wave +- 5, ankle dorsiflexion 0 +- 5, ...
core::GaitBand band() {
    core::GaitBand b;
    b.id = "b";
    auto set = [&b](GaitVariable v, double (*mean)(double), double sd) {
        core::GaitBandCurve c;
        for (int p = 0; p < core::kCyclePoints; ++p) {
            c.mean[static_cast<std::size_t>(p)] = mean(p);
            c.sd[static_cast<std::size_t>(p)] = sd;
        }
        b.curves[static_cast<std::size_t>(v)] = c;
    };
    set(
        GaitVariable::HipFlexion, [](double) { return 10.0; }, 2.0);
    set(
        GaitVariable::HipAdduction, [](double) { return 5.0; }, 1.0);
    set(
        GaitVariable::HipRotation, [](double) { return 0.0; }, 5.0);
    set(GaitVariable::KneeFlexion, kneeMean, 5.0);
    set(
        GaitVariable::KneeAdduction, [](double) { return 0.0; }, 2.0);
    set(
        GaitVariable::KneeRotation, [](double) { return 0.0; }, 5.0);
    set(
        GaitVariable::AnkleDorsiflexion, [](double) { return 0.0; }, 5.0);
    return b;
}

// Left cycles [0, 100) and [100, 200), right [50, 150): 100 frames each, so a frame's percent is its offset.
std::vector<core::GaitCycle> cycles() {
    auto c = [](Side s, double start) {
        core::GaitCycle g;
        g.side = s;
        g.start = start;
        g.footOff = start + 60.0;
        g.end = start + 100.0;
        return g;
    };
    return {c(Side::Left, 0.0), c(Side::Right, 50.0), c(Side::Left, 100.0)};
}

struct Walk {
    core::ClinicalAngleSeries s{260, 0.01};
    Walk() {
        for (ClinicalJoint j : {ClinicalJoint::Hip, ClinicalJoint::Knee, ClinicalJoint::Ankle})
            for (Side side : core::kBothSides) s.setAvailable(j, side, true);
    }
    void set(ClinicalJoint j, Side side, int slot, std::size_t f, double v) {
        s.frame(f)[core::angleColumn(j, side, slot)] = v;
    }
};

const core::DeviationRow& row(const core::DeviationReport& r, ClinicalJoint j, Side s, int slot) {
    for (const auto& x : r.rows)
        if (x.dof == core::DofId{j, s, slot}) return x;
    throw Error("no row");
}

double percentOf(std::size_t f, Side s) {
    const double start = s == Side::Left ? 0.0 : 50.0;
    return std::fmod(static_cast<double>(f) - start + 200.0, 100.0);
}

}  // namespace

TEST(GaitDeviation, LimitsAreTheBandInKinemasSigns) {
    const core::GaitBand b = band();
    const auto knee = core::bandLimitsAt(b, ClinicalJoint::Knee, 0, 25.0);
    ASSERT_TRUE(knee);
    EXPECT_NEAR(*knee->minDeg, 50.0 - 10.0, 1e-12);
    EXPECT_NEAR(*knee->maxDeg, 50.0 + 10.0, 1e-12);
    // Kinema's hip abduction is minus the band's adduction: 5 +- 1 adduction is -7..-3 abduction.
    const auto hip = core::bandLimitsAt(b, ClinicalJoint::Hip, 1, 40.0, 2.0);
    EXPECT_NEAR(*hip->minDeg, -7.0, 1e-12);
    EXPECT_NEAR(*hip->maxDeg, -3.0, 1e-12);
    EXPECT_NEAR(*core::bandLimitsAt(b, ClinicalJoint::Hip, 1, 40.0, 1.0)->minDeg, -6.0, 1e-12);
    EXPECT_FALSE(core::bandLimitsAt(b, ClinicalJoint::Ankle, 1, 10.0));  // inversion: no band variable
    EXPECT_FALSE(core::bandLimitsAt(b, ClinicalJoint::Shoulder, 0, 10.0));
    const auto widest = core::bandWidestLimits(b, ClinicalJoint::Knee, 0);
    EXPECT_NEAR(*widest->minDeg, 0.0, 1e-9);
    EXPECT_NEAR(*widest->maxDeg, 60.0, 1e-9);
}

TEST(GaitDeviation, CyclesGiveEachFramesPercent) {
    const auto c = cycles();
    EXPECT_NEAR(*core::cyclePercentAt(c, Side::Left, 130.0), 30.0, 1e-12);
    EXPECT_NEAR(*core::cyclePercentAt(c, Side::Right, 60.5), 10.5, 1e-12);
    EXPECT_FALSE(core::cyclePercentAt(c, Side::Right, 20.0));
    EXPECT_FALSE(core::cyclePercentAt(c, Side::Left, 200.0));  // the end belongs to the next cycle
    EXPECT_EQ(core::cycleContaining(c, Side::Left, 100.0)->start, 100.0);
}

TEST(GaitDeviation, SeverityByHowFarAndForHowLong) {
    Walk w;
    for (std::size_t f = 0; f < 260; ++f) {
        const double pl = percentOf(f, Side::Left), pr = percentOf(f, Side::Right);
        // Left hip flexion 30 beyond the mean throughout: outside.
        w.set(ClinicalJoint::Hip, Side::Left, 0, f,
              f < 200 ? 40.0 : 1000.0);  // frames after the cycles: huge
        w.set(ClinicalJoint::Hip, Side::Right, 0, f, 10.0);
        // Hip abduction: left adducted 5 (the band's mean), right abducted 5 (beyond by 8): outside.
        w.set(ClinicalJoint::Hip, Side::Left, 1, f, -5.0);
        w.set(ClinicalJoint::Hip, Side::Right, 1, f, 5.0);
        // Knee: left on the mean; right 13 above it (beyond by 3, within the margin) in 40 % of its cycle.
        w.set(ClinicalJoint::Knee, Side::Left, 0, f, kneeMean(pl));
        w.set(ClinicalJoint::Knee, Side::Right, 0, f, kneeMean(pr) + (pr < 40.0 ? 13.0 : 0.0));
        // Ankle: left beyond by 2 in 5 % (within); right beyond by 30 in 5 % (borderline: brief).
        w.set(ClinicalJoint::Ankle, Side::Left, 0, f, pl >= 10.0 && pl < 15.0 ? 12.0 : 0.0);
        w.set(ClinicalJoint::Ankle, Side::Right, 0, f, pr >= 60.0 && pr < 65.0 ? 40.0 : 0.0);
    }
    core::DeviationOptions opt;
    opt.borderlineMarginDeg = 5.0;
    const core::DeviationReport r = core::analyzeDeviationsAgainstBand(w.s, cycles(), band(), opt);
    EXPECT_EQ(r.firstFrame, 0u);
    EXPECT_EQ(r.lastFrame, 260u);
    EXPECT_EQ(r.zeroToleranceDeg, 0.0);
    ASSERT_EQ(r.rows.size(), 14u);  // hip x3, knee x3, ankle dorsiflexion; both sides

    const auto& hipL = row(r, ClinicalJoint::Hip, Side::Left, 0);
    EXPECT_EQ(hipL.severity, Severity::Outside);
    EXPECT_EQ(hipL.frameCount, 200u);  // frames 200.. are in no left cycle
    EXPECT_EQ(hipL.maxDeg, 40.0);      // ... and not judged
    EXPECT_NEAR(hipL.worstExceedanceDeg, 26.0, 1e-9);
    EXPECT_NEAR(hipL.framesOutsidePct, 100.0, 1e-9);
    EXPECT_NEAR(*hipL.normal.minDeg, 6.0, 1e-9);
    EXPECT_NEAR(*hipL.effective.maxDeg, 14.0, 1e-9);
    ASSERT_EQ(hipL.episodes.size(), 1u);  // the two cycles touch: one run
    EXPECT_EQ(hipL.episodes[0].endFrame, 199u);
    EXPECT_EQ(row(r, ClinicalJoint::Hip, Side::Right, 0).severity, Severity::Within);
    EXPECT_EQ(row(r, ClinicalJoint::Hip, Side::Right, 0).frameCount, 100u);

    EXPECT_EQ(row(r, ClinicalJoint::Hip, Side::Left, 1).severity, Severity::Within);
    const auto& abdR = row(r, ClinicalJoint::Hip, Side::Right, 1);
    EXPECT_EQ(abdR.severity, Severity::Outside);
    EXPECT_NEAR(abdR.worstExceedanceDeg, 8.0, 1e-9);

    EXPECT_EQ(row(r, ClinicalJoint::Knee, Side::Left, 0).severity, Severity::Within);
    EXPECT_EQ(row(r, ClinicalJoint::Knee, Side::Left, 0).framesOutside, 0u);
    const auto& kneeR = row(r, ClinicalJoint::Knee, Side::Right, 0);
    EXPECT_EQ(kneeR.severity, Severity::Borderline);
    EXPECT_EQ(kneeR.framesOutside, 40u);
    EXPECT_NEAR(kneeR.worstExceedanceDeg, 3.0, 1e-9);
    ASSERT_EQ(kneeR.episodes.size(), 1u);
    EXPECT_EQ(kneeR.episodes[0].startFrame, 50u);
    EXPECT_EQ(kneeR.episodes[0].endFrame, 89u);

    const auto& ankleL = row(r, ClinicalJoint::Ankle, Side::Left, 0);
    EXPECT_EQ(ankleL.severity, Severity::Within);
    EXPECT_EQ(ankleL.framesOutside, 10u);
    EXPECT_NEAR(ankleL.worstExceedanceDeg, 2.0, 1e-9);
    EXPECT_EQ(ankleL.episodes.size(), 2u);
    const auto& ankleR = row(r, ClinicalJoint::Ankle, Side::Right, 0);
    EXPECT_EQ(ankleR.severity, Severity::Borderline);
    EXPECT_NEAR(ankleR.worstExceedanceDeg, 30.0, 1e-9);
    EXPECT_EQ(ankleR.worstFrame, 110u);
    EXPECT_NEAR(ankleR.worstTimeSeconds, 1.1, 1e-12);

    // Ankle inversion and rotation have no band: unassessed, both sides.
    EXPECT_EQ(r.unassessed.size(), 4u);
    // One summary per joint-side, its worst DOF.
    ASSERT_EQ(r.summaries.size(), 6u);
    for (const auto& s : r.summaries)
        if (s.joint == ClinicalJoint::Hip && s.side == Side::Left) {
            EXPECT_EQ(s.worstSlot, 0);
            EXPECT_EQ(s.severity, Severity::Outside);
        }
    EXPECT_FALSE(r.asymmetries.empty());
}

TEST(GaitDeviation, DofStateAtOneFrame) {
    const core::GaitBand b = band();
    const auto c = cycles();
    const core::DofId kneeL{ClinicalJoint::Knee, Side::Left, 0};
    // Frame 125: 25 % of the second left cycle, limits 40..60.
    EXPECT_EQ(core::bandDofState(b, c, kneeL, 125, 50.0, 5.0), core::RangeState::Within);
    EXPECT_EQ(core::bandDofState(b, c, kneeL, 125, 63.0, 5.0), core::RangeState::Borderline);
    EXPECT_EQ(core::bandDofState(b, c, kneeL, 125, 36.0, 5.0), core::RangeState::Borderline);
    EXPECT_EQ(core::bandDofState(b, c, kneeL, 125, 70.0, 5.0), core::RangeState::Outside);
    EXPECT_EQ(core::bandDofState(b, c, kneeL, 125, NAN, 5.0), core::RangeState::NotAnalysed);
    EXPECT_EQ(core::bandDofState(b, c, kneeL, 230, 50.0, 5.0), core::RangeState::NotAnalysed);  // no cycle
    EXPECT_EQ(core::bandDofState(b, c, {ClinicalJoint::Ankle, Side::Left, 1}, 125, 0.0, 5.0),
              core::RangeState::NotAnalysed);
}

TEST(GaitDeviation, SideWithoutCyclesIsNotJudgedAndAnEmptyRangeThrows) {
    Walk w;
    std::vector<core::GaitCycle> leftOnly;
    for (const auto& c : cycles())
        if (c.side == Side::Left) leftOnly.push_back(c);
    const core::DeviationReport r = core::analyzeDeviationsAgainstBand(w.s, leftOnly, band(), {});
    for (const auto& x : r.rows) EXPECT_EQ(x.dof.side, Side::Left);
    EXPECT_EQ(r.rows.size(), 7u);
    EXPECT_EQ(r.unassessed.size(), 2u + 9u);
    EXPECT_TRUE(r.asymmetries.empty());
    core::DeviationOptions empty;
    empty.firstFrame = 300;
    EXPECT_THROW(core::analyzeDeviationsAgainstBand(w.s, cycles(), band(), empty), Error);
}
