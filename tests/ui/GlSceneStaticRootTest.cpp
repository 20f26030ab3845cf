// "A root that never moves and sits at the origin (a `joint_Root` above `Hips`, common in game-studio
// skeletons) is drawn as a long bone from the origin to the hips, and Follow the pelvis follows the
// origin": a real walking capture written again with such a root above its own (without channels, and with
// six channels that stay zero), read back from a file as a user would open it.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "UiTestSupport.h"
#include "io/Bvh.h"
#include "support/TestData.h"
#include "ui/scene/Scene.h"
#include "ui/scene/SceneAccess.h"

using namespace kinema;

namespace {

// `bvh` with a root named joint_Root at the origin above its root; `channels`: the new root's channels
// (their values stay zero in every frame).
io::BvhDocument withStaticRoot(const io::BvhDocument& bvh, const std::vector<core::Channel>& channels) {
    std::vector<core::Joint> joints;
    core::Joint root;
    root.name = "joint_Root";
    root.channels = channels;
    joints.push_back(root);
    for (core::Joint j : bvh.skeleton.joints()) {
        j.parent += 1;  // -1 (the old root) becomes 0, the new root
        joints.push_back(j);
    }
    const core::Skeleton skeleton(std::move(joints));
    const std::size_t extra = channels.size();
    core::Motion motion(bvh.motion.frameCount(), static_cast<std::size_t>(skeleton.channelCount()),
                        bvh.motion.frameTimeSeconds());
    for (std::size_t f = 0; f < motion.frameCount(); ++f)
        for (std::size_t c = 0; c < bvh.motion.channelCount(); ++c) motion.value(f, c + extra) = bvh.motion.value(f, c);
    const auto path = test::scratchDir("ui-static-root-" + std::to_string(extra)) / "with_joint_root.bvh";
    io::writeBvhFile(path, skeleton, motion);
    return io::readBvhFile(path);
}

class GlSceneStaticRootTest : public ::testing::TestWithParam<int> {};

TEST_P(GlSceneStaticRootTest, NoBoneFromAStillRootAndFollowTracksThePelvis) {
    const io::BvhDocument original = io::readBvhFile(test::sharedDataDir() / "bvh" / "cmu_cgspeed_walk_motionbuilder_names.bvh");
    const std::vector<core::Channel> channels =
        GetParam() == 0 ? std::vector<core::Channel>{}
                        : std::vector<core::Channel>{core::Channel::Xposition, core::Channel::Yposition, core::Channel::Zposition,
                                                     core::Channel::Zrotation, core::Channel::Xrotation, core::Channel::Yrotation};
    const io::BvhDocument bvh = withStaticRoot(original, channels);
    ASSERT_EQ(bvh.skeleton.joint(0).name, "joint_Root");
    const int hips = bvh.skeleton.find("Hips");
    ASSERT_EQ(hips, 1);
    const core::PoseCache poses(bvh.skeleton, bvh.motion);
    ui::Scene scene;
    scene.setSkeleton(bvh.skeleton, poses);

    const auto bones = ui::detail::SceneAccess::drawnBones(scene);
    for (const auto& b : bones) EXPECT_NE(b.first, 0) << "a bone is drawn from joint_Root to " << bvh.skeleton.joint(b.second).name;
    const core::PoseCache originalPoses(original.skeleton, original.motion);
    ui::Scene plain;
    plain.setSkeleton(original.skeleton, originalPoses);
    EXPECT_EQ(bones.size(), ui::detail::SceneAccess::drawnBones(plain).size()) << "the same figure as without the extra root";

    // Follow: the camera moves with the hips, which walk away from the origin.
    scene.setFollowRoot(true);
    const std::size_t last = poses.frameCount() - 1;
    auto focal = [&scene] {
        double fp[3];
        ui::detail::SceneAccess::renderer(scene)->GetActiveCamera()->GetFocalPoint(fp);
        return glm::dvec3(fp[0], 0.0, fp[2]);
    };
    scene.showFrame(0);
    const glm::dvec3 start = focal();
    scene.showFrame(static_cast<int>(last));
    glm::dvec3 walked = poses.position(last, hips) - poses.position(0, hips);
    walked.y = 0.0;
    ASSERT_GT(glm::length(walked), 50.0) << "the capture walks";
    EXPECT_LT(glm::length((focal() - start) - walked), 1e-6 * glm::length(walked)) << "the camera follows the hips";

    // The figure, not the origin, is framed: the hips are on screen and the view is not stretched to the origin.
    scene.setFollowRoot(false);
    const QImage image = scene.renderOffscreen(320, 240);
    const QPointF p = scene.projectJoint(hips);
    EXPECT_TRUE(p.x() > 0 && p.x() < 320 && p.y() > 0 && p.y() < 240) << p.x() << ", " << p.y();
}

INSTANTIATE_TEST_SUITE_P(GlChannels, GlSceneStaticRootTest, ::testing::Values(0, 6),
                         [](const auto& info) { return info.param == 0 ? std::string("noChannels") : std::string("sixStillChannels"); });

}  // namespace
