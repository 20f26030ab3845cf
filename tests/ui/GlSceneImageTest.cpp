// Image regression tests of the 3D view: each body model of a real capture (read-only shared data, so
// the baselines do not move when the demo gait or the analysis change) at a fixed frame, with fixed
// joint states, window size and camera, multisampling off, against tests/baselines/ with OpenImageIO.

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "support/TestData.h"
#include "io/Bvh.h"
#include "ui/scene/Scene.h"

using namespace kinema;

namespace {

constexpr int kWidth = 480;
constexpr int kHeight = 360;
// A pixel fails when a channel differs by more than 0.1 (of 1.0); llvmpipe renders the same on every run,
// other drivers differ on edges: allow 0.5 % failing pixels.
constexpr float kFailThreshold = 0.1f;
constexpr double kMaxFailingFraction = 0.005;

OIIO::ImageBuf toImageBuf(const QImage& image) {
    const QImage rgb = image.convertToFormat(QImage::Format_RGB888);
    OIIO::ImageSpec spec(rgb.width(), rgb.height(), 3, OIIO::TypeDesc::UINT8);
    OIIO::ImageBuf buf(spec);
    for (int y = 0; y < rgb.height(); ++y)
        buf.set_pixels(OIIO::ROI(0, rgb.width(), y, y + 1), OIIO::TypeDesc::UINT8, rgb.constScanLine(y));
    return buf;
}

struct Capture {
    io::BvhDocument bvh;
    core::PoseCache poses;
};

const Capture& jumpingJacks() {
    static const Capture capture = [] {
        Capture c;
        c.bvh = io::readBvhFile(test::sharedDataDir() / "bvh" / "cmu_mixed_rotorder_jumping_jacks.bvh");
        c.poses = core::PoseCache(c.bvh.skeleton, c.bvh.motion);
        return c;
    }();
    return capture;
}

// Every state's colour appears: joint j gets state j % 4.
std::vector<ui::RangeState> fixedStates(int jointCount) {
    std::vector<ui::RangeState> states;
    for (int j = 0; j < jointCount; ++j) states.push_back(static_cast<ui::RangeState>(j % 4));
    return states;
}

void compareWithBaseline(ui::BodyModel model, const std::string& name) {
    const Capture& c = jumpingJacks();
    ui::Scene scene;
    scene.setSkeleton(c.bvh.skeleton, c.poses);
    scene.setBodyModel(model);
    scene.setCameraPreset(ui::CameraPreset::Front);
    scene.showFrame(40);
    scene.setJointStates(fixedStates(c.bvh.skeleton.jointCount()));
    const int selected = c.bvh.skeleton.find("LeftKnee");  // its ring and name are part of the image
    ASSERT_GE(selected, 0);
    scene.setSelectedJoint(selected);
    const QImage image = scene.renderOffscreen(kWidth, kHeight);
    ASSERT_EQ(image.width(), kWidth);
    const auto outDir = test::scratchDir("ui-images-" + name);
    const std::string rendered = (outDir / (name + ".png")).string();
    image.save(QString::fromStdString(rendered));
    const auto baselinePath = test::sourceDir() / "tests" / "baselines" / (name + ".png");
    ASSERT_TRUE(std::filesystem::exists(baselinePath)) << "no baseline; review and copy " << rendered;
    OIIO::ImageBuf baseline(baselinePath.string());
    ASSERT_TRUE(baseline.read(0, 0, true, OIIO::TypeDesc::UINT8)) << baseline.geterror();
    OIIO::ImageBuf actual = toImageBuf(image);
    const auto result = OIIO::ImageBufAlgo::compare(actual, baseline, kFailThreshold, 0.02f);
    const double failing = static_cast<double>(result.nfail) / (kWidth * kHeight);
    if (failing > kMaxFailingFraction || result.error) {
        OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(actual, baseline);
        diff = OIIO::ImageBufAlgo::mul(diff, 4.0f);
        diff.write((outDir / (name + "-diff.png")).string());
    }
    EXPECT_FALSE(result.error);
    EXPECT_LE(failing, kMaxFailingFraction) << result.nfail << " pixels differ; rendered " << rendered;
}

}  // namespace

TEST(GlSceneImageTest, LinesModelMatchesBaseline) { compareWithBaseline(ui::BodyModel::Lines, "scene_lines"); }
TEST(GlSceneImageTest, SurfacesModelMatchesBaseline) { compareWithBaseline(ui::BodyModel::Surfaces, "scene_surfaces"); }
TEST(GlSceneImageTest, MeshModelMatchesBaseline) { compareWithBaseline(ui::BodyModel::Mesh, "scene_mesh"); }

TEST(GlSceneImageTest, BodyModelsLookDifferent) {
    const Capture& c = jumpingJacks();
    ui::Scene scene;
    scene.setSkeleton(c.bvh.skeleton, c.poses);
    scene.setBodyModel(ui::BodyModel::Lines);
    const QImage lines = scene.renderOffscreen(kWidth, kHeight);
    scene.setBodyModel(ui::BodyModel::Mesh);
    const QImage mesh = scene.renderOffscreen(kWidth, kHeight);
    EXPECT_NE(lines, mesh);
}
