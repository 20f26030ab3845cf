#include "core/CurveSet.h"

#include <gtest/gtest.h>

#include <random>

#include "core/CurveTestSupport.h"
#include "core/Error.h"

namespace kinema::core {
namespace {

CurveEntry entry(const std::string& joint, const std::string& side, const Curve& curve) {
    CurveEntry e;
    e.joint = joint;
    e.side = side;
    e.dof = "flexion";
    e.curve = curve;
    return e;
}

TEST(CurveSetTest, SetFindReplaceRemove) {
    std::mt19937 rng(51);
    CurveSet set;
    const Curve a = test::randomCurve(rng, 4, TimeBase::GaitCyclePercent, HandleType::AutoClamped);
    const Curve b = test::randomCurve(rng, 5, TimeBase::GaitCyclePercent, HandleType::AutoClamped);
    set.set(entry("knee", "left", a));
    set.set(entry("knee", "right", a));
    set.set(entry("knee", "left", b));
    ASSERT_EQ(set.curves().size(), 2u);
    ASSERT_NE(set.find("knee", "left", "flexion"), nullptr);
    EXPECT_EQ(set.find("knee", "left", "flexion")->curve.size(), 5u);
    EXPECT_EQ(set.find("hip", "left", "flexion"), nullptr);
    EXPECT_TRUE(set.remove("knee", "right", "flexion"));
    EXPECT_FALSE(set.remove("knee", "right", "flexion"));
    EXPECT_THROW(set.set(entry("hip", "left", Curve(TimeBase::ClipSeconds))), kinema::Error);
}

TEST(CurveSetTest, PaperCurvesDriveBothSides) {
    std::mt19937 rng(52);
    CurveSet set;
    for (const std::string& joint : paperJointRoles()) {
        set.set(entry(joint, kSideBoth,
                      test::randomCurve(rng, 4, TimeBase::GaitCyclePercent, HandleType::AutoClamped)));
    }
    ASSERT_EQ(set.curves().size(), 5u);
    EXPECT_TRUE(set.hasSharedSides());
    const CurveEntry* left = set.find("ankle", "left", "flexion");
    const CurveEntry* right = set.find("ankle", "right", "flexion");
    ASSERT_NE(left, nullptr);
    EXPECT_EQ(left, right);
    const CurveSet expanded = set.expandBothSides(50.0);
    ASSERT_EQ(expanded.curves().size(), 10u);
    EXPECT_FALSE(expanded.hasSharedSides());
    const Curve& l = expanded.find("elbow", "left", "flexion")->curve;
    const Curve& r = expanded.find("elbow", "right", "flexion")->curve;
    EXPECT_NE(&l, &r);
    for (double x = 0; x < 100; x += 3.1) EXPECT_NEAR(r.evaluate(x + 50.0), l.evaluate(x), 1e-9);
}

TEST(CurveSetTest, PhaseLockWraps) {
    EXPECT_DOUBLE_EQ(CurveSet::lockedRightCursor(10.0), 60.0);
    EXPECT_DOUBLE_EQ(CurveSet::lockedRightCursor(70.0), 20.0);
    EXPECT_DOUBLE_EQ(CurveSet::lockedRightCursor(-10.0), 40.0);
    CurveSet set;
    EXPECT_DOUBLE_EQ(set.cursorRight(), 50.0);
    set.setCursors(12.0, 62.0);
    set.setPhaseLock(true);
    EXPECT_TRUE(set.phaseLock());
    EXPECT_DOUBLE_EQ(set.cursorLeft(), 12.0);
}

}  // namespace
}  // namespace kinema::core
