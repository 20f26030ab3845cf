// Gait Variable Scores, the Gait Profile Score and the Movement Analysis Profile (Baker 2009) on hand-made
// curves with known answers; bands built from cycles; picking a band by speed; resampling.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/Error.h"
#include "core/GaitBand.h"
#include "core/GaitScores.h"

using namespace kinema;
using core::CycleCurve;
using core::GaitVariable;

namespace {

CycleCurve curveOf(double (*f)(double), double offset = 0.0) {
    CycleCurve c{};
    for (int p = 0; p < core::kCyclePoints; ++p) c[static_cast<std::size_t>(p)] = f(p) + offset;
    return c;
}
double wave(double p) {
    return 20.0 * std::sin(2.0 * M_PI * p / 100.0) + 5.0 * std::cos(6.0 * M_PI * p / 100.0);
}

core::GaitBand bandOfWave() {
    core::GaitBand b;
    b.id = "test";
    b.name = "test band";
    for (GaitVariable v : core::kAllGaitVariables) {
        core::GaitBandCurve c;
        c.mean = curveOf(wave);
        c.sd.fill(3.0);
        c.sourcePoints = 101;
        b.curves[static_cast<std::size_t>(v)] = c;
    }
    return b;
}

using Cycles = std::array<std::array<std::vector<CycleCurve>, core::kGaitVariableCount>, 2>;

// Every variable of a side: the wave plus `offsets[k]` in cycle k.
void fillSide(Cycles& c, int side, const std::vector<double>& offsets) {
    for (GaitVariable v : core::kAllGaitVariables)
        for (double d : offsets)
            c[static_cast<std::size_t>(side)][static_cast<std::size_t>(v)].push_back(curveOf(wave, d));
}

}  // namespace

TEST(GaitScores, ConstantOffsetGivesThatGvs) {
    const CycleCurve mean = curveOf(wave);
    for (double d : {0.0, 0.5, 1.6, -7.25})
        EXPECT_NEAR(core::gaitVariableScore(curveOf(wave, d), mean), std::abs(d), 1e-12);
}

TEST(GaitScores, GvsIsTakenAtTheFiftyOneEvenPercents) {
    const CycleCurve mean = curveOf(wave);
    CycleCurve c = mean;
    for (std::size_t p = 1; p < c.size(); p += 2) c[p] += 50.0;  // odd percents only
    EXPECT_EQ(core::gaitVariableScore(c, mean), 0.0);
    c = mean;
    c[0] += 51.0;  // one of the 51 points: RMS = 51 / sqrt(51)
    EXPECT_NEAR(core::gaitVariableScore(c, mean), std::sqrt(51.0), 1e-12);
    c[0] = NAN;
    EXPECT_TRUE(std::isnan(core::gaitVariableScore(c, mean)));
    EXPECT_EQ(core::kScorePoints, 51);
}

TEST(GaitScores, GpsOfNineEqualOffsetsIsTheOffsetAndOverallIsTheRmsOfEighteen) {
    Cycles c;
    fillSide(c, 0, {1.0, 1.0});
    fillSide(c, 1, {2.0, 4.0});  // mean curve offset 3
    const core::GaitScores s = core::computeGaitScores(c, bandOfWave());
    ASSERT_FALSE(s.refused);
    EXPECT_EQ(s.points, 51);
    EXPECT_EQ(s.bandId, "test");
    EXPECT_NEAR(s.sides[0].meanGps, 1.0, 1e-12);
    EXPECT_NEAR(s.sides[1].meanGps, 3.0, 1e-12);
    ASSERT_EQ(s.sides[1].cycleGps.size(), 2u);
    EXPECT_NEAR(s.sides[1].cycleGps[0], 2.0, 1e-12);
    EXPECT_NEAR(s.sides[1].cycleGps[1], 4.0, 1e-12);
    for (double g : s.sides[1].cycleGvs[1]) EXPECT_NEAR(g, 4.0, 1e-12);
    EXPECT_NEAR(s.overallGps, std::sqrt((9 * 1.0 + 9 * 9.0) / 18.0), 1e-12);
    EXPECT_TRUE(s.notes.empty());
    const auto map = core::movementAnalysisProfile(s);
    ASSERT_EQ(map.size(), 9u);
    EXPECT_EQ(map[0].variable, GaitVariable::PelvisTilt);
    EXPECT_EQ(map[8].variable, GaitVariable::FootProgression);
    EXPECT_NEAR(map[3].left, 1.0, 1e-12);
    EXPECT_NEAR(map[3].right, 3.0, 1e-12);
}

