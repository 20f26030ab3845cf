#include "core/Curve.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "core/Bezier.h"
#include "core/CurveTestSupport.h"
#include "core/DefaultSkeleton.h"
#include "core/Error.h"
#include "core/SkeletonMetrics.h"
#include "core/Translate.h"

namespace kinema::core {
namespace {

using test::randomCurve;

struct P {
    double x, y;
};

/// Independent de Casteljau evaluation of a cubic Bézier at t.
P deCasteljau(const std::array<P, 4>& c, double t) {
    auto lerp = [t](P a, P b) { return P{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t}; };
    const P a = lerp(c[0], c[1]), b = lerp(c[1], c[2]), d = lerp(c[2], c[3]);
    const P e = lerp(a, b), f = lerp(b, d);
    return lerp(e, f);
}

TEST(BezierTest, BasisMatrixRowsSumToZeroAndRowThreeIsCorrected) {
    const auto m = bezierBasisMatrix();
    for (int row = 0; row < 3; ++row) {
        EXPECT_DOUBLE_EQ(m[row][0] + m[row][1] + m[row][2] + m[row][3], 0.0) << "row " << row + 1;
    }
    const std::array<double, 4> row3{-3.0, 3.0, 0.0, 0.0};
    EXPECT_EQ(m[2], row3);
    const std::array<double, 4> row4{1.0, 0.0, 0.0, 0.0};
    EXPECT_EQ(m[3], row4);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 1000; ++i) {
        const std::array<double, 4> p{u(rng), u(rng), u(rng), u(rng)};
        const double t = u(rng);
        const double bernstein = std::pow(1 - t, 3) * p[0] + 3 * t * std::pow(1 - t, 2) * p[1] +
                                 3 * t * t * (1 - t) * p[2] + t * t * t * p[3];
        EXPECT_NEAR(evalPower(bezierToPower(p), t), bernstein, 1e-14);
    }
}

TEST(CurveTest, ExactValuesAtKeys) {
    std::mt19937 rng(2);
    for (auto base : {TimeBase::GaitCyclePercent, TimeBase::ClipSeconds}) {
        for (auto mode : {HandleMode::Hermite, HandleMode::Weighted}) {
            for (auto type :
                 {HandleType::AutoClamped, HandleType::Auto, HandleType::Free, HandleType::Vector}) {
                const Curve c = randomCurve(rng, 9, base, type, mode);
                for (const Key& k : c.keys()) EXPECT_DOUBLE_EQ(c.evaluate(k.time), k.value);
            }
        }
    }
}

TEST(CurveTest, HermiteMatchesTheSpecFormula) {
    std::vector<Key> keys(2);
    keys[0] = {1, 10.0, 5.0, HandleType::Free, {-1, 0}, {1, 2.0}, Interpolation::Cubic};
    keys[1] = {2, 40.0, -7.0, HandleType::Free, {-1, 0.5}, {1, 0}, Interpolation::Cubic};
    const Curve c(TimeBase::ClipSeconds, keys);
    const double d = 30.0, m0 = 2.0, m1 = -0.5;
    for (double s = 0.0; s <= 1.0; s += 0.01) {
        const double y = (2 * s * s * s - 3 * s * s + 1) * 5.0 + (s * s * s - 2 * s * s + s) * d * m0 +
                         (-2 * s * s * s + 3 * s * s) * -7.0 + (s * s * s - s * s) * d * m1;
        EXPECT_NEAR(c.evaluate(10.0 + s * d), y, 1e-11);
    }
}

TEST(CurveTest, HermiteAndWeightedMatchDeCasteljauOnRandomSegments) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::uniform_real_distribution<double> v(-90.0, 90.0);
    double worst = 0.0;
    for (int i = 0; i < 100000; ++i) {
        const bool weighted = i % 2 == 1;
        const double x0 = v(rng), delta = 0.1 + 20.0 * u(rng);
        const double a = weighted ? u(rng) * 0.9 : 1.0 / 3.0;
        const double c = weighted ? u(rng) * (0.95 - a) : 1.0 / 3.0;
        std::vector<Key> keys(2);
        keys[0] = {1, x0, v(rng), HandleType::Free, {-1, 0}, {a * delta, v(rng) * 0.3}, Interpolation::Cubic};
        keys[1] = {2,      x0 + delta,          v(rng), HandleType::Free, {-c * delta, v(rng) * 0.3},
                   {1, 0}, Interpolation::Cubic};
        const Curve curve(TimeBase::ClipSeconds, keys, weighted ? HandleMode::Weighted : HandleMode::Hermite);
        const std::array<P, 4> ctrl{
            P{x0, keys[0].value}, P{x0 + keys[0].out.dx, keys[0].value + keys[0].out.dy},
            P{x0 + delta + keys[1].in.dx, keys[1].value + keys[1].in.dy}, P{x0 + delta, keys[1].value}};
        const P p = deCasteljau(ctrl, u(rng));
        worst = std::max(worst, std::abs(curve.evaluate(p.x) - p.y));
    }
    EXPECT_LT(worst, 1e-9);
}

