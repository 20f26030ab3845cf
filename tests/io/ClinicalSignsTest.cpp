// Signs of every clinical DOF on both sides, read with the calibration from the motion on three skeleton
// layouts of the same walk: an N-pose skeleton (Kinema's own, arms hanging at rest), a T-pose one (arms
// sideways at rest) and a Maya-style one (every bone along its joint's local X, right chains along -X).
// The walk is the normal demo gait; one DOF at a time is turned by a known +15 degrees over a twentieth of
// the frames (through the inverse, on Kinema's skeleton whose calibration is known by construction), then the
// skeleton is re-expressed; the change read back must be +15 in that DOF and small in the others.

#include <gtest/gtest.h>

#include <cmath>

#include "core/ClinicalAnalysis.h"
#include "io/DemoGaits.h"
#include "support/Reparameterise.h"

using namespace kinema;
using core::ClinicalJoint;
using core::Side;

namespace {

constexpr double kTurnDeg = 15.0;

// Arms sideways at rest: every arm joint's frame turned a quarter about the forward axis (Z of Kinema's
// skeleton points forward, its left is +X).
std::vector<glm::dquat> tPoseRestRotations(const core::Skeleton& s) {
    std::vector<glm::dquat> rest(static_cast<std::size_t>(s.jointCount()), glm::dquat(1.0, 0.0, 0.0, 0.0));
    for (int j = 0; j < s.jointCount(); ++j) {
        const std::string& n = s.joint(j).name;
        const bool left = n.rfind("Left", 0) == 0, right = n.rfind("Right", 0) == 0;
        if ((left || right) && (n.find("Arm") != std::string::npos || n.find("Hand") != std::string::npos) &&
            !s.joint(j).isEndSite)
            rest[static_cast<std::size_t>(j)] =
                glm::angleAxis(glm::radians(left ? -90.0 : 90.0), glm::dvec3(0.0, 0.0, 1.0));
    }
    return rest;
}

core::ClinicalAngleSeries anglesFromMotion(const core::Skeleton& s, const core::Motion& m) {
    const core::PoseCache poses(s, m);
    core::MotionCalibrationOptions opt;
    opt.frameTimeSeconds = m.frameTimeSeconds();
    const core::SegmentCalibration cal = core::calibrateFromMotion(s, core::findJointRoles(s), poses, opt);
    return core::computeClinicalAngleSeries(cal, poses, m.frameTimeSeconds());
}

TEST(ClinicalSigns, EveryDofOnBothSidesOnNPoseTPoseAndMayaStyleSkeletons) {
    const io::BvhDocument walk = io::bakeDemoGait("normal", 4, 60.0);
    const core::Skeleton& s = walk.skeleton;
    ASSERT_TRUE(core::isKinemaSkeleton(s));
    const core::SegmentCalibration construction = core::calibrateSegments(s, core::findJointRoles(s));
    const core::PoseCache basePoses(s, walk.motion);
    const core::ClinicalAngleSeries known =
        core::computeClinicalAngleSeries(construction, basePoses, walk.motion.frameTimeSeconds());
    const std::size_t n = walk.motion.frameCount();
    const std::size_t first = n / 2, count = n / 20;

    struct Layout {
        std::string name;
        std::vector<glm::dquat> rest;
    };
    const std::vector<Layout> layouts = {
        {"N-pose",
         std::vector<glm::dquat>(static_cast<std::size_t>(s.jointCount()), glm::dquat(1.0, 0.0, 0.0, 0.0))},
        {"T-pose", tPoseRestRotations(s)},
        {"Maya-style", test::mayaStyleRestRotations(s)}};
    for (const Layout& layout : layouts) {
        SCOPED_TRACE(layout.name);
        const test::Reexpressed base = test::withRestRotations(s, walk.motion, layout.rest);
        const core::ClinicalAngleSeries baseAngles = anglesFromMotion(base.skeleton, base.motion);
        for (ClinicalJoint joint : core::kAllClinicalJoints)
            for (Side side : core::kBothSides)
                for (int slot = 0; slot < 3; ++slot) {
                    SCOPED_TRACE(core::columnName({joint, side, slot}));
                    core::Motion turned = walk.motion;
                    std::vector<glm::dvec3> desired(count);
                    for (std::size_t i = 0; i < count; ++i) {
                        for (int k = 0; k < 3; ++k)
                            desired[i][k] = known.value(first + i, core::angleColumn(joint, side, k));
                        desired[i][slot] += kTurnDeg;
                    }
                    core::setClinicalAngles(s, construction, turned, first, count, joint, side,
                                            desired.data());
                    const test::Reexpressed r = test::withRestRotations(s, turned, layout.rest);
                    const core::ClinicalAngleSeries read = anglesFromMotion(r.skeleton, r.motion);
                    std::array<double, 3> change{};
                    for (std::size_t i = 0; i < count; ++i)
                        for (int k = 0; k < 3; ++k)
                            change[static_cast<std::size_t>(k)] +=
                                (read.value(first + i, core::angleColumn(joint, side, k)) -
                                 baseAngles.value(first + i, core::angleColumn(joint, side, k))) /
                                static_cast<double>(count);
                    EXPECT_NEAR(change[static_cast<std::size_t>(slot)], kTurnDeg, 3.0);
                    for (int k = 0; k < 3; ++k) {
                        if (k == slot) continue;
                        EXPECT_LT(std::abs(change[static_cast<std::size_t>(k)]), 4.0) << "slot " << k;
                    }
                }
    }
}

// Kinema's own skeleton keeps the calibration it was built with: the demo gaits read their curves.
TEST(ClinicalSigns, KinemaSkeletonUsesItsConstructionCalibration) {
    const io::BvhDocument walk = io::bakeDemoGait("stiff-knee", 2, 60.0);
    const core::PoseCache poses(walk.skeleton, walk.motion);
    const core::SegmentCalibration cal =
        core::calibrate(walk.skeleton, walk.motion, poses, core::findRoles(walk.skeleton, poses).roles);
    EXPECT_EQ(cal.neutral.kind, core::Neutral::Kind::Construction);
    const core::SegmentCalibration construction =
        core::calibrateSegments(walk.skeleton, core::findJointRoles(walk.skeleton));
    for (std::size_t k = 0; k < cal.segments.size(); ++k) {
        EXPECT_EQ(cal.segments[k].joint, construction.segments[k].joint);
        EXPECT_NEAR(std::abs(glm::dot(cal.segments[k].anatomical, construction.segments[k].anatomical)), 1.0,
                    1e-12);
    }
    // Any other skeleton is calibrated from its motion, however close to Kinema's.
    core::Skeleton renamed = walk.skeleton;
    std::vector<core::Joint> joints = renamed.joints();
    joints[1].name = "Spine_";
    EXPECT_FALSE(core::isKinemaSkeleton(core::Skeleton(joints)));
}

}  // namespace
