// The test support that re-expresses a motion with other per-joint rest orientations (random ones and
// Maya/MotionBuilder-style bone-along-X frames) keeps every world position of every real capture, and the
// mirror image negates one world coordinate.
//
// Tolerance: 1e-9 x the figure's size, where size = the largest side of the bounding box of the rest pose
// (all channels zero, offsets as in the file): the standing height for the captures here (Y up), about the
// arm span for a T-pose. Every frame of every file is checked (about 10 700 frames in all, under a second).

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/Error.h"
#include "core/ForwardKinematics.h"
#include "io/Bvh.h"
#include "support/Reparameterise.h"
#include "support/TestData.h"

namespace kinema {
namespace {

constexpr double kRelativeTolerance = 1e-9;

struct Capture {
    std::string name;
    io::BvhDocument doc;
    core::PoseCache poses;
    double size = 0.0;  ///< largest side of the rest pose's bounding box, file units
};

std::vector<glm::dvec3> restPose(const core::Skeleton& skeleton) {
    std::vector<glm::dvec3> p(static_cast<std::size_t>(skeleton.jointCount()));
    std::vector<glm::dquat> r(p.size());
    core::computeWorldPose(skeleton, nullptr, p.data(), r.data());
    return p;
}

double figureSize(const core::Skeleton& skeleton) {
    const std::vector<glm::dvec3> p = restPose(skeleton);
    glm::dvec3 lo(p.front()), hi(p.front());
    for (const glm::dvec3& q : p) {
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    const glm::dvec3 extent = hi - lo;
    return std::max({extent.x, extent.y, extent.z});
}

// Every real capture, read once for all tests here.
const std::vector<Capture>& captures() {
    static const std::vector<Capture> all = [] {
        std::vector<Capture> out;
        for (const auto& path : test::realBvhFiles()) {
            Capture c;
            c.name = path.filename().string();
            c.doc = io::readBvhFile(path);
            c.poses = core::PoseCache(c.doc.skeleton, c.doc.motion);
            c.size = figureSize(c.doc.skeleton);
            out.push_back(std::move(c));
        }
        return out;
    }();
    return all;
}

// Largest |a - b| over all frames and joints, with coordinate `negate` (0..2) of b negated when >= 0.
double maxPositionError(const core::PoseCache& a, const core::PoseCache& b, int negate = -1) {
    double worst = 0.0;
    for (std::size_t f = 0; f < a.frameCount(); ++f)
        for (int j = 0; j < a.jointCount(); ++j) {
            glm::dvec3 q = b.position(f, j);
            if (negate >= 0) q[negate] = -q[negate];
            worst = std::max(worst, glm::length(a.position(f, j) - q));
        }
    return worst;
}

// Distance between two unit quaternions as rotations (q and -q are the same rotation).
double rotationDistance(const glm::dquat& a, const glm::dquat& b) {
    return std::min(glm::length(glm::dvec4(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z)),
                    glm::length(glm::dvec4(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z)));
}

// Largest change of a rotation channel value, degrees.
double maxRotationChange(const core::Skeleton& skeleton, const core::Motion& a, const core::Motion& b) {
    double worst = 0.0;
    for (const core::Joint& j : skeleton.joints())
        for (int k = 0; k < j.rotationCount; ++k) {
            const auto column = static_cast<std::size_t>(j.rotationColumn[static_cast<std::size_t>(k)]);
            for (std::size_t f = 0; f < a.frameCount(); ++f)
                worst = std::max(worst, std::abs(a.value(f, column) - b.value(f, column)));
        }
    return worst;
}

// Checks that `r` has the original's world positions and world rotations W_j * C_j (End Sites: their
// parent's C), and that its rotation channels differ from the original's.
void expectSameMotion(const Capture& c, const test::Reexpressed& r, const std::vector<glm::dquat>& rest) {
    const core::PoseCache poses(r.skeleton, r.motion);
    ASSERT_EQ(poses.frameCount(), c.poses.frameCount());
    const double error = maxPositionError(c.poses, poses);
    EXPECT_LE(error, kRelativeTolerance * c.size)
        << "largest position error " << error << " (size " << c.size << ")";
    double worstRotation = 0.0;
    for (std::size_t f = 0; f < poses.frameCount(); ++f)
        for (int j = 0; j < poses.jointCount(); ++j) {
            const core::Joint& joint = c.doc.skeleton.joint(j);
            const glm::dquat& restOf = rest[static_cast<std::size_t>(joint.isEndSite ? joint.parent : j)];
            worstRotation = std::max(worstRotation,
                                     rotationDistance(poses.rotation(f, j), c.poses.rotation(f, j) * restOf));
        }
    EXPECT_LE(worstRotation, 1e-12);
    EXPECT_GT(maxRotationChange(c.doc.skeleton, c.doc.motion, r.motion), 1.0) << "a no-op";
    // Channel lists and orders are kept.
    ASSERT_EQ(r.skeleton.jointCount(), c.doc.skeleton.jointCount());
    for (int j = 0; j < r.skeleton.jointCount(); ++j)
        EXPECT_EQ(r.skeleton.joint(j).channels, c.doc.skeleton.joint(j).channels);
}

TEST(Reparameterise, RandomRestRotationsKeepEveryWorldPosition) {
    for (const Capture& c : captures()) {
        SCOPED_TRACE(c.name);
        for (std::uint32_t seed : {1u, 2u}) {
            SCOPED_TRACE("seed " + std::to_string(seed));
            const std::vector<glm::dquat> rest = test::randomRestRotations(c.doc.skeleton, seed);
            // Every joint of these captures has three rotation channels and no partial position set.
            for (int j = 0; j < c.doc.skeleton.jointCount(); ++j)
                EXPECT_EQ(test::acceptsRestRotation(c.doc.skeleton, j), !c.doc.skeleton.joint(j).isEndSite)
                    << c.doc.skeleton.joint(j).name;
            expectSameMotion(c, test::withRestRotations(c.doc.skeleton, c.doc.motion, rest), rest);
        }
    }
}

TEST(Reparameterise, MayaStyleRestRotationsKeepEveryWorldPositionAndAimEveryBoneAlongX) {
    for (const Capture& c : captures()) {
        SCOPED_TRACE(c.name);
        const core::Skeleton& skeleton = c.doc.skeleton;
        const std::vector<glm::dquat> rest = test::mayaStyleRestRotations(skeleton);
        const test::Reexpressed r = test::withRestRotations(skeleton, c.doc.motion, rest);
        expectSameMotion(c, r, rest);

        // The layout: each aim child's OFFSET along +X, along -X on right-side chains.
        const std::vector<bool> right = test::rightSideJoints(skeleton);
        int aimed = 0, aimedRight = 0;
        for (int j = 0; j < skeleton.jointCount(); ++j) {
            const int aim = test::mayaStyleAimChild(skeleton, j);
            if (skeleton.joint(j).isEndSite || aim < 0) continue;
            const double length = glm::length(skeleton.joint(aim).offset);
            const glm::dvec3 o = r.skeleton.joint(aim).offset;
            const double sign = right[static_cast<std::size_t>(j)] ? -1.0 : 1.0;
            EXPECT_NEAR(o.x, sign * length, 1e-9 * length) << skeleton.joint(j).name;
            EXPECT_NEAR(o.y, 0.0, 1e-9 * length) << skeleton.joint(j).name;
            EXPECT_NEAR(o.z, 0.0, 1e-9 * length) << skeleton.joint(j).name;
            ++aimed;
            aimedRight += right[static_cast<std::size_t>(j)] ? 1 : 0;
        }
        // Every joint with a child bone of non-zero length is aimed (CMU's hands have only zero-length ones).
        int withBone = 0;
        for (int j = 0; j < skeleton.jointCount(); ++j) {
            const auto children = skeleton.children(j);
            withBone += std::any_of(children.begin(), children.end(),
                                    [&](int k) { return glm::length(skeleton.joint(k).offset) > 1e-9; })
                            ? 1
                            : 0;
        }
        EXPECT_EQ(aimed, withBone);
        EXPECT_GT(aimed, skeleton.realJointCount() / 2);
        EXPECT_GT(aimedRight, 3);
        EXPECT_LT(aimedRight, aimed / 2 + 1);

        // The all-zero-channel pose is no longer the file's rest pose.
        const std::vector<glm::dvec3> before = restPose(skeleton), after = restPose(r.skeleton);
        double moved = 0.0;
        for (std::size_t j = 0; j < before.size(); ++j)
            moved = std::max(moved, glm::length(after[j] - before[j]));
        EXPECT_GT(moved, 0.05 * c.size);
    }
}

TEST(Reparameterise, RightSideChainsMatchLeftSideChainsInEveryCapture) {
    for (const Capture& c : captures()) {
        SCOPED_TRACE(c.name);
        const core::Skeleton& skeleton = c.doc.skeleton;
        const std::vector<bool> right = test::rightSideJoints(skeleton);
        std::vector<bool> left(right.size(), false);
        for (int j = 0; j < skeleton.jointCount(); ++j) {
            const std::string& n = skeleton.joint(j).name;
            const bool named =
                n.find("Left") != std::string::npos ||
                (n.size() >= 3 && n[0] == 'L' && std::isupper(static_cast<unsigned char>(n[1])) &&
                 std::islower(static_cast<unsigned char>(n[2])));
            const int p = skeleton.joint(j).parent;
            left[static_cast<std::size_t>(j)] = named || (p >= 0 && left[static_cast<std::size_t>(p)]);
        }
        const auto rightCount = std::count(right.begin(), right.end(), true);
        EXPECT_GT(rightCount, 4);
        EXPECT_EQ(rightCount, std::count(left.begin(), left.end(), true));
        for (std::size_t j = 0; j < right.size(); ++j)
            EXPECT_FALSE(right[j] && left[j]) << skeleton.joint(static_cast<int>(j)).name;
    }
}

TEST(Reparameterise, MirroredNegatesOneWorldCoordinate) {
    for (const Capture& c : captures()) {
        SCOPED_TRACE(c.name);
        for (int axis = 0; axis < 3; ++axis) {
            SCOPED_TRACE("axis " + std::to_string(axis));
            const test::Reexpressed m = test::mirrored(c.doc.skeleton, c.doc.motion, axis);
            const core::PoseCache poses(m.skeleton, m.motion);
            const double error = maxPositionError(c.poses, poses, axis);
            EXPECT_LE(error, kRelativeTolerance * c.size) << "largest position error " << error;
            // World rotations M W M: the quaternion's component on `axis` kept, the other two negated.
            double worstRotation = 0.0;
            for (std::size_t f = 0; f < poses.frameCount(); ++f)
                for (int j = 0; j < poses.jointCount(); ++j) {
                    glm::dquat expected = c.poses.rotation(f, j);
                    for (int a = 0; a < 3; ++a)
                        if (a != axis) expected[a] = -expected[a];  // glm::dquat: [0..2] = x, y, z
                    worstRotation = std::max(worstRotation, rotationDistance(poses.rotation(f, j), expected));
                }
            EXPECT_LE(worstRotation, 1e-12);
            // Mirrored twice: the original, bit for bit.
            EXPECT_EQ(test::mirrored(m.skeleton, m.motion, axis).motion, c.doc.motion);
        }
    }
    EXPECT_THROW(test::mirrored(captures().front().doc.skeleton, captures().front().doc.motion, 3), Error);
}

TEST(Reparameterise, ReexpressedMotionWritesAndReadsBackAsBvh) {
    const Capture& c = *std::find_if(captures().begin(), captures().end(), [](const Capture& x) {
        return x.name == "cmu_mixed_rotorder_jumping_jacks.bvh";
    });
    const test::Reexpressed r =
        test::withRestRotations(c.doc.skeleton, c.doc.motion, test::mayaStyleRestRotations(c.doc.skeleton));
    const auto path = test::scratchDir("Reparameterise") / "jumping_jacks_maya_style.bvh";
    io::writeBvhFile(path, r.skeleton, r.motion);
    const io::BvhDocument back = io::readBvhFile(path);
    EXPECT_EQ(back.skeleton, r.skeleton);
    EXPECT_EQ(back.motion, r.motion);
}

core::Joint joint(const char* name, int parent, glm::dvec3 offset, std::vector<core::Channel> channels,
                  bool endSite = false) {
    core::Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    j.channels = std::move(channels);
    j.isEndSite = endSite;
    return j;
}

// A small skeleton with what the real captures lack: a joint with one rotation channel, one with a partial
// set of position channels and one, not an End Site, with no channels at all.
core::Skeleton awkwardSkeleton() {
    using C = core::Channel;
    const std::vector<C> xyz = {C::Xrotation, C::Yrotation, C::Zrotation};
    return core::Skeleton({
        joint("Hips", -1, {0, 90, 0},
              {C::Xposition, C::Yposition, C::Zposition, C::Zrotation, C::Xrotation, C::Yrotation}),
        joint("Spine", 0, {0, 10, 2}, xyz),
        joint("Neck", 1, {1, 20, 0}, {C::Yposition, C::Zrotation, C::Yrotation, C::Xrotation}),  // partial
        joint("Head", 2, {0, 8, 1}, {C::Zrotation}),                                             // one axis
        joint("Head/End", 3, {0, 12, 0}, {}, true),
        joint("Tail", 0, {0, -5, -9}, {}),  // no channels, yet not an End Site
        joint("LeftLeg", 0, {9, -3, 0}, xyz),
        joint("LeftFoot", 6, {0, -40, 3}, {C::Zrotation, C::Yrotation, C::Xrotation}),
        joint("LeftFoot/End", 7, {0, -3, 12}, {}, true),
    });
}

core::Motion wavyMotion(const core::Skeleton& skeleton, std::size_t frames) {
    core::Motion motion(frames, static_cast<std::size_t>(skeleton.channelCount()), 0.01);
    for (std::size_t f = 0; f < frames; ++f)
        for (std::size_t k = 0; k < motion.channelCount(); ++k)
            motion.value(f, k) = 40.0 * std::sin(0.05 * static_cast<double>(f) + static_cast<double>(k));
    return motion;
}

TEST(Reparameterise, JointsThatCannotHoldARestRotationKeepIdentity) {
    const core::Skeleton s = awkwardSkeleton();
    const std::vector<bool> accepts = {false,  // Hips: its child Tail could not hold C_hips^-1
                                       false,  // Spine: its child Neck has a partial position set
                                       false,  // Neck: its child Head has one rotation axis
                                       false,  // Head: one rotation axis
                                       false,  // End Site
                                       false,  // Tail: no rotation channels
                                       true,  true, false};
    for (int j = 0; j < s.jointCount(); ++j)
        EXPECT_EQ(test::acceptsRestRotation(s, j), accepts[static_cast<std::size_t>(j)]) << s.joint(j).name;
    const core::Motion motion = wavyMotion(s, 200);
    const glm::dquat identity(1, 0, 0, 0);
    for (int j = 0; j < s.jointCount(); ++j) {
        std::vector<glm::dquat> rest(9, identity);
        rest[static_cast<std::size_t>(j)] = glm::normalize(glm::dquat(1, 0.2, 0, 0));
        if (accepts[static_cast<std::size_t>(j)])
            EXPECT_NO_THROW(test::withRestRotations(s, motion, rest)) << s.joint(j).name;
        else
            EXPECT_THROW(test::withRestRotations(s, motion, rest), Error) << s.joint(j).name;
    }
    EXPECT_THROW(test::withRestRotations(s, motion, {}), Error);

    const core::PoseCache before(s, motion);
    for (std::uint32_t seed : {1u, 2u}) {
        const auto rest = test::randomRestRotations(s, seed);
        for (int j = 0; j < s.jointCount(); ++j)
            EXPECT_EQ(rest[static_cast<std::size_t>(j)] != identity, accepts[static_cast<std::size_t>(j)]);
        const test::Reexpressed r = test::withRestRotations(s, motion, rest);
        EXPECT_LE(maxPositionError(before, core::PoseCache(r.skeleton, r.motion)), 1e-12 * 100.0);
        // Hips, Spine, Neck and Head (the columns before LeftLeg's) keep their values bit for bit.
        for (std::size_t column = 0; column < static_cast<std::size_t>(s.joint(6).firstChannel); ++column)
            EXPECT_EQ(r.motion.value(50, column), motion.value(50, column));
        EXPECT_GT(maxRotationChange(s, motion, r.motion), 1.0);
    }
    const test::Reexpressed maya = test::withRestRotations(s, motion, test::mayaStyleRestRotations(s));
    EXPECT_LE(maxPositionError(before, core::PoseCache(maya.skeleton, maya.motion)), 1e-12 * 100.0);
    EXPECT_NEAR(maya.skeleton.joint(7).offset.x, glm::length(s.joint(7).offset), 1e-12);
}

TEST(Reparameterise, IsRightSideKnowsTheCommonNamings) {
    for (const char* name : {"RightUpLeg", "mixamorig:RightHand", "upperarm_right", "RHipJoint", "RThumb",
                             "R_Knee", "r_ankle", "thigh_R", "hand.r", "Bip01_R_Calf"})
        EXPECT_TRUE(test::isRightSide(name)) << name;
    for (const char* name :
         {"LeftUpLeg", "Hips", "ROOT", "RootNode", "LHipJoint", "rhand", "Neck", "Chest2", "thigh_L", "Ribs"})
        EXPECT_FALSE(test::isRightSide(name)) << name;
}

}  // namespace
}  // namespace kinema
