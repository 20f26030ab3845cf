#include <gtest/gtest.h>

#include "core/Error.h"
#include "core/NormSet.h"

using namespace kinema::core;

TEST(NormSet, ZeroEntriesAreWidenedByTheTolerance) {
    NormSet n;
    n.zeroToleranceDeg = 3.0;
    n.setLimit(ClinicalJoint::Knee, 1, {0.0, 0.0});
    n.setLimit(ClinicalJoint::Knee, 0, {-10.0, 145.0});
    EXPECT_TRUE(n.limit(ClinicalJoint::Knee, 1).isZero());
    EXPECT_DOUBLE_EQ(*n.effectiveLimit(ClinicalJoint::Knee, 1).minDeg, -3.0);
    EXPECT_DOUBLE_EQ(*n.effectiveLimit(ClinicalJoint::Knee, 1).maxDeg, 3.0);
    EXPECT_DOUBLE_EQ(*n.effectiveLimit(ClinicalJoint::Knee, 0).minDeg, -10.0);
    EXPECT_TRUE(n.limit(ClinicalJoint::Hip, 0).empty());
}

TEST(NormSet, MinAboveMaxFailsNamingTheDof) {
    NormSet n;
    n.id = "mine";
    n.setLimit(ClinicalJoint::Elbow, 2, {10.0, 5.0});
    try {
        n.validate();
        FAIL() << "no throw";
    } catch (const kinema::Error& e) {
        EXPECT_NE(std::string(e.what()).find("limits.elbow.pronation"), std::string::npos) << e.what();
    }
}