TEST(GaitScores, DifferentGvsCombineAsRootMeanSquare) {
    Cycles c;
    const std::array<double, 9> d = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0};
    for (std::size_t i = 0; i < 9; ++i)
        c[0][static_cast<std::size_t>(core::kGpsVariables[i])].push_back(curveOf(wave, -d[i]));
    // Variables outside the GPS do not count: a knee adduction far off changes nothing.
    c[0][static_cast<std::size_t>(GaitVariable::KneeAdduction)].push_back(curveOf(wave, 90.0));
    const core::GaitScores s = core::computeGaitScores(c, bandOfWave());
    for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR(s.sides[0].meanGvs[i], d[i], 1e-12);
    EXPECT_NEAR(s.sides[0].meanGps, std::sqrt(204.0 / 9.0), 1e-12);  // sum of squares 0..8 = 204
}

TEST(GaitScores, BandBuiltFromTheWalksOwnCyclesGivesGpsZero) {
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 4.0);
    Cycles c;
    std::array<std::vector<CycleCurve>, core::kGaitVariableCount> pooled;
    for (int k = 0; k < 6; ++k)
        for (GaitVariable v : core::kAllGaitVariables) {
            CycleCurve curve = curveOf(wave, noise(rng));
            for (double& x : curve) x += noise(rng);
            // The same cycles on both sides, so each side's mean is the band's mean.
            for (int side = 0; side < 2; ++side)
                c[static_cast<std::size_t>(side)][static_cast<std::size_t>(v)].push_back(curve);
            pooled[static_cast<std::size_t>(v)].push_back(curve);
        }
    const core::GaitBand band = core::bandFromCycles("own", pooled);
    const core::GaitScores s = core::computeGaitScores(c, band);
    ASSERT_FALSE(s.refused);
    EXPECT_NEAR(s.overallGps, 0.0, 1e-9);
    EXPECT_NEAR(s.sides[0].meanGps, 0.0, 1e-9);
    EXPECT_NEAR(s.sides[1].meanGps, 0.0, 1e-9);
    EXPECT_GT(s.sides[0].cycleGps[0], 1.0);  // single cycles still differ from the mean
}

TEST(GaitScores, BandFromCyclesHasMeanAndSampleSd) {
    std::array<std::vector<CycleCurve>, core::kGaitVariableCount> cycles;
    auto& knee = cycles[static_cast<std::size_t>(GaitVariable::KneeFlexion)];
    knee.push_back(curveOf(wave, 1.0));
    knee.push_back(curveOf(wave, 3.0));
    cycles[static_cast<std::size_t>(GaitVariable::HipFlexion)].push_back(curveOf(wave));
    const core::GaitBand b = core::bandFromCycles("lab", cycles);
    EXPECT_EQ(b.id, "lab");
    ASSERT_TRUE(b.curve(GaitVariable::KneeFlexion));
    EXPECT_NEAR(b.curve(GaitVariable::KneeFlexion)->mean[25], wave(25) + 2.0, 1e-12);
    EXPECT_NEAR(b.curve(GaitVariable::KneeFlexion)->sd[25], std::sqrt(2.0), 1e-12);
    EXPECT_EQ(b.curve(GaitVariable::HipFlexion)->sd[25], 0.0);
    EXPECT_EQ(b.curve(GaitVariable::KneeFlexion)->sourcePoints, 101);
    EXPECT_FALSE(b.curve(GaitVariable::PelvisTilt));
}

TEST(GaitScores, RefusedNamingTheMissingVariable) {
    core::GaitBand band = bandOfWave();
    band.curves[static_cast<std::size_t>(GaitVariable::PelvisObliquity)].reset();
    band.curves[static_cast<std::size_t>(GaitVariable::KneeAdduction)].reset();  // not a GPS variable
    Cycles c;
    fillSide(c, 0, {1.0});
    fillSide(c, 1, {1.0});
    const core::GaitScores s = core::computeGaitScores(c, band);
    ASSERT_TRUE(s.refused);
    EXPECT_NE(s.refused->find("pelvis_obliquity"), std::string::npos) << *s.refused;
    EXPECT_NE(s.refused->find("test band"), std::string::npos) << *s.refused;
    EXPECT_TRUE(core::movementAnalysisProfile(s).empty());
    // Without a non-GPS variable the scores are computed.
    band = bandOfWave();
    band.curves[static_cast<std::size_t>(GaitVariable::KneeRotation)].reset();
    EXPECT_FALSE(core::computeGaitScores(c, band).refused);
}

