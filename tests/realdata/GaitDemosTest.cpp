// The gait analysis on the demo gaits (io/DemoGaits.h), through the one pipeline the program and
// `kinema gait` use (core/GaitAnalysis.h): scores against a band made from the normal demo's own cycles,
// the pathologies where they should be, and the gait norm judging the crouch, stiff-knee and foot-drop
// demos where the ranges of motion pass them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/ClinicalAnalysis.h"
#include "core/GaitAnalysis.h"
#include "core/GaitSynthesis.h"
#include "io/DemoGaits.h"
#include "io/GaitBandFile.h"
#include "io/NormSetFile.h"

using namespace kinema;
using core::GaitVariable;
using core::Side;

namespace {

struct Demo {
    io::BvhDocument gait;
    core::PoseCache poses;
    core::ClinicalAnalysis clinical;
};

Demo demo(const std::string& name, const core::NormSet* norms = nullptr) {
    Demo d{io::bakeDemoGait(name, 6), {}, {}};
    d.poses = core::PoseCache(d.gait.skeleton, d.gait.motion);
    d.clinical = core::analyseClinically(d.gait.skeleton, d.gait.motion, d.poses,
                                         core::findRoles(d.gait.skeleton, d.poses), norms);
    return d;
}

// With the demo's events by construction (core::synthesizedGaitEvents), as the program uses them.
core::GaitAnalysis gaitOf(const Demo& d, const std::string& name, const core::GaitBandSet* bands) {
    core::GaitAnalysisOptions options;
    const double cycleSeconds = io::cycleSecondsOf(io::loadDemoCurveSet(name)).value_or(io::kDefaultCycleSeconds);
    options.events = core::synthesizedGaitEvents(d.gait.motion.frameCount(), 1.0 / d.gait.motion.frameTimeSeconds(),
                                                 cycleSeconds);
    return core::analyseGait(d.gait.skeleton, d.gait.motion, d.poses, d.clinical, bands, options);
}

// A band set of one band: the mean and SD of the normal demo's cycles, both sides together.
core::GaitBandSet normalDemoBand() {
    const Demo normal = demo("normal");
    const core::GaitAnalysis g = gaitOf(normal, "normal", nullptr);
    std::array<std::vector<core::CycleCurve>, core::kGaitVariableCount> cycles;
    for (std::size_t s = 0; s < 2; ++s)
        for (std::size_t v = 0; v < cycles.size(); ++v)
            cycles[v].insert(cycles[v].end(), g.curves[s][v].begin(), g.curves[s][v].end());
    core::GaitBandSet set;
    set.id = "normal-demo";
    set.name = "the normal demo's own cycles";
    set.bands.push_back(core::bandFromCycles("normal-demo", cycles));
    return set;
}

std::size_t gpsIndex(GaitVariable v) {
    return static_cast<std::size_t>(std::find(core::kGpsVariables.begin(), core::kGpsVariables.end(), v) -
                                    core::kGpsVariables.begin());
}

}  // namespace

TEST(GaitDemos, TheNormalDemoAgainstItsOwnCyclesScoresZero) {
    const core::GaitBandSet band = normalDemoBand();
    const core::GaitAnalysis g = gaitOf(demo("normal"), "normal", &band);
    ASSERT_TRUE(g.hasCycles());
    ASSERT_FALSE(g.scores.refused) << *g.scores.refused;
    EXPECT_NEAR(g.scores.overallGps, 0.0, 1e-9);
    for (std::size_t s = 0; s < 2; ++s) EXPECT_NEAR(g.scores.sides[s].meanGps, 0.0, 1e-9);
}

TEST(GaitDemos, StiffKneeScoresWorstAtTheKnee) {
    const core::GaitBandSet band = normalDemoBand();
    const core::GaitAnalysis g = gaitOf(demo("stiff-knee"), "stiff-knee", &band);
    ASSERT_TRUE(g.hasCycles());
    ASSERT_FALSE(g.scores.refused);
    for (std::size_t s = 0; s < 2; ++s) {
        const auto& gvs = g.scores.sides[s].meanGvs;
        const std::size_t worst = static_cast<std::size_t>(std::max_element(gvs.begin(), gvs.end()) - gvs.begin());
        EXPECT_EQ(worst, gpsIndex(GaitVariable::KneeFlexion)) << "side " << s << ": knee GVS " << gvs[gpsIndex(GaitVariable::KneeFlexion)];
        EXPECT_GT(gvs[gpsIndex(GaitVariable::KneeFlexion)], core::kGpsMcidDeg);
    }
}

TEST(GaitDemos, TheRightHipLimpShowsOnTheRight) {
    const core::GaitBandSet band = normalDemoBand();
    const core::GaitAnalysis g = gaitOf(demo("limp-right-hip"), "limp-right-hip", &band);
    ASSERT_TRUE(g.hasCycles());
    ASSERT_FALSE(g.scores.refused);
    const std::size_t hip = gpsIndex(GaitVariable::HipFlexion);
    EXPECT_GT(g.scores.sides[1].meanGvs[hip], g.scores.sides[0].meanGvs[hip] + core::kGpsMcidDeg);
    EXPECT_GT(g.scores.sides[1].meanGps, g.scores.sides[0].meanGps);
}

TEST(GaitDemos, TheGaitNormFindsWhatTheRangesOfMotionPass) {
    const core::NormSet aaos = io::loadNormSet("aaos");
    const core::NormSet gait = io::loadNormSet("schwartz2008");
    ASSERT_TRUE(gait.judgesAgainstGaitBand());
    auto worst = [](const core::DeviationReport& r, core::ClinicalJoint joint) {
        core::Severity s = core::Severity::Within;
        for (const auto& row : r.rows)
            if (row.dof.joint == joint && row.dof.slot == 0) s = std::max(s, row.severity);
        return s;
    };
    // Crouching is within the knee's range of motion, but not within a walk's knee band.
    EXPECT_EQ(worst(demo("crouch", &aaos).clinical.report, core::ClinicalJoint::Knee), core::Severity::Within);
    EXPECT_EQ(worst(demo("crouch", &gait).clinical.report, core::ClinicalJoint::Knee), core::Severity::Outside);
    EXPECT_EQ(worst(demo("stiff-knee", &gait).clinical.report, core::ClinicalJoint::Knee), core::Severity::Outside);
    EXPECT_EQ(worst(demo("foot-drop", &gait).clinical.report, core::ClinicalJoint::Ankle), core::Severity::Outside);
    const Demo normal = demo("normal", &gait);
    ASSERT_TRUE(normal.clinical.judgedBand);
    EXPECT_FALSE(normal.clinical.gaitCycles.empty());
    for (const auto& row : normal.clinical.report.rows)
        EXPECT_NE(row.severity, core::Severity::Outside) << core::columnName(row.dof);
}
