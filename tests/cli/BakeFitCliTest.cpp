// kinema fit / bake / demo on the command line: round trips, messages and usage errors.

#include <gtest/gtest.h>

#include <cmath>

#include "core/ClinicalAngles.h"
#include "io/Bvh.h"
#include "io/CurveSetFile.h"
#include "support/CliRun.h"
#include "support/TestData.h"

namespace kinema {
namespace {

core::ClinicalAngleSeries anglesOfFile(const std::filesystem::path& file) {
    const io::BvhDocument doc = io::readBvhFile(file);
    const core::SegmentCalibration cal =
        core::calibrateSegments(doc.skeleton, core::findJointRoles(doc.skeleton));
    return core::computeClinicalAngleSeries(cal, core::PoseCache(doc.skeleton, doc.motion),
                                            doc.motion.frameTimeSeconds());
}

TEST(BakeFitCli, DemoListStartsWithNormal) {
    const test::CliRun r = test::runKinema({"demo", "--list"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out.rfind("normal\t", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("stiff-knee"), std::string::npos);
}

TEST(BakeFitCli, FitThenBakeReproducesTheAngles) {
    const std::filesystem::path dir = test::scratchDir("BakeFitCli");
    const std::string demo = (dir / "crouch.bvh").string(), cset = (dir / "crouch.cset").string(),
                      baked = (dir / "baked.bvh").string();
    ASSERT_EQ(test::runKinema({"demo", "crouch", "-o", demo, "--cycles", "2"}).code, 0);
    const test::CliRun fit =
        test::runKinema({"fit", demo, "-o", cset, "--tolerance", "0.2", "--joints", "knee,hip_left_flexion"});
    ASSERT_EQ(fit.code, 0) << fit.err;
    EXPECT_NE(fit.out.find("knee_right_flexion\t"), std::string::npos) << fit.out;
    const core::CurveSet set = io::readCurveSet(cset);
    EXPECT_EQ(set.curves().size(), 7u);  // knee: 2 sides x 3 DOFs, and one hip DOF
    EXPECT_EQ(set.timeBase(), core::TimeBase::ClipSeconds);
    const test::CliRun bake = test::runKinema({"bake", cset, "--skeleton", demo, "-o", baked});
    ASSERT_EQ(bake.code, 0) << bake.err;
    EXPECT_NE(bake.out.find("base motion"), std::string::npos) << bake.out;
    const core::ClinicalAngleSeries a = anglesOfFile(demo), b = anglesOfFile(baked);
    ASSERT_EQ(a.frameCount(), b.frameCount());
    for (std::size_t f = 0; f < a.frameCount(); ++f)
        for (int c = 0; c < core::kAngleColumnCount; ++c)
            ASSERT_NEAR(a.value(f, c), b.value(f, c), 0.2 + 1e-4) << f << " " << c;
}

TEST(BakeFitCli, CycleFitBakesOntoTheDefaultSkeleton) {
    const std::filesystem::path dir = test::scratchDir("BakeFitCliCycle");
    const std::string demo = (dir / "normal.bvh").string(), cset = (dir / "cycle.cset").string(),
                      baked = (dir / "baked.bvh").string();
    ASSERT_EQ(test::runKinema({"demo", "normal", "-o", demo, "--cycles", "2", "--fps", "100"}).code, 0);
    const test::CliRun fit = test::runKinema({"fit", demo, "-o", cset, "--cycle", "0:110"});
    ASSERT_EQ(fit.code, 0) << fit.err;
    EXPECT_EQ(io::readCurveSet(cset).timeBase(), core::TimeBase::GaitCyclePercent);
    const test::CliRun bake = test::runKinema({"bake", cset, "-o", baked, "--cycles", "3", "--walk"});
    ASSERT_EQ(bake.code, 0) << bake.err;
    EXPECT_NE(bake.out.find("198 frames"), std::string::npos) << bake.out;  // 3 x 1.1 s x 60 fps
    EXPECT_NE(bake.out.find("walking at"), std::string::npos) << bake.out;
    const core::ClinicalAngleSeries b = anglesOfFile(baked);
    double peak = 0.0;
    for (std::size_t f = 0; f < b.frameCount(); ++f)
        peak = std::max(peak, b.value(f, core::angleColumn(core::ClinicalJoint::Knee, core::Side::Left, 0)));
    EXPECT_NEAR(peak, 64.0, 0.6);
}

TEST(BakeFitCli, ErrorsAreClear) {
    const std::filesystem::path dir = test::scratchDir("BakeFitCliErrors");
    const std::string demo = (dir / "n.bvh").string();
    ASSERT_EQ(test::runKinema({"demo", "normal", "-o", demo, "--cycles", "1"}).code, 0);
    test::CliRun r = test::runKinema({"fit", demo, "-o", (dir / "x.cset").string(), "--joints", "tail"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("unknown joint or angle 'tail'"), std::string::npos) << r.err;
    r = test::runKinema({"fit", demo, "-o", (dir / "x.cset").string(), "--frames", "5"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("FIRST:LAST"), std::string::npos) << r.err;
    r = test::runKinema({"fit", demo});
    EXPECT_EQ(r.code, 2);  // -o is required
    r = test::runKinema({"bake", (dir / "missing.cset").string(), "-o", (dir / "o.bvh").string()});
    EXPECT_EQ(r.code, 1);
    r = test::runKinema({"demo", "moonwalk", "-o", (dir / "o.bvh").string()});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("known: normal"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace kinema
