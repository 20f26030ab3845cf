#include "core/CurveEdit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/Bezier.h"
#include "core/CurveTestSupport.h"
#include "core/Error.h"

namespace kinema::core {
namespace {

double maxDifference(const Curve& a, const Curve& b) {
    const auto [d0, d1] = a.domain();
    double worst = 0.0;
    for (int i = 0; i <= 5000; ++i) {
        const double x = d0 + (d1 - d0) * i / 5000.0;
        worst = std::max(worst, std::abs(a.evaluate(x) - b.evaluate(x)));
    }
    return worst;
}

TEST(CurveEditTest, InsertKeyPreservesShapeExactly) {
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
        const auto base = trial % 2 ? TimeBase::GaitCyclePercent : TimeBase::ClipSeconds;
        const auto mode = trial % 3 == 0 ? HandleMode::Weighted : HandleMode::Hermite;
        const HandleType types[4] = {HandleType::AutoClamped, HandleType::Auto, HandleType::Free,
                                     HandleType::Vector};
        const Curve c = test::randomCurve(rng, 3 + trial % 6, base, types[trial % 4], mode);
        const auto [d0, d1] = c.domain();
        const double x = d0 + (d1 - d0) * (0.01 + 0.98 * u(rng));
        const KeyInsertion ins = insertKey(c, x);
        ASSERT_EQ(ins.curve.size(), c.size() + 1);
        const Key& k = ins.curve.keys()[ins.index];
        EXPECT_DOUBLE_EQ(k.time, x);
        EXPECT_NEAR(k.value, c.evaluate(x), 1e-9);
        EXPECT_EQ(k.handleType, HandleType::Aligned);
        EXPECT_NEAR(ins.curve.keySlopes(ins.index).second, c.derivative(x),
                    1e-7 * (1 + std::abs(c.derivative(x))));
        EXPECT_LT(maxDifference(c, ins.curve), 1e-8) << "trial " << trial;
    }
}

TEST(CurveEditTest, InsertInTheWrapSegmentAndOutsideAClip) {
    std::vector<Key> keys;
    const double xs[3] = {20, 50, 80}, ys[3] = {0, 30, 10};
    for (int i = 0; i < 3; ++i)
        keys.push_back({0, xs[i], ys[i], HandleType::AutoClamped, {}, {}, Interpolation::Cubic});
    const Curve periodic(TimeBase::GaitCyclePercent, keys);
    const KeyInsertion wrapped = insertKey(periodic, 105.0);
    EXPECT_EQ(wrapped.index, 0u);
    EXPECT_DOUBLE_EQ(wrapped.curve.keys()[0].time, 5.0);
    EXPECT_LT(maxDifference(periodic, wrapped.curve), 1e-9);
    const Curve clip(TimeBase::ClipSeconds, keys);
    const KeyInsertion after = insertKey(clip, 95.0);
    EXPECT_EQ(after.index, 3u);
    EXPECT_DOUBLE_EQ(after.curve.keys()[3].value, 10.0);
    for (double x = 0; x <= 100; x += 0.5) EXPECT_NEAR(after.curve.evaluate(x), clip.evaluate(x), 1e-9) << x;
    EXPECT_THROW(insertKey(clip, 50.0), kinema::Error);
}

TEST(CurveEditTest, MoveKeyIsClampedBetweenNeighbours) {
    std::vector<Key> keys;
    const double xs[3] = {20, 50, 80};
    for (int i = 0; i < 3; ++i)
        keys.push_back({0, xs[i], 1.0 * i, HandleType::AutoClamped, {}, {}, Interpolation::Cubic});
    const Curve c(TimeBase::GaitCyclePercent, keys);
    const Curve moved = moveKey(c, 1, 95.0, 12.0);
    EXPECT_EQ(moved.keys()[1].id, c.keys()[1].id);
    EXPECT_DOUBLE_EQ(moved.keys()[1].time, 80.0 - kMinKeyGap);
    EXPECT_DOUBLE_EQ(moved.keys()[1].value, 12.0);
    EXPECT_DOUBLE_EQ(moveKey(c, 0, -30.0, 0.0).keys()[0].time, 0.0);
    EXPECT_LT(moveKey(c, 2, 130.0, 0.0).keys()[2].time, 100.0);
    const Curve clip(TimeBase::ClipSeconds, keys);
    EXPECT_DOUBLE_EQ(moveKey(clip, 0, -30.0, 0.0).keys()[0].time, -30.0);
    EXPECT_THROW(moveKey(clip, 3, 0.0, 0.0), std::out_of_range);
}

TEST(CurveEditTest, DraggingAnAutoHandleMakesItAlignedAndAltBreaksIt) {
    std::mt19937 rng(32);
    const Curve c = test::randomCurve(rng, 5, TimeBase::GaitCyclePercent, HandleType::AutoClamped);
    const Curve aligned = setHandle(c, 2, HandleSide::Out, {3.0, 6.0});
    EXPECT_EQ(aligned.keys()[2].handleType, HandleType::Aligned);
    EXPECT_NEAR(aligned.keySlopes(2).first, 2.0, 1e-12);
    EXPECT_NEAR(aligned.keySlopes(2).second, 2.0, 1e-12);
    const Curve inDrag = setHandle(aligned, 2, HandleSide::In, {-1.0, 1.5});
    EXPECT_NEAR(inDrag.keySlopes(2).first, -1.5, 1e-12);
    EXPECT_NEAR(inDrag.keySlopes(2).second, -1.5, 1e-12);
    const Curve broken = setHandle(aligned, 2, HandleSide::In, {-1.0, 4.0}, true);
    EXPECT_EQ(broken.keys()[2].handleType, HandleType::Free);
    EXPECT_NEAR(broken.keySlopes(2).first, -4.0, 1e-12);
    EXPECT_NEAR(broken.keySlopes(2).second, 2.0, 1e-12);
    const Curve vector = setHandleType(c, 1, HandleType::Vector);
    EXPECT_EQ(setHandle(vector, 1, HandleSide::Out, {1.0, 0.0}).keys()[1].handleType, HandleType::Free);
}

TEST(CurveEditTest, WeightedHandleDragStaysMonotonic) {
    std::mt19937 rng(33);
    const Curve c = test::randomCurve(rng, 4, TimeBase::ClipSeconds, HandleType::Free, HandleMode::Weighted);
    const double far = 3.0 * (c.keys()[2].time - c.keys()[1].time);
    const Curve dragged = setHandle(c, 1, HandleSide::Out, {far, 10.0});
    const BezierSegment s = dragged.segment(1);
    const double delta = s.x[3] - s.x[0];
    EXPECT_TRUE(isMonotonicTime((s.x[1] - s.x[0]) / delta, (s.x[2] - s.x[0]) / delta));
    EXPECT_FALSE(dragged.repairs().empty());
    const Curve backwards = setHandle(c, 1, HandleSide::Out, {-5.0, 1.0});
    EXPECT_GE(backwards.keys()[1].out.dx, 0.0);
}

TEST(CurveEditTest, SetHandleTypeAndDelete) {
    std::mt19937 rng(34);
    const Curve c = test::randomCurve(rng, 6, TimeBase::GaitCyclePercent, HandleType::Free);
    const Curve flat = setHandleType(c, 3, HandleType::Flat);
    EXPECT_EQ(flat.keySlopes(3).first, 0.0);
    EXPECT_EQ(flat.keySlopes(3).second, 0.0);
    const Curve aligned = setHandleType(c, 3, HandleType::Aligned);
    EXPECT_NEAR(aligned.keySlopes(3).first, c.keySlopes(3).second, 1e-12);
    const Curve fewer = deleteKey(c, 2);
    ASSERT_EQ(fewer.size(), 5u);
    EXPECT_FALSE(fewer.indexOfId(c.keys()[2].id).has_value());
    EXPECT_THROW(deleteKey(c, 6), std::out_of_range);
}

TEST(CurveEditTest, CopyLeftToRightShiftsByHalfACycle) {
    std::mt19937 rng(35);
    const Curve left = test::randomCurve(rng, 7, TimeBase::GaitCyclePercent, HandleType::AutoClamped);
    const Curve right = copyLeftToRight(left);
    ASSERT_EQ(right.size(), left.size());
    for (std::size_t i = 1; i < right.size(); ++i) EXPECT_LT(right.keys()[i - 1].time, right.keys()[i].time);
    for (double x = 0.0; x < 100.0; x += 0.37)
        EXPECT_NEAR(right.evaluate(x + 50.0), left.evaluate(x), 1e-9) << x;
    for (const Key& k : left.keys()) EXPECT_TRUE(right.indexOfId(k.id).has_value());
    const Curve shifted = copyLeftToRight(left, 12.5);
    EXPECT_NEAR(shifted.evaluate(20.0), left.evaluate(7.5), 1e-9);
}

}  // namespace
}  // namespace kinema::core
