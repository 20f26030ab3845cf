#include <gtest/gtest.h>

#include "core/DefaultSkeleton.h"
#include "core/SkeletonMetrics.h"

using namespace kinema::core;

TEST(DefaultSkeleton, StandsAtTheRequestedHeightInCentimetres) {
    for (double h : {150.0, 170.0, 190.0}) {
        const Skeleton s = makeDefaultSkeleton(h);
        const Bounds b = restPoseBounds(s);
        EXPECT_NEAR(b.max.y, h, 0.02 * h);
        EXPECT_NEAR(b.min.y, 0.0, 0.02 * h);
        EXPECT_EQ(estimateHeight(s, Motion()).unit, LengthUnit::Centimetres);
    }
}

TEST(DefaultSkeleton, IsSymmetricAndUsesFlexionFirstChannels) {
    const Skeleton s = makeDefaultSkeleton();
    for (const char* part : {"Arm", "ForeArm", "UpLeg", "Leg", "Foot", "ToeBase"}) {
        const int l = s.find(std::string("Left") + part), r = s.find(std::string("Right") + part);
        ASSERT_GE(l, 0) << part;
        ASSERT_GE(r, 0) << part;
        EXPECT_DOUBLE_EQ(s.joint(l).offset.x, -s.joint(r).offset.x) << part;
        EXPECT_DOUBLE_EQ(s.joint(l).offset.y, s.joint(r).offset.y) << part;
        EXPECT_EQ(s.joint(l).rotationOrder, RotationOrder::XZY) << part;
    }
    EXPECT_GT(s.joint(s.find("LeftUpLeg")).offset.x, 0.0) << "the figure's left is +X";
}