TEST(GaitScores, SideWithoutCyclesGetsNanAndANote) {
    Cycles c;
    fillSide(c, 1, {2.0});
    const core::GaitScores s = core::computeGaitScores(c, bandOfWave());
    ASSERT_FALSE(s.refused);
    EXPECT_TRUE(std::isnan(s.sides[0].meanGps));
    for (double g : s.sides[0].meanGvs) EXPECT_TRUE(std::isnan(g));
    EXPECT_TRUE(s.sides[0].cycleGps.empty());
    EXPECT_NEAR(s.sides[1].meanGps, 2.0, 1e-12);
    EXPECT_NEAR(s.overallGps, 2.0, 1e-12);
    ASSERT_EQ(s.notes.size(), 2u);
    EXPECT_NE(s.notes[0].find("no left cycles"), std::string::npos) << s.notes[0];
    EXPECT_NE(s.notes[1].find("one side only"), std::string::npos) << s.notes[1];
    // Neither side: NaN everywhere, still not refused.
    const core::GaitScores none = core::computeGaitScores(Cycles{}, bandOfWave());
    EXPECT_FALSE(none.refused);
    EXPECT_TRUE(std::isnan(none.overallGps));
}

TEST(GaitScores, MissingVariableCurveMakesItsGvsAndTheSideGpsNan) {
    Cycles c;
    fillSide(c, 0, {1.0, 1.0});
    c[0][static_cast<std::size_t>(GaitVariable::FootProgression)].clear();  // no feet
    const core::GaitScores s = core::computeGaitScores(c, bandOfWave());
    EXPECT_TRUE(std::isnan(s.sides[0].meanGvs[8]));
    EXPECT_NEAR(s.sides[0].meanGvs[0], 1.0, 1e-12);
    EXPECT_TRUE(std::isnan(s.sides[0].meanGps));
    EXPECT_FALSE(s.notes.empty());
}

TEST(GaitBand, NearestBySpeedFallsBackToFree) {
    core::GaitBandSet set;
    EXPECT_EQ(set.nearest(1.0), nullptr);
    for (const char* speed : {"Slow", "Free", "Fast"}) {
        core::GaitBand b;
        b.id = std::string("x-") + speed;
        b.speed = speed;
        set.bands.push_back(b);
    }
    EXPECT_EQ(set.nearest(std::nullopt)->speed, "Free");
    EXPECT_EQ(set.nearest(0.4)->speed, "Free");  // no speeds known
    EXPECT_EQ(set.find("fast")->id, "x-Fast");
    EXPECT_EQ(set.find("X-SLOW")->speed, "Slow");
    EXPECT_EQ(set.find("jogging"), nullptr);
    set.bands[0].speedMetresPerSecond = 0.8;
    set.bands[1].speedMetresPerSecond = 1.2;
    set.bands[2].speedDimensionless = 0.5;  // 0.5 * sqrt(9.81 * 0.9) = 1.486 m/s
    EXPECT_EQ(set.nearest(0.5)->speed, "Slow");
    EXPECT_EQ(set.nearest(1.1)->speed, "Free");
    EXPECT_EQ(set.nearest(1.6)->speed, "Free");  // the dimensionless speed needs a leg length
    EXPECT_EQ(set.nearest(1.6, 0.9)->speed, "Fast");
    EXPECT_EQ(set.nearest(1.3, 0.9)->speed, "Free");
}

TEST(GaitBand, ResampleKeepsSourcePointsAndInterpolatesBetween) {
    std::vector<double> percent, values;
    for (int i = 0; i <= 50; ++i) {
        percent.push_back(2.0 * i);
        values.push_back(i * i);
    }
    const CycleCurve c = core::resampleToCycle(percent, values);
    for (int i = 0; i <= 50; ++i) EXPECT_EQ(c[static_cast<std::size_t>(2 * i)], i * i);
    EXPECT_DOUBLE_EQ(c[3], 0.5 * (1.0 + 4.0));
    EXPECT_DOUBLE_EQ(core::cycleValueAt(c, 3.5), 0.5 * 2.5 + 0.5 * 4.0);
    EXPECT_EQ(core::cycleValueAt(c, 100.0), 2500.0);
    EXPECT_EQ(core::cycleValueAt(c, 130.0), 2500.0);
    EXPECT_THROW(core::resampleToCycle({0.0, 50.0}, {1.0, 2.0}), Error);
}