TEST(BezierTest, NewtonBisectionRoundTrips) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int maxIterations = 0;
    for (int i = 0; i < 100000; ++i) {
        double a = u(rng), b = u(rng);
        if (!isMonotonicTime(a, b)) continue;
        const double x0 = -50.0 + 100.0 * u(rng), delta = 1e-3 + 50.0 * u(rng);
        const std::array<double, 4> xc{x0, x0 + a * delta, x0 + b * delta, x0 + delta};
        const double t = u(rng);
        const double x = evalPower(bezierToPower(xc), t);
        const BezierSolve s = solveBezierParameter(xc, x);
        ASSERT_TRUE(s.converged);
        maxIterations = std::max(maxIterations, s.iterations);
        EXPECT_NEAR(evalPower(bezierToPower(xc), s.t), x, 1e-11 * (1.0 + std::abs(x)));
    }
    EXPECT_LE(maxIterations, 80);
    const std::array<double, 4> flat{0.0, 1.0, 0.0, 1.0};  // X'(0.5) = 0: still solved by bisection
    const BezierSolve mid = solveBezierParameter(flat, 0.5);
    EXPECT_TRUE(mid.converged);
    EXPECT_NEAR(mid.t, 0.5, 1e-4);
    EXPECT_FALSE(solveBezierParameter({0.0, 0.3, 0.6, 1.0}, std::nan("")).converged);
    EXPECT_FALSE(solveBezierParameter({1.0, 0.3, 0.6, 1.0}, 0.5).converged);
}

TEST(BezierTest, MonotonicConditionMatchesDenseDerivative) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-0.2, 1.2);
    for (int i = 0; i < 20000; ++i) {
        const double a = u(rng), b = u(rng);
        const std::array<double, 4> c = bezierToPower({0.0, a, b, 1.0});
        double minDerivative = HUGE_VAL;
        for (int k = 0; k <= 400; ++k)
            minDerivative = std::min(minDerivative, evalPowerDerivative(c, k / 400.0));
        if (minDerivative > 1e-3) {
            EXPECT_TRUE(isMonotonicTime(a, b)) << a << " " << b;
        }
        if (minDerivative < -1e-3) {
            EXPECT_FALSE(isMonotonicTime(a, b)) << a << " " << b;
        }
    }
}

TEST(CurveTest, MonotonicityRepairLeavesLegalSegmentsAndFixesIllegalOnes) {
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int repaired = 0;
    for (int i = 0; i < 5000; ++i) {
        const double a = 1.5 * u(rng), c = 1.5 * u(rng), dyA = 40 * u(rng) - 20, dyC = 40 * u(rng) - 20;
        std::vector<Key> keys(2);
        keys[0] = {1, 0.0, 0.0, HandleType::Free, {-1, 0}, {a * 10.0, dyA}, Interpolation::Cubic};
        keys[1] = {2, 10.0, 5.0, HandleType::Free, {-c * 10.0, dyC}, {1, 0}, Interpolation::Cubic};
        const Curve curve(TimeBase::ClipSeconds, keys, HandleMode::Weighted);
        const Key& k0 = curve.keys()[0];
        const Key& k1 = curve.keys()[1];
        if (isMonotonicTime(a, 1.0 - c)) {
            EXPECT_EQ(k0.out.dx, keys[0].out.dx);
            EXPECT_EQ(k0.out.dy, keys[0].out.dy);
            EXPECT_EQ(k1.in.dx, keys[1].in.dx);
            EXPECT_TRUE(curve.repairs().empty());
        } else {
            ++repaired;
            EXPECT_FALSE(curve.repairs().empty());
            EXPECT_TRUE(isMonotonicTime(k0.out.dx / 10.0, 1.0 + k1.in.dx / 10.0));
            EXPECT_LT(k0.out.dx, keys[0].out.dx);
            EXPECT_NEAR(k0.out.dy / k0.out.dx, dyA / (a * 10.0), 1e-9);  // direction kept, length shortened
            double previous = -1.0;
            for (int s = 0; s <= 200; ++s) {
                const double x = s * 0.05;
                const double y = curve.evaluate(x);
                EXPECT_TRUE(std::isfinite(y));
                previous = x;
            }
            EXPECT_EQ(previous, 10.0);
        }
    }
    EXPECT_GT(repaired, 500);
}

