// Forward kinematics on hand-built skeletons whose world positions are known in closed form.

#include <gtest/gtest.h>

#include <cmath>

#include "core/Error.h"
#include "core/ForwardKinematics.h"

namespace kinema::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

glm::dvec3 rotX(const glm::dvec3& v, double deg) {
    const double c = std::cos(deg * kPi / 180), s = std::sin(deg * kPi / 180);
    return {v.x, c * v.y - s * v.z, s * v.y + c * v.z};
}
glm::dvec3 rotY(const glm::dvec3& v, double deg) {
    const double c = std::cos(deg * kPi / 180), s = std::sin(deg * kPi / 180);
    return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
}
glm::dvec3 rotZ(const glm::dvec3& v, double deg) {
    const double c = std::cos(deg * kPi / 180), s = std::sin(deg * kPi / 180);
    return {c * v.x - s * v.y, s * v.x + c * v.y, v.z};
}
glm::dvec3 rot(Axis a, const glm::dvec3& v, double deg) {
    return a == Axis::X ? rotX(v, deg) : a == Axis::Y ? rotY(v, deg) : rotZ(v, deg);
}
Channel rotationChannel(Axis a) {
    return static_cast<Channel>(3 + static_cast<int>(a));
}

Joint makeJoint(const std::string& name, int parent, glm::dvec3 offset, std::vector<Channel> channels) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    j.channels = std::move(channels);
    return j;
}

TEST(ForwardKinematics, EveryRotationOrderInClosedForm) {
    const double a1 = 30, a2 = -50, a3 = 70;
    const glm::dvec3 childOffset(1, 2, 3);
    for (RotationOrder o : kAllRotationOrders) {
        const auto axes = axesOf(o);
        const Skeleton s(
            {makeJoint("root", -1, {10, 20, 30},
                       {rotationChannel(axes[0]), rotationChannel(axes[1]), rotationChannel(axes[2])}),
             makeJoint("child", 0, childOffset, {})});
        ASSERT_EQ(s.joint(0).rotationOrder, o);
        const double row[3] = {a1, a2, a3};
        glm::dvec3 p[2];
        glm::dquat q[2];
        computeWorldPose(s, row, p, q);
        // R = R1 R2 R3 applied to a vector: the last listed rotation acts first.
        const glm::dvec3 expected =
            glm::dvec3(10, 20, 30) + rot(axes[0], rot(axes[1], rot(axes[2], childOffset, a3), a2), a1);
        EXPECT_LT(glm::length(p[0] - glm::dvec3(10, 20, 30)), 1e-14) << toString(o);
        EXPECT_LT(glm::length(p[1] - expected), 1e-12) << toString(o);
        EXPECT_LT(glm::length(q[1] * childOffset - (expected - p[0])), 1e-12);
    }
}

TEST(ForwardKinematics, ChannelsAnyOrderWithPositionsInterleaved) {
    // Columns: Zrotation Xposition Yrotation Zposition Xrotation Yposition.
    const Skeleton s({makeJoint("root", -1, {5, 97.12, 7},
                                {Channel::Zrotation, Channel::Xposition, Channel::Yrotation,
                                 Channel::Zposition, Channel::Xrotation, Channel::Yposition}),
                      makeJoint("tip", 0, {0, 0, 10}, {})});
    const double row[6] = {90, 1, 0, 3, 90, 2};
    glm::dvec3 p[2];
    glm::dquat q[2];
    computeWorldPose(s, row, p, q);
    EXPECT_LT(glm::length(p[0] - glm::dvec3(1, 2, 3)), 1e-14);  // positions replace the offset
    // R = Rz(90) Ry(0) Rx(90): (0,0,10) -> Rx -> (0,-10,0) -> Rz -> (10,0,0).
    EXPECT_LT(glm::length(p[1] - glm::dvec3(11, 2, 3)), 1e-12);
}

TEST(ForwardKinematics, PositionChannelsReplaceTheOffsetNotAddToIt) {
    // Perception Neuron: OFFSET Y 97.12 and the Y channel 97.12 on every joint.
    const Skeleton s({makeJoint("Hips", -1, {0, 97.12, 0},
                                {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                 Channel::Xrotation, Channel::Yrotation, Channel::Zrotation}),
                      makeJoint("Spine", 0, {0, 10, 0},
                                {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                 Channel::Xrotation, Channel::Yrotation, Channel::Zrotation}),
                      makeJoint("Partial", 1, {4, 5, 6}, {Channel::Yposition})});
    const double row[13] = {0, 97.12, 0, 0, 0, 0, 0, 10, 0, 0, 0, 0, -1};
    glm::dvec3 p[3];
    glm::dquat q[3];
    computeWorldPose(s, row, p, q);
    EXPECT_EQ(p[0], glm::dvec3(0, 97.12, 0));  // not 194.24
    EXPECT_LT(glm::length(p[1] - glm::dvec3(0, 107.12, 0)), 1e-12);
    // Only Y is a channel: X and Z keep the OFFSET components.
    EXPECT_LT(glm::length(p[2] - glm::dvec3(4, 106.12, 6)), 1e-12);
    EXPECT_EQ(localTranslation(s.joint(2), row), glm::dvec3(4, -1, 6));
    EXPECT_EQ(localTranslation(s.joint(2), nullptr), glm::dvec3(4, 5, 6));
}

