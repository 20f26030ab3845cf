// "Handles skeletons from 17 to 165 joints and any units (frame the camera on the figure)": synthetic
// humanoids of 17 and 165 joints, in metres, centimetres, millimetres and inches, in every body model
// and camera preset, are framed: every joint on screen and the figure a good part of the view's height.

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "support/TestData.h"
#include "core/ForwardKinematics.h"
#include "core/Skeleton.h"
#include "ui/scene/Scene.h"

using namespace kinema;

namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;

// A standing humanoid 1.7 units x `unit` tall: pelvis, spine, neck, head, legs and arms (17 joints),
// plus, when `detailed`, five three-joint fingers per hand, toes and helper joints up to 165 joints.
core::Skeleton humanoid(double unit, bool detailed) {
    std::vector<core::Joint> joints;
    auto add = [&](const std::string& name, int parent, glm::dvec3 offset) {
        core::Joint j;
        j.name = name;
        j.parent = parent;
        j.offset = offset * unit;
        if (parent < 0)
            j.channels = {core::Channel::Xposition, core::Channel::Yposition, core::Channel::Zposition,
                          core::Channel::Zrotation, core::Channel::Xrotation, core::Channel::Yrotation};
        else
            j.channels = {core::Channel::Zrotation, core::Channel::Xrotation, core::Channel::Yrotation};
        joints.push_back(j);
        return static_cast<int>(joints.size()) - 1;
    };
    const int hips = add("Hips", -1, {0, 0.95, 0});
    const int spine = add("Spine", hips, {0, 0.12, 0});
    const int chest = add("Chest", spine, {0, 0.25, 0});
    const int neck = add("Neck", chest, {0, 0.2, 0});
    add("Head", neck, {0, 0.12, 0});
    std::vector<int> hands;
    for (const double s : {1.0, -1.0}) {
        const std::string side = s > 0 ? "Left" : "Right";
        const int upLeg = add(side + "UpLeg", hips, {0.1 * s, -0.05, 0});
        const int leg = add(side + "Leg", upLeg, {0, -0.43, 0});
        add(side + "Foot", leg, {0, -0.42, 0});
        const int arm = add(side + "Arm", chest, {0.18 * s, 0.15, 0});
        const int foreArm = add(side + "ForeArm", arm, {0, -0.3, 0});
        hands.push_back(add(side + "Hand", foreArm, {0, -0.26, 0}));
    }
    if (detailed) {
        for (std::size_t h = 0; h < hands.size(); ++h)
            for (int f = 0; f < 5; ++f) {
                int parent = hands[h];
                for (int k = 0; k < 3; ++k)
                    parent = add("Finger" + std::to_string(h) + std::to_string(f) + std::to_string(k), parent,
                                 {0.01 * (f - 2), -0.03, 0});
            }
        for (int i = 0; static_cast<int>(joints.size()) < 165; ++i)  // twist and helper joints
            add("Helper" + std::to_string(i), 1 + i % 12, {0.001 * (i % 3), -0.002, 0.001});
    }
    return core::Skeleton(std::move(joints));
}

// Three frames: standing, a step with the pelvis a little forward, and a lean.
core::Motion motionFor(const core::Skeleton& s, double unit) {
    core::Motion m(3, static_cast<std::size_t>(s.channelCount()), 1.0 / 30.0);
    for (std::size_t f = 0; f < 3; ++f) {
        m.value(f, 2) = 0.3 * unit * static_cast<double>(f);  // Zposition of the root
        for (std::size_t c = 6; c < m.channelCount(); c += 3) m.value(f, c + 1) = 10.0 * static_cast<double>(f);
    }
    return m;
}

struct Case {
    const char* name;
    double unit;
    bool detailed;
};

class GlSceneFramingTest : public ::testing::TestWithParam<Case> {};

TEST_P(GlSceneFramingTest, EveryModelAndCameraFramesTheWholeFigure) {
    const Case c = GetParam();
    const core::Skeleton skeleton = humanoid(c.unit, c.detailed);
    ASSERT_EQ(skeleton.jointCount(), c.detailed ? 165 : 17);
    const core::Motion motion = motionFor(skeleton, c.unit);
    const core::PoseCache poses(skeleton, motion);
    ui::Scene scene;
    scene.setSkeleton(skeleton, poses);
    for (const auto model : {ui::BodyModel::Lines, ui::BodyModel::Surfaces, ui::BodyModel::Mesh})
        for (const auto camera : {ui::CameraPreset::Front, ui::CameraPreset::Side}) {
            SCOPED_TRACE(std::to_string(static_cast<int>(model)) + "/" + std::to_string(static_cast<int>(camera)));
            scene.setBodyModel(model);
            scene.setCameraPreset(camera);
            scene.showFrame(1);
            const QImage image = scene.renderOffscreen(kWidth, kHeight);
            if (model == ui::BodyModel::Mesh && camera == ui::CameraPreset::Front)
                image.save(QString::fromStdString((test::scratchDir(std::string("ui-framing-") + c.name) / "mesh-front.png").string()));
            double top = kHeight, bottom = 0;
            for (int j = 0; j < skeleton.jointCount(); ++j) {
                const QPointF p = scene.projectJoint(j);
                EXPECT_TRUE(p.x() >= 0 && p.x() < kWidth && p.y() >= 0 && p.y() < kHeight)
                    << skeleton.joint(j).name << " at " << p.x() << ", " << p.y();
                top = std::min(top, p.y());
                bottom = std::max(bottom, p.y());
            }
            EXPECT_GT(bottom - top, 0.4 * kHeight) << "the figure is drawn too small";
        }
}

INSTANTIATE_TEST_SUITE_P(GlUnits, GlSceneFramingTest,
                         ::testing::Values(Case{"joints17_metres", 1.0, false}, Case{"joints17_millimetres", 1000.0, false},
                                           Case{"joints165_centimetres", 100.0, true},
                                           Case{"joints165_inches", 100.0 / 2.54, true}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