TEST(CurveTest, AutoClampedNeverOvershoots) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 300; ++trial) {
        const auto base = trial % 2 ? TimeBase::GaitCyclePercent : TimeBase::ClipSeconds;
        const Curve c = randomCurve(rng, 3 + trial % 12, base, HandleType::AutoClamped);
        for (std::size_t s = 0; s < c.segmentCount(); ++s) {
            const BezierSegment seg = c.segment(s);
            const double lo = std::min(seg.y[0], seg.y[3]) - 1e-9, hi = std::max(seg.y[0], seg.y[3]) + 1e-9;
            for (int k = 0; k <= 200; ++k) {
                const double y = c.evaluate(seg.x[0] + (seg.x[3] - seg.x[0]) * k / 200.0);
                ASSERT_GE(y, lo);
                ASSERT_LE(y, hi);
            }
        }
    }
    // The plain Auto rule does overshoot on the same kind of data: the check above can fail.
    std::vector<Key> keys(4);
    const double xs[4] = {0, 10, 12, 30}, ys[4] = {0, 0, 10, 10};
    for (int i = 0; i < 4; ++i) keys[i] = {0, xs[i], ys[i], HandleType::Auto, {}, {}, Interpolation::Cubic};
    const Curve autoCurve(TimeBase::ClipSeconds, keys);
    EXPECT_LT(autoCurve.evaluate(7.0), -0.1);
}

TEST(CurveTest, AutoClampedSlopeIsZeroAtExtremaAndKeyIsThePeak) {
    std::vector<Key> keys;
    const double xs[4] = {0, 20, 45, 70}, ys[4] = {5, 18, 6, 62};
    for (int i = 0; i < 4; ++i)
        keys.push_back({0, xs[i], ys[i], HandleType::AutoClamped, {}, {}, Interpolation::Cubic});
    const Curve c(TimeBase::GaitCyclePercent, keys);
    for (std::size_t i = 0; i < c.size(); ++i) EXPECT_DOUBLE_EQ(c.keySlopes(i).second, 0.0);
    const auto ext = c.extrema();
    ASSERT_EQ(ext.size(), 4u);
    EXPECT_DOUBLE_EQ(ext[3].time, 70.0);
    EXPECT_DOUBLE_EQ(ext[3].value, 62.0);
    EXPECT_TRUE(ext[3].isMaximum);
}

TEST(CurveTest, ContinuityAtKeys) {
    std::mt19937 rng(8);
    for (auto type : {HandleType::AutoClamped, HandleType::Auto, HandleType::Aligned, HandleType::Flat}) {
        const Curve c = randomCurve(rng, 8, TimeBase::GaitCyclePercent, type);
        for (const Key& k : c.keys()) {
            const double h = 1e-7;
            EXPECT_NEAR(c.evaluate(k.time - h), c.evaluate(k.time + h), 1e-5);
            EXPECT_NEAR(c.derivative(k.time - h), c.derivative(k.time + h), 1e-4) << toString(type);
        }
    }
    const Curve broken = randomCurve(rng, 8, TimeBase::GaitCyclePercent, HandleType::Free);
    int corners = 0;
    for (const Key& k : broken.keys()) {
        if (std::abs(broken.derivative(k.time - 1e-7) - broken.derivative(k.time + 1e-7)) > 1e-2) ++corners;
    }
    EXPECT_GT(corners, 0);
}