TEST(ForwardKinematics, ThreeLevelChainComposesParentRotations) {
    const Skeleton s({makeJoint("a", -1, {0, 0, 0}, {Channel::Zrotation}),
                      makeJoint("b", 0, {1, 0, 0}, {Channel::Xrotation}), makeJoint("c", 1, {0, 1, 0}, {}),
                      makeJoint("d", 0, {0, 0, 2}, {})});
    const double row[2] = {90, 90};
    glm::dvec3 p[4];
    glm::dquat q[4];
    computeWorldPose(s, row, p, q);
    // b = Rz(90) (1,0,0) = (0,1,0); c = b + Rz(90) Rx(90) (0,1,0) = (0,1,0) + Rz(90)(0,0,1) = (0,1,1).
    EXPECT_LT(glm::length(p[1] - glm::dvec3(0, 1, 0)), 1e-15);
    EXPECT_LT(glm::length(p[2] - glm::dvec3(0, 1, 1)), 1e-15);
    EXPECT_LT(glm::length(p[3] - glm::dvec3(0, 0, 2)), 1e-15);  // a sibling ignores b's rotation
    // Rest pose: offsets only.
    computeWorldPose(s, nullptr, p, q);
    EXPECT_EQ(p[2], glm::dvec3(1, 1, 0));
}

TEST(ForwardKinematics, PoseCacheMatchesSingleFramesAndUpdates) {
    const Skeleton s({makeJoint("a", -1, {0, 0, 0}, {Channel::Xposition, Channel::Yrotation}),
                      makeJoint("b", 0, {0, 1, 0}, {Channel::Zrotation}), makeJoint("c", 1, {1, 0, 0}, {})});
    Motion motion(10000, 3, 0.01);
    for (std::size_t f = 0; f < motion.frameCount(); ++f)
        for (std::size_t c = 0; c < 3; ++c)
            motion.value(f, c) = std::sin(0.001 * static_cast<double>(f * 3 + c)) * 90;
    PoseCache cache(s, motion);
    ASSERT_EQ(cache.frameCount(), 10000u);
    glm::dvec3 p[3];
    glm::dquat q[3];
    for (std::size_t f : {std::size_t{0}, std::size_t{4095}, std::size_t{4096}, std::size_t{9999}}) {
        computeWorldPose(s, motion.frame(f), p, q);
        for (int j = 0; j < 3; ++j) {
            EXPECT_EQ(cache.position(f, j), p[j]);
            EXPECT_EQ(cache.positions(f)[j], p[j]);
        }
    }
    motion.value(5000, 2) = 45;
    cache.update(s, motion, 5000, 5001);
    computeWorldPose(s, motion.frame(5000), p, q);
    EXPECT_EQ(cache.position(5000, 2), p[2]);
}

// Frames are split between threads in chunks: every frame of every split equals the one-thread result
// exactly, across chunk borders and with more threads than cores.
TEST(ForwardKinematics, PoseCacheOnSeveralThreadsEqualsOneThread) {
    const Skeleton s({makeJoint("a", -1, {0, 0, 0}, {Channel::Xposition, Channel::Zrotation, Channel::Yrotation}),
                      makeJoint("b", 0, {0, 1, 0}, {Channel::Xrotation, Channel::Zrotation}),
                      makeJoint("c", 1, {1, 0, 0}, {})});
    Motion motion(20011, 5, 0.01);
    for (std::size_t f = 0; f < motion.frameCount(); ++f)
        for (std::size_t c = 0; c < 5; ++c) motion.value(f, c) = std::sin(0.0007 * static_cast<double>(f * 5 + c)) * 120;
    const PoseCache one(s, motion, {}, 1);
    for (unsigned threads : {2u, 3u, 8u}) {
        const PoseCache many(s, motion, {}, threads);
        ASSERT_EQ(many.frameCount(), one.frameCount());
        std::size_t mismatches = 0;
        for (std::size_t f = 0; f < motion.frameCount(); ++f)
            for (int j = 0; j < 3; ++j)
                mismatches += many.position(f, j) != one.position(f, j) || many.rotation(f, j) != one.rotation(f, j);
        EXPECT_EQ(mismatches, 0u) << threads << " threads";
    }
}

TEST(ForwardKinematics, PoseCacheCancelStopsEveryThread) {
    const Skeleton s({makeJoint("a", -1, {0, 0, 0}, {Channel::Xrotation})});
    const Motion motion(200000, 1, 0.01);
    int calls = 0;
    EXPECT_THROW(PoseCache(s, motion, [&calls](double) { return ++calls < 3; }, 4), CancelledError);
    EXPECT_EQ(calls, 3);  // progress comes from the calling thread only, and stops at the first "no"
}

TEST(ForwardKinematics, PoseCacheProgressAndCancel) {
    const Skeleton s({makeJoint("a", -1, {0, 0, 0}, {Channel::Xrotation})});
    const Motion motion(20000, 1, 0.01);
    int calls = 0;
    // One thread: the calling thread then computes (and reports) every chunk. With a worker thread, a busy
    // machine can let the worker take every chunk, leaving only the final report (this test failed so on
    // CI-like load).
    PoseCache done(
        s, motion,
        [&calls](double f) {
            ++calls;
            return f >= 0.0 && f <= 1.0;
        },
        1);
    EXPECT_GE(calls, 2);
    EXPECT_THROW(PoseCache(s, motion, [](double) { return false; }), CancelledError);
    EXPECT_THROW(PoseCache(s, Motion(3, 2, 0.01)), Error);  // channel count mismatch
}

}  // namespace
}  // namespace kinema::core
