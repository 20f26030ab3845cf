// The built-in demo gaits: listed "normal" first, baked onto the default skeleton, fitted back within 0.1
// deg, loadable as BVH; the normal one is within the AAOS norms and each teaching pattern shows its
// deviation.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/ClinicalAngles.h"
#include "core/CurveBake.h"
#include "core/DeviationAnalysis.h"
#include "core/Error.h"
#include "core/MotionFit.h"
#include "io/Bvh.h"
#include "io/DemoGaits.h"
#include "io/NormSetFile.h"
#include "support/TestData.h"

namespace kinema {
namespace {

using core::ClinicalJoint;
using core::Side;

core::ClinicalAngleSeries anglesOf(const io::BvhDocument& doc) {
    const core::SegmentCalibration cal =
        core::calibrateSegments(doc.skeleton, core::findJointRoles(doc.skeleton));
    return core::computeClinicalAngleSeries(cal, core::PoseCache(doc.skeleton, doc.motion),
                                            doc.motion.frameTimeSeconds());
}

/// Min and max of a DOF over the frames whose cycle phase (%) of that side lies in [lo, hi).
std::pair<double, double> rangeIn(const core::ClinicalAngleSeries& a, ClinicalJoint j, Side side, int slot,
                                  double lo, double hi, double fps = 60.0) {
    double mn = 1e9, mx = -1e9;
    for (std::size_t f = 0; f < a.frameCount(); ++f) {
        double p = std::fmod(
            100.0 * double(f) / fps / io::kDefaultCycleSeconds + (side == Side::Right ? 50.0 : 0.0), 100.0);
        if (p < lo || p >= hi) continue;
        const double v = a.value(f, angleColumn(j, side, slot));
        mn = std::min(mn, v), mx = std::max(mx, v);
    }
    return {mn, mx};
}

TEST(DemoGaits, ListedNormalFirstWithDescriptions) {
    const std::vector<io::DemoGaitInfo> demos = io::demoGaits();
    ASSERT_GE(demos.size(), 4u);
    EXPECT_EQ(demos.front().name, "normal");
    for (const auto& d : demos) {
        EXPECT_FALSE(d.title.empty()) << d.name;
        EXPECT_GT(d.description.size(), 40u) << d.name;
        EXPECT_EQ(io::cycleSecondsOf(io::loadDemoCurveSet(d.name)).value_or(0.0), 1.1) << d.name;
    }
}

TEST(DemoGaits, BakeThenFitGivesBackTheCurves) {
    // One cycle at 240 fps (264 samples per cycle), each side fitted as a gait cycle from its own heel
    // strike.
    for (const io::DemoGaitInfo& d : io::demoGaits()) {
        const core::CurveSet set = io::loadDemoCurveSet(d.name).expandBothSides(50.0);
        const io::BvhDocument doc = io::bakeDemoGait(d.name, 1, 240.0);
        const core::ClinicalAngleSeries a = anglesOf(doc);
        core::MotionFitOptions fo;
        fo.toleranceDeg = 0.02;
        fo.gaitCycle = true;
        const core::CurveSet fitted = core::fitClinicalAngles(a, fo);
        for (const core::CurveEntry& e : set.curves()) {
            const core::CurveEntry* back = fitted.find(e.joint, e.side, e.dof);
            ASSERT_NE(back, nullptr) << d.name << " " << e.joint << " " << e.side;
            double worst = 0.0;
            for (int i = 0; i <= 1000; ++i) {
                const double t = 0.1 * i;
                worst = std::max(worst, std::abs(back->curve.evaluate(t) - e.curve.evaluate(t)));
            }
            EXPECT_LE(worst, 0.1) << d.name << " " << e.joint << " " << e.side << " " << e.dof;
        }
    }
}

TEST(DemoGaits, BakedBvhLoadsWithTheSameAngles) {
    const io::BvhDocument doc = io::bakeDemoGait("normal", 2, 60.0);
    EXPECT_EQ(doc.motion.frameCount(), 132u);
    const std::filesystem::path file = test::scratchDir("DemoGaits") / "normal.bvh";
    io::writeBvhFile(file, doc.skeleton, doc.motion);
    const io::BvhDocument back = io::readBvhFile(file);
    EXPECT_TRUE(back.warnings.empty());
    const core::ClinicalAngleSeries a = anglesOf(doc), b = anglesOf(back);
    ASSERT_EQ(a.frameCount(), b.frameCount());
    for (std::size_t f = 0; f < a.frameCount(); ++f)
        for (int c = 0; c < core::kAngleColumnCount; ++c) ASSERT_NEAR(a.value(f, c), b.value(f, c), 1e-4);
    // It walks forward along +Z at a plausible speed, with a pelvis bob of a few centimetres.
    const double metresPerSecond =
        (back.motion.value(131, 2) - back.motion.value(0, 2)) / 100.0 / (131.0 / 60.0);
    EXPECT_GT(metresPerSecond, 0.7);
    EXPECT_LT(metresPerSecond, 1.6);
    double lo = 1e9, hi = -1e9;
    for (std::size_t f = 0; f < back.motion.frameCount(); ++f)
        lo = std::min(lo, back.motion.value(f, 1)), hi = std::max(hi, back.motion.value(f, 1));
    EXPECT_GT(hi - lo, 1.0);
    EXPECT_LT(hi - lo, 6.0);
}

TEST(DemoGaits, NormalIsWithinAaosEverywhere) {
    const core::DeviationReport r =
        core::analyzeDeviations(anglesOf(io::bakeDemoGait("normal")), io::loadNormSet("aaos"));
    ASSERT_FALSE(r.rows.empty());
    for (const core::DeviationRow& row : r.rows)
        EXPECT_EQ(row.severity, core::Severity::Within)
            << core::columnName(row.dof) << " " << row.worstExceedanceDeg;
}

TEST(DemoGaits, TeachingPatternsShowTheirDeviation) {
    const auto normal = anglesOf(io::bakeDemoGait("normal"));
    for (Side side : core::kBothSides) {
        // Normal: knee 60-70 in swing, nearly straight in mid stance, hip extends, ankle back to ~0 in swing.
        EXPECT_GT(rangeIn(normal, ClinicalJoint::Knee, side, 0, 60, 100).second, 55.0);
        EXPECT_LT(rangeIn(normal, ClinicalJoint::Knee, side, 0, 20, 60).first, 10.0);
        EXPECT_LT(rangeIn(normal, ClinicalJoint::Hip, side, 0, 0, 100).first, -5.0);
        EXPECT_GT(rangeIn(normal, ClinicalJoint::Ankle, side, 0, 75, 95).first, -5.0);
    }
    const auto stiff = anglesOf(io::bakeDemoGait("stiff-knee"));
    const auto crouch = anglesOf(io::bakeDemoGait("crouch"));
    const auto drop = anglesOf(io::bakeDemoGait("foot-drop"));
    const auto limp = anglesOf(io::bakeDemoGait("limp-right-hip"));
    for (Side side : core::kBothSides) {
        EXPECT_LT(rangeIn(stiff, ClinicalJoint::Knee, side, 0, 60, 100).second, 40.0);  // stiff knee in swing
        EXPECT_GT(rangeIn(crouch, ClinicalJoint::Knee, side, 0, 0, 60).first,
                  20.0);  // never straight in stance
        EXPECT_LT(rangeIn(drop, ClinicalJoint::Ankle, side, 0, 70, 95).second, -10.0);  // toes down in swing
    }
    EXPECT_GT(rangeIn(limp, ClinicalJoint::Hip, Side::Right, 0, 0, 100).first,
              0.0);  // right hip never extends
    EXPECT_LT(rangeIn(limp, ClinicalJoint::Hip, Side::Left, 0, 0, 100).first, -5.0);  // the left one does
    // Against AAOS, crouch gait's ankle dorsiflexion exceeds the normal 20 degrees.
    const core::DeviationReport r = core::analyzeDeviations(crouch, io::loadNormSet("aaos"));
    bool ankleFlagged = false;
    for (const core::DeviationRow& row : r.rows)
        if (row.dof.joint == ClinicalJoint::Ankle && row.dof.slot == 0)
            ankleFlagged = row.severity != core::Severity::Within;
    EXPECT_TRUE(ankleFlagged);
}

TEST(DemoGaits, ClearErrors) {
    try {
        io::bakeDemoGait("moonwalk");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("known: normal"), std::string::npos) << e.what();
    }
    const std::filesystem::path empty = test::scratchDir("DemoGaitsEmpty");
    ::setenv("KINEMA_DEMOS_DIR", empty.c_str(), 1);
    try {
        io::demoGaits();
        ADD_FAILURE();
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find(empty.string()), std::string::npos) << e.what();
    }
    EXPECT_THROW(io::bakeDemoGait("normal"), IoError);
    ::unsetenv("KINEMA_DEMOS_DIR");
    EXPECT_NO_THROW(io::bakeDemoGait("normal", 1, 30.0));
}

}  // namespace
}  // namespace kinema