TEST(CurveTest, PeriodicWrapUsesWrappedNeighbours) {
    std::vector<Key> keys;
    const double xs[3] = {10, 40, 80}, ys[3] = {0, 30, 10};
    for (int i = 0; i < 3; ++i)
        keys.push_back({0, xs[i], ys[i], HandleType::Auto, {}, {}, Interpolation::Cubic});
    const Curve c(TimeBase::GaitCyclePercent, keys);
    // key 0's neighbours are key 2 at 80 − 100 = −20 and key 1 at 40.
    EXPECT_NEAR(c.keySlopes(0).second, (30.0 - 10.0) / (40.0 + 20.0), 1e-12);
    EXPECT_NEAR(c.keySlopes(2).first, (0.0 - 30.0) / (110.0 - 40.0), 1e-12);
    for (double x = 0.0; x < 100.0; x += 0.7) {
        EXPECT_NEAR(c.evaluate(x), c.evaluate(x + 100.0), 1e-9);
        EXPECT_NEAR(c.evaluate(x), c.evaluate(x - 300.0), 1e-9);
    }
    EXPECT_NEAR(c.evaluate(99.999999), c.evaluate(0.0), 1e-5);
    EXPECT_NEAR(c.derivative(99.999999), c.derivative(0.0), 1e-5);
    ASSERT_EQ(c.segmentCount(), 3u);
    EXPECT_DOUBLE_EQ(c.segment(2).x[3], 110.0);
}

TEST(CurveTest, ClipExtrapolatesConstantly) {
    std::mt19937 rng(9);
    const Curve c = randomCurve(rng, 5, TimeBase::ClipSeconds, HandleType::Free);
    EXPECT_EQ(c.evaluate(-100.0), c.keys().front().value);
    EXPECT_EQ(c.evaluate(1e6), c.keys().back().value);
    EXPECT_EQ(c.derivative(-100.0), 0.0);
}

TEST(CurveTest, AutoRulesAreLocal) {
    std::mt19937 rng(10);
    for (auto type : {HandleType::AutoClamped, HandleType::Auto, HandleType::Vector}) {
        const Curve c = randomCurve(rng, 10, TimeBase::GaitCyclePercent, type);
        for (std::size_t i = 0; i < c.size(); ++i) {
            std::vector<Key> keys = c.keys();
            keys[i].value += 7.5;
            const Curve moved(c.timeBase(), keys);
            for (std::size_t j = 0; j < c.size(); ++j) {
                const std::size_t d = std::min((j + 10 - i) % 10, (i + 10 - j) % 10);
                if (d <= 1) continue;
                EXPECT_EQ(moved.keys()[j].in.dy, c.keys()[j].in.dy) << i << " " << j;
                EXPECT_EQ(moved.keys()[j].out.dy, c.keys()[j].out.dy) << i << " " << j;
            }
        }
    }
}

TEST(CurveTest, DerivativeMatchesFiniteDifference) {
    std::mt19937 rng(11);
    for (auto mode : {HandleMode::Hermite, HandleMode::Weighted}) {
        const Curve c = randomCurve(rng, 7, TimeBase::GaitCyclePercent, HandleType::Free, mode);
        for (double x = 0.3; x < 100.0; x += 1.3) {
            const double h = 1e-6;
            EXPECT_NEAR(c.derivative(x), (c.evaluate(x + h) - c.evaluate(x - h)) / (2 * h),
                        1e-4 * (1.0 + std::abs(c.derivative(x))));
        }
    }
}

TEST(CurveTest, LinearAndConstantSegments) {
    std::vector<Key> keys(3);
    keys[0] = {1, 0.0, 0.0, HandleType::AutoClamped, {}, {}, Interpolation::Linear};
    keys[1] = {2, 10.0, 20.0, HandleType::AutoClamped, {}, {}, Interpolation::Constant};
    keys[2] = {3, 20.0, 5.0, HandleType::AutoClamped, {}, {}, Interpolation::Cubic};
    const Curve c(TimeBase::ClipSeconds, keys);
    EXPECT_DOUBLE_EQ(c.evaluate(2.5), 5.0);
    EXPECT_DOUBLE_EQ(c.evaluate(19.9), 20.0);
    EXPECT_DOUBLE_EQ(c.evaluate(20.0), 5.0);
}

