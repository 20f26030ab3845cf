#include "core/CurveFit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/CurveTestSupport.h"
#include "core/Error.h"

namespace kinema::core {
namespace {

void kneeSamples(std::size_t n, std::vector<double>& xs, std::vector<double>& ys) {
    xs.resize(n);
    ys.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        xs[i] = 100.0 * static_cast<double>(i) / static_cast<double>(n - 1);
        ys[i] = test::kneeFlexion(xs[i]);
    }
}

TEST(CurveFitTest, KneeCycleMeetsToleranceWithKeysAtExtrema) {
    std::vector<double> xs, ys;
    kneeSamples(101, xs, ys);
    const FitResult fit = fitCurve(xs, ys, TimeBase::GaitCyclePercent);
    EXPECT_LE(fit.statistics.maxErrorDeg, 0.5);
    EXPECT_LE(fit.statistics.rmsDeg, fit.statistics.maxErrorDeg);
    EXPECT_EQ(fit.statistics.keyCount, fit.curve.size());
    EXPECT_EQ(fit.statistics.sampleCount, 101u);
    EXPECT_LE(fit.curve.size(), 16u);
    const auto turns = turningPoints(ys, 0.5, true);
    ASSERT_EQ(turns.size(), 4u);  // loading-response peak, stance minimum, swing peak, cycle minimum
    for (std::size_t i : turns) {
        bool found = false;
        for (std::size_t k = 0; k < fit.curve.size(); ++k) {
            const Key& key = fit.curve.keys()[k];
            if (std::abs(key.time - xs[i]) > 1e-9) continue;
            found = true;
            EXPECT_EQ(key.value, ys[i]);
            EXPECT_EQ(key.handleType, HandleType::AutoClamped);
            EXPECT_EQ(fit.curve.keySlopes(k).second, 0.0);
        }
        EXPECT_TRUE(found) << "no key at turning point " << xs[i];
    }
    const std::vector<Extremum> extrema = fit.curve.extrema();
    const Extremum peak =
        *std::max_element(extrema.begin(), extrema.end(),
                          [](const Extremum& a, const Extremum& b) { return a.value < b.value; });
    EXPECT_NEAR(peak.value, *std::max_element(ys.begin(), ys.end()), 1e-9);
}

TEST(CurveFitTest, DenseAndNoisySamplesMeetTolerance) {
    std::vector<double> xs, ys;
    kneeSamples(10000, xs, ys);
    std::mt19937 rng(41);
    std::uniform_real_distribution<double> noise(-0.1, 0.1);
    for (double& y : ys) y += noise(rng);
    const FitResult fit = fitCurve(xs, ys, TimeBase::GaitCyclePercent);
    EXPECT_LE(fit.statistics.maxErrorDeg, 0.5);
    EXPECT_LE(fit.curve.size(), 25u);
}

TEST(CurveFitTest, TighterToleranceNeedsMoreKeysAndRemovalHelps) {
    std::vector<double> xs, ys;
    kneeSamples(201, xs, ys);
    FitOptions tight;
    tight.toleranceDeg = 0.02;
    const FitResult fine = fitCurve(xs, ys, TimeBase::GaitCyclePercent, tight);
    const FitResult coarse = fitCurve(xs, ys, TimeBase::GaitCyclePercent);
    EXPECT_LE(fine.statistics.maxErrorDeg, 0.02);
    EXPECT_GT(fine.curve.size(), coarse.curve.size());
    FitOptions keep = tight;
    keep.removeKeys = false;
    EXPECT_LE(fine.curve.size(), fitCurve(xs, ys, TimeBase::GaitCyclePercent, keep).curve.size());
}

TEST(CurveFitTest, ClipInSecondsWithEvents) {
    std::vector<double> xs, ys;
    for (int i = 0; i <= 240; ++i) {
        const double t = i / 120.0;  // 2 s at 120 Hz
        xs.push_back(t);
        ys.push_back(test::kneeFlexion(std::fmod(t / 1.1 * 100.0, 100.0)) + 3.0 * t);
    }
    FitOptions options;
    options.eventTimes = {0.66, 1.3};
    const FitResult fit = fitCurve(xs, ys, TimeBase::ClipSeconds, options);
    EXPECT_LE(fit.statistics.maxErrorDeg, 0.5);
    EXPECT_DOUBLE_EQ(fit.curve.keys().front().time, 0.0);
    EXPECT_DOUBLE_EQ(fit.curve.keys().back().time, 2.0);
    for (double e : options.eventTimes) {
        bool found = false;
        for (const Key& k : fit.curve.keys()) found = found || std::abs(k.time - e) < 1e-12;
        EXPECT_TRUE(found) << e;
    }
}

TEST(CurveFitTest, TurningPointsIgnoreSmallWiggles) {
    const std::vector<double> y{0, 5, 4.8, 5.1, 10, 3, 3.2, 2.9, 1};
    EXPECT_EQ(turningPoints(y, 0.5, false), (std::vector<std::size_t>{4}));
    EXPECT_EQ(turningPoints(y, 0.5, true), (std::vector<std::size_t>{0, 4}));
    EXPECT_EQ(turningPoints(y, 0.05, false), (std::vector<std::size_t>{1, 2, 4, 5, 6}));
}

TEST(CurveFitTest, BadInputThrows) {
    EXPECT_THROW(fitCurve({1.0}, {1.0}, TimeBase::ClipSeconds), kinema::Error);
    EXPECT_THROW(fitCurve({1.0, 2.0}, {1.0}, TimeBase::ClipSeconds), kinema::Error);
    EXPECT_THROW(fitCurve({1.0, 2.0}, {1.0, std::nan("")}, TimeBase::ClipSeconds), kinema::Error);
}

}  // namespace
}  // namespace kinema::core
