#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/Curve.h"
#include "core/CurveTestSupport.h"

namespace kinema::core {
namespace {

/// Checks excursions against dense sampling of the curve over its domain.
void checkAgainstDenseSampling(const Curve& c, double lo, double hi) {
    const auto ex = c.excursions(lo, hi);
    const auto [d0, d1] = c.domain();
    auto inside = [&](double x, bool above) {
        for (const Excursion& e : ex) {
            if (e.above != above) continue;
            if ((x >= e.entryTime && x <= e.exitTime) ||
                (x + 100.0 >= e.entryTime && x + 100.0 <= e.exitTime && c.periodic())) {
                return true;
            }
        }
        return false;
    };
    const int n = 20000;
    for (int i = 0; i <= n; ++i) {
        const double x = d0 + (d1 - d0) * i / n;
        const double y = c.evaluate(x);
        const bool above = y > hi + 1e-9, below = y < lo - 1e-9;
        const bool notAbove = y<hi - 1e-9, notBelow = y> lo + 1e-9;
        ASSERT_TRUE(!above || inside(x, true)) << "x " << x << " y " << y;
        ASSERT_TRUE(!below || inside(x, false)) << "x " << x << " y " << y;
        ASSERT_TRUE(!notAbove || !inside(x, true)) << "x " << x << " y " << y;
        ASSERT_TRUE(!notBelow || !inside(x, false)) << "x " << x << " y " << y;
    }
    for (const Excursion& e : ex) {
        const double limit = e.above ? hi : lo;
        if (e.entryTime > d0 || c.periodic()) {
            EXPECT_NEAR(c.evaluate(e.entryTime), limit, 1e-8);
        }
        if (e.exitTime < d1 || c.periodic()) {
            EXPECT_NEAR(c.evaluate(e.exitTime), limit, 1e-8);
        }
        EXPECT_NEAR(e.duration, e.exitTime - e.entryTime, 1e-12);
        EXPECT_NEAR(c.evaluate(e.peakTime) - limit, e.peakExcess, 1e-9);
        double dense = 0.0;
        for (int i = 0; i <= 2000; ++i) {
            const double excess = c.evaluate(e.entryTime + e.duration * i / 2000.0) - limit;
            dense = e.above ? std::max(dense, excess) : std::min(dense, excess);
        }
        EXPECT_GE(std::abs(e.peakExcess), std::abs(dense) - 1e-9);
        EXPECT_LE(std::abs(e.peakExcess), std::abs(dense) + 0.05);  // 2000 samples can miss the peak by that
    }
}

TEST(CurveAnalysisTest, ExactBandCrossingsMatchDenseSampling) {
    std::mt19937 rng(21);
    for (int trial = 0; trial < 60; ++trial) {
        const auto base = trial % 2 ? TimeBase::GaitCyclePercent : TimeBase::ClipSeconds;
        const auto mode = trial % 3 == 0 ? HandleMode::Weighted : HandleMode::Hermite;
        const auto type = trial % 4 < 2 ? HandleType::Free : HandleType::AutoClamped;
        const Curve c = test::randomCurve(rng, 4 + trial % 7, base, type, mode);
        checkAgainstDenseSampling(c, -5.0, 35.0);
    }
}

TEST(CurveAnalysisTest, KneeAboveNormalEpisode) {
    std::vector<Key> keys;
    const double xs[5] = {0, 15, 40, 72, 97}, ys[5] = {5, 18, 6, 64, 4};
    for (int i = 0; i < 5; ++i)
        keys.push_back({0, xs[i], ys[i], HandleType::AutoClamped, {}, {}, Interpolation::Cubic});
    const Curve c(TimeBase::GaitCyclePercent, keys);
    const auto ex = c.excursions(0.0, 55.0);
    ASSERT_EQ(ex.size(), 1u);
    EXPECT_TRUE(ex[0].above);
    EXPECT_LT(ex[0].entryTime, 72.0);
    EXPECT_GT(ex[0].exitTime, 72.0);
    EXPECT_DOUBLE_EQ(ex[0].peakTime, 72.0);
    EXPECT_DOUBLE_EQ(ex[0].peakExcess, 9.0);
    checkAgainstDenseSampling(c, 0.0, 55.0);
}

TEST(CurveAnalysisTest, EpisodeAcrossTheCycleEndIsOne) {
    std::vector<Key> keys;
    const double xs[3] = {5, 50, 90}, ys[3] = {30, 0, 30};
    for (int i = 0; i < 3; ++i)
        keys.push_back({0, xs[i], ys[i], HandleType::AutoClamped, {}, {}, Interpolation::Cubic});
    const Curve c(TimeBase::GaitCyclePercent, keys);
    const auto ex = c.excursions(-10.0, 20.0);
    ASSERT_EQ(ex.size(), 1u);
    EXPECT_GT(ex[0].entryTime, 50.0);
    EXPECT_GT(ex[0].exitTime, 100.0);
    EXPECT_NEAR(c.evaluate(ex[0].exitTime - 100.0), 20.0, 1e-9);
    EXPECT_NEAR(ex[0].peakExcess, 10.0, 1e-9);
    checkAgainstDenseSampling(c, -10.0, 20.0);
}

TEST(CurveAnalysisTest, SampleCoversTheDomain) {
    std::mt19937 rng(22);
    const Curve c = test::randomCurve(rng, 6, TimeBase::GaitCyclePercent, HandleType::AutoClamped);
    const auto v = c.sample(101);
    ASSERT_EQ(v.size(), 101u);
    for (int i = 0; i <= 100; ++i) EXPECT_DOUBLE_EQ(v[static_cast<std::size_t>(i)], c.evaluate(i));
    EXPECT_DOUBLE_EQ(v.front(), v.back());
}

}  // namespace
}  // namespace kinema::core