TEST(CurveTest, InvalidKeysThrow) {
    std::vector<Key> keys(2);
    keys[0].time = 5.0;
    keys[1].time = 5.0;
    EXPECT_THROW(Curve(TimeBase::ClipSeconds, keys), kinema::Error);
    keys[1].time = 100.0;
    EXPECT_THROW(Curve(TimeBase::GaitCyclePercent, keys), kinema::Error);
    keys[1].time = 50.0;
    keys[0].id = keys[1].id = 4;
    EXPECT_THROW(Curve(TimeBase::ClipSeconds, keys), kinema::Error);
    keys[1].id = 0;
    const Curve ok(TimeBase::ClipSeconds, keys);
    EXPECT_EQ(ok.keys()[1].id, 5u);
    keys[1].value = std::nan("");
    EXPECT_THROW(Curve(TimeBase::ClipSeconds, keys), kinema::Error);
}

/// A translation that marks what it was asked: "[text]", "%n" left for format() to fill.
std::string bracketed(const char*, const char* text, const char*, int) {
    return std::string("[") + text + "]";
}

/// Uninstalls the hook when the test ends, pass or fail, so that the other tests stay English.
struct HookGuard {
    explicit HookGuard(TranslateHook hook) { setTranslateHook(hook); }
    ~HookGuard() { setTranslateHook(nullptr); }
};

// core's sentences go through core::translate as whole patterns, their arguments filled in after the
// look-up: a curve's error (with the key's label, itself a pattern) and the units' explanation (the height's
// source and the unit's name looked up as words, the numbers as before).
TEST(CoreTranslationTest, ErrorsAndExplanationsAreBuiltFromLookedUpPatterns) {
    const Skeleton skeleton = makeDefaultSkeleton();
    const HeightEstimate english = estimateHeight(skeleton, Motion());
    std::vector<Key> keys(2);
    keys[0].time = 5.0;
    keys[1].time = 5.0;
    try {
        Curve(TimeBase::ClipSeconds, keys);
        ADD_FAILURE() << "no error for equal key times";
    } catch (const kinema::Error& e) {
        EXPECT_STREQ(e.what(), "curve key 1 (id 0): key times must be strictly increasing");
    }

    HookGuard guard(&bracketed);
    try {
        Curve(TimeBase::ClipSeconds, keys);
        ADD_FAILURE() << "no error for equal key times";
    } catch (const kinema::Error& e) {
        EXPECT_STREQ(e.what(), "[curve [key 1 (id 0)]: key times must be strictly increasing]");
    }
    const HeightEstimate h = estimateHeight(skeleton, Motion());
    char height[64], metres[64];
    std::snprintf(height, sizeof height, "%.4g", h.heightFileUnits);
    std::snprintf(metres, sizeof metres, "%.2f", h.heightFileUnits * h.metresPerUnit);
    EXPECT_EQ(english.explanation,
              std::string("rest height ") + height + " units: probably centimetres (" + metres + " m)");
    EXPECT_EQ(h.explanation,
              std::string("[[rest height] ") + height + " units: probably [centimetres] (" + metres + " m)]");
}

TEST(CurveTest, EmptyAndSingleKeyCurves) {
    const Curve empty;
    EXPECT_EQ(empty.evaluate(12.0), 0.0);
    EXPECT_TRUE(empty.excursions(-1.0, 1.0).empty());
    std::vector<Key> one(1);
    one[0] = {1, 30.0, 12.0, HandleType::AutoClamped, {}, {}, Interpolation::Cubic};
    const Curve single(TimeBase::GaitCyclePercent, one);
    EXPECT_DOUBLE_EQ(single.evaluate(0.0), 12.0);
    EXPECT_DOUBLE_EQ(single.evaluate(99.0), 12.0);
    const auto ex = single.excursions(0.0, 10.0);
    ASSERT_EQ(ex.size(), 1u);
    EXPECT_DOUBLE_EQ(ex[0].duration, 100.0);
    EXPECT_DOUBLE_EQ(ex[0].peakExcess, 2.0);
}

}  // namespace
}  // namespace kinema::core
