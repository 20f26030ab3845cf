// The ISB (Y-X-Y) shoulder angles: plane of elevation, elevation, axial rotation.

#include <gtest/gtest.h>

#include <vector>

#include "core/ClinicalAngles.h"
#include "core/DefaultSkeleton.h"
#include "core/ForwardKinematics.h"
#include "core/JointRoles.h"
#include "core/ShoulderIsb.h"

using namespace kinema::core;

namespace {

// The default skeleton (arms hanging) posed with clinical shoulder angles; returns the ISB angles.
glm::dvec3 isbFor(Side side, const glm::dvec3& clinical) {
    const Skeleton s = makeDefaultSkeleton();
    const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
    std::vector<double> row(static_cast<std::size_t>(s.channelCount()), 0.0);
    setClinicalAngles(s, cal, row.data(), ClinicalJoint::Shoulder, side, clinical);
    std::vector<glm::dvec3> pos(static_cast<std::size_t>(s.jointCount()));
    std::vector<glm::dquat> rot(pos.size());
    computeWorldPose(s, row.data(), pos.data(), rot.data());
    return isbShoulderAngles(cal, rot.data(), side);
}

TEST(ShoulderIsb, ElevationAndPlaneOfPureMotions) {
    for (Side side : {Side::Left, Side::Right}) {
        const glm::dvec3 hanging = isbFor(side, {0, 0, 0});
        EXPECT_NEAR(hanging.y, 0.0, 1e-6);
        const glm::dvec3 abduction = isbFor(side, {0, 30, 0});
        EXPECT_NEAR(abduction.x, 0.0, 1e-6) << "abduction is raised in the frontal plane";
        EXPECT_NEAR(abduction.y, 30.0, 1e-6);
        const glm::dvec3 flexion = isbFor(side, {40, 0, 0});
        EXPECT_NEAR(flexion.x, 90.0, 1e-6) << "flexion is raised forward";
        EXPECT_NEAR(flexion.y, 40.0, 1e-6);
        const glm::dvec3 extension = isbFor(side, {-25, 0, 0});
        EXPECT_NEAR(extension.x, -90.0, 1e-6);
        EXPECT_NEAR(extension.y, 25.0, 1e-6);
        const glm::dvec3 overhead = isbFor(side, {0, 80, 0});
        EXPECT_NEAR(overhead.y, 80.0, 1e-6);
    }
}

TEST(ShoulderIsb, AxialRotationMatchesTheClinicalRotationInPurePlanes) {
    for (Side side : {Side::Left, Side::Right}) {
        EXPECT_NEAR(isbFor(side, {0, 0, 20}).z, 20.0, 1e-6) << "hanging arm: no singularity for a + c";
        EXPECT_NEAR(isbFor(side, {0, 60, 20}).z, 20.0, 1e-6);
        EXPECT_NEAR(isbFor(side, {50, 0, -15}).z, -15.0, 1e-6);
    }
}

TEST(ShoulderIsb, LeftAndRightMirror) {
    const glm::dvec3 clinical(35, 25, 10);
    const glm::dvec3 l = isbFor(Side::Left, clinical), r = isbFor(Side::Right, clinical);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(l[k], r[k], 1e-9) << k;
}

}  // namespace
