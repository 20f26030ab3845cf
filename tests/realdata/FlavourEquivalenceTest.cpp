// The same motion in another skeleton flavour (every joint re-expressed in another rotation order, and a
// skeleton with a different joint set) gives the same clinical angles.

#include <gtest/gtest.h>

#include <cmath>

#include "core/ClinicalAnalysis.h"
#include "io/Bvh.h"
#include "support/TestData.h"

using namespace kinema;

namespace {

// Re-expresses every joint's rotation channels in `order` (same rotations, new channel values).
io::BvhDocument reexpress(const io::BvhDocument& in, core::RotationOrder order) {
    io::BvhDocument out = in;
    std::vector<core::Joint> joints = in.skeleton.joints();
    for (core::Joint& j : joints) {
        if (!j.rotationOrder) continue;
        std::vector<core::Channel> ch;
        for (core::Channel c : j.channels)
            if (!core::isRotation(c)) ch.push_back(c);
        for (core::Axis a : core::axesOf(order))
            ch.push_back(static_cast<core::Channel>(3 + static_cast<int>(a)));
        j.channels = ch;
    }
    out.skeleton = core::Skeleton(joints);
    out.motion = core::Motion(in.motion.frameCount(), static_cast<std::size_t>(out.skeleton.channelCount()),
                              in.motion.frameTimeSeconds());
    for (std::size_t f = 0; f < in.motion.frameCount(); ++f)
        for (int ji = 0; ji < out.skeleton.jointCount(); ++ji) {
            const core::Joint& a = in.skeleton.joint(ji);
            const core::Joint& b = out.skeleton.joint(ji);
            for (int k = 0; k < 3; ++k)
                if (a.positionColumn[static_cast<std::size_t>(k)] >= 0)
                    out.motion.value(
                        f, static_cast<std::size_t>(b.positionColumn[static_cast<std::size_t>(k)])) =
                        in.motion.value(
                            f, static_cast<std::size_t>(a.positionColumn[static_cast<std::size_t>(k)]));
            if (!a.rotationOrder) continue;
            const glm::dvec3 e =
                core::matrixToEuler(order, glm::mat3_cast(core::localRotation(a, in.motion.frame(f))));
            for (int k = 0; k < 3; ++k)
                out.motion.value(f, static_cast<std::size_t>(b.rotationColumn[static_cast<std::size_t>(k)])) =
                    e[k];
        }
    return out;
}

// The calibration every front end uses (from the motion).
core::ClinicalAngleSeries angles(const io::BvhDocument& d) {
    const core::PoseCache poses(d.skeleton, d.motion);
    const auto cal = core::calibrate(d.skeleton, d.motion, poses, core::findRoles(d.skeleton, poses).roles);
    return core::computeClinicalAngleSeries(cal, poses, d.motion.frameTimeSeconds());
}

}  // namespace

TEST(FlavourEquivalence, AnotherRotationOrderGivesTheSameClinicalAngles) {
    const auto path = test::sharedDataDir() / "bvh" / "pymo_AV_8Walk_Meredith_xyz.bvh";  // XYZ everywhere
    const io::BvhDocument a = io::readBvhFile(path);
    const core::ClinicalAngleSeries sa = angles(a);
    for (core::RotationOrder order : {core::RotationOrder::ZXY, core::RotationOrder::YZX}) {
        const io::BvhDocument b = reexpress(a, order);
        ASSERT_NE(b.motion, a.motion);
        const core::ClinicalAngleSeries sb = angles(b);
        for (std::size_t f = 0; f < sa.frameCount(); ++f)
            for (int c = 0; c < core::kAngleColumnCount; ++c)
                ASSERT_NEAR(sa.value(f, c), sb.value(f, c), 1e-6)
                    << core::columnName(core::dofOfColumn(c)) << " frame " << f;
    }
}

TEST(FlavourEquivalence, MotionBuilderNamesRenamedToCmuNamesGiveTheSameAngles) {
    // MotionBuilder names (LeftUpLeg, LeftShoulder = clavicle, LeftArm) renamed to CMU's (LeftHip,
    // LeftCollar, LeftShoulder = humerus) and re-expressed in ZXY: the same clinical angles.
    const io::BvhDocument a =
        io::readBvhFile(test::sharedDataDir() / "bvh" / "cmu_cgspeed_walk_motionbuilder_names.bvh");
    io::BvhDocument b = reexpress(a, core::RotationOrder::ZXY);
    const std::vector<std::pair<std::string, std::string>> renames = {
        {"UpLeg", "Hip"},       {"Leg", "Knee"},     {"Foot", "Ankle"},    {"ToeBase", "Toe"},
        {"Shoulder", "Collar"}, {"Arm", "Shoulder"}, {"ForeArm", "Elbow"}, {"Hand", "Wrist"}};
    std::vector<core::Joint> joints = b.skeleton.joints();
    for (core::Joint& j : joints)
        for (const std::string side : {"Left", "Right"})
            for (const auto& [from, to] : renames)
                if (j.name == side + from) {
                    j.name = side + to;
                    break;
                }
    b.skeleton = core::Skeleton(joints);
    ASSERT_GE(b.skeleton.find("LeftCollar"), 0);
    const auto cb = core::calibrateSegments(b.skeleton, core::findJointRoles(b.skeleton));
    EXPECT_EQ(b.skeleton.joint(cb.roles.joint(core::Role::Shoulder, core::Side::Left)).name, "LeftShoulder");
    const core::ClinicalAngleSeries sa = angles(a), sb = angles(b);
    for (std::size_t f = 0; f < sa.frameCount(); ++f)
        for (int c = 0; c < core::kAngleColumnCount; ++c)
            ASSERT_NEAR(sa.value(f, c), sb.value(f, c), 1e-6)
                << core::columnName(core::dofOfColumn(c)) << " frame " << f;
}

TEST(FlavourEquivalence, EveryRealFileHasItsLimbsFound) {
    for (const auto& path : test::realBvhFiles()) {
        const io::BvhDocument d = io::readBvhFile(path, {{}, true});
        const auto cal = core::calibrateSegments(d.skeleton, core::findJointRoles(d.skeleton));
        for (core::ClinicalJoint j : core::kAllClinicalJoints)
            for (core::Side s : core::kBothSides)
                EXPECT_TRUE(cal.isAvailable(j, s))
                    << path.filename() << " " << core::toString(j) << " " << core::toString(s);
    }
}
