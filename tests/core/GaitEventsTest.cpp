// Gait events on motions made in code: standing still, a figure without feet, a too short clip (never a
// throw, always a sentence why). The walking cases are in tests/realdata (demo gaits and real captures).

#include <gtest/gtest.h>

#include "core/DefaultSkeleton.h"
#include "core/GaitCycles.h"
#include "core/GaitEvents.h"
#include "core/JointRoles.h"

using namespace kinema::core;

namespace {

struct Still {
    Skeleton skeleton = makeDefaultSkeleton();
    Motion motion;
    PoseCache poses;
    SegmentCalibration cal;
    explicit Still(std::size_t frames) {
        motion = Motion(frames, static_cast<std::size_t>(skeleton.channelCount()), 1.0 / 60.0);
        poses = PoseCache(skeleton, motion);
        cal = calibrateSegments(skeleton, findJointRoles(skeleton));
    }
    GaitEventDetection detect() const {
        GaitEventOptions o;
        o.frameTimeSeconds = motion.frameTimeSeconds();
        return detectGaitEvents(skeleton, poses, cal, o);
    }
};

}  // namespace

TEST(GaitEvents, StandingStillHasNoEventsAndSaysWhy) {
    const Still s(300);
    const GaitEventDetection d = s.detect();
    EXPECT_TRUE(d.events.empty());
    EXPECT_EQ(d.locomotion, Locomotion::None);
    ASSERT_FALSE(d.messages.empty());
    EXPECT_NE(d.messages.front().find("no walking"), std::string::npos) << d.messages.front();
    ASSERT_FALSE(d.excluded.empty());
    EXPECT_EQ(d.excluded.front().reason, "standing");
}

TEST(GaitEvents, NoFeetNoEvents) {
    Still s(300);
    for (Side side : kBothSides) s.cal.roles.set({Role::Ankle, side}, -1);
    const GaitEventDetection d = s.detect();
    EXPECT_TRUE(d.events.empty());
    ASSERT_EQ(d.messages.size(), 1u);
    EXPECT_NE(d.messages[0].find("no feet"), std::string::npos);
}

TEST(GaitEvents, TooShortOrEmptySaysSo) {
    for (std::size_t frames : {0u, 1u, 20u}) {
        const Still s(frames);
        GaitEventDetection d;
        ASSERT_NO_THROW(d = s.detect());
        EXPECT_TRUE(d.events.empty());
        ASSERT_FALSE(d.messages.empty());
    }
}
