// Every real capture loads, and `kinema info` reports what the file holds. The expected values were
// counted independently of Kinema with grep/awk over the files (ROOT/JOINT lines, "End Site" lines,
// the sum of CHANNELS counts, non-empty rows after "Frame Time:", the rotation letters of each CHANNELS
// line).

#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include "app/cli/Cli.h"
#include "io/Bvh.h"
#include "support/TestData.h"

namespace kinema {
namespace {

struct Expected {
    const char* file;
    int joints;
    int endSites;
    int channels;
    std::size_t declared;
    std::size_t rows;
    double frameTime;
    std::map<std::string, int> orders;  // rotation order -> joints
    std::size_t warnings;
};

const Expected kExpected[] = {
    {"assimp_Boxing_Toes_100fps_frames_mismatch.bvh", 21, 5, 66, 3069, 3070, 0.01, {{"ZXY", 21}}, 1},
    {"cmu_cgspeed_131_01_startwalkstop.bvh", 31, 7, 96, 994, 994, 0.0083333, {{"ZXY", 12}, {"ZYX", 19}}, 0},
    {"cmu_cgspeed_walk_motionbuilder_names.bvh", 31, 7, 96, 344, 344, 0.0083333, {{"ZYX", 31}}, 0},
    {"cmu_mixed_rotorder_jumping_jacks.bvh", 31, 7, 96, 125, 125, 0.03333, {{"ZXY", 12}, {"ZYX", 19}}, 0},
    {"fair_dab_xyz_mixed_thumbs.bvh", 27, 7, 84, 339, 339, 0.0333333, {{"XYZ", 25}, {"YXZ", 2}}, 0},
    {"neuron_xyz_milad_125fps_blankline.bvh", 59, 13, 354, 422, 422, 0.008, {{"XYZ", 59}}, 0},
    {"optitrack_arena_louise_100fps_crlf.bvh", 18, 5, 57, 2998, 2998, 0.01, {{"ZXY", 18}}, 0},
    {"pymo_AV_8Walk_Meredith_xyz.bvh", 23, 7, 72, 1064, 1064, 0.008333, {{"XYZ", 23}}, 0},
    {"rokoko_jesse_dance_100fps.bvh", 60, 13, 183, 1007, 1007, 0.01, {{"YXZ", 60}}, 0},
    {"xia_style_neutral_01_000.bvh", 31, 7, 96, 327, 327, 0.008333, {{"ZYX", 31}}, 0},
};

TEST(RealFilesInfo, EveryFileIsListedHere) {
    const auto files = test::realBvhFiles();
    ASSERT_EQ(files.size(), std::size(kExpected));
    for (std::size_t i = 0; i < files.size(); ++i) EXPECT_EQ(files[i].filename().string(), kExpected[i].file);
}

TEST(RealFilesInfo, ReaderMatchesIndependentCounts) {
    for (const Expected& e : kExpected) {
        SCOPED_TRACE(e.file);
        const io::BvhDocument doc = io::readBvhFile(test::sharedDataDir() / "bvh" / e.file);
        const core::Skeleton& s = doc.skeleton;
        EXPECT_EQ(s.realJointCount(), e.joints);
        EXPECT_EQ(s.jointCount() - s.realJointCount(), e.endSites);
        EXPECT_EQ(s.channelCount(), e.channels);
        EXPECT_EQ(doc.declaredFrames, e.declared);
        EXPECT_EQ(doc.motion.frameCount(), e.rows);
        EXPECT_EQ(doc.motion.frameTimeSeconds(), e.frameTime);
        EXPECT_EQ(doc.warnings.size(), e.warnings);
        std::map<std::string, int> orders;
        for (const core::Joint& j : s.joints())
            if (j.rotationOrder) ++orders[std::string(core::toString(*j.rotationOrder))];
        EXPECT_EQ(orders, e.orders);
        EXPECT_EQ(s.roots().size(), 1u);
    }
}

TEST(RealFilesInfo, InfoCommandReportsCountsAndOrders) {
    for (const Expected& e : kExpected) {
        SCOPED_TRACE(e.file);
        std::ostringstream out, err;
        const std::string path = (test::sharedDataDir() / "bvh" / e.file).string();
        ASSERT_EQ(cli::runCli({"info", path}, out, err), 0) << err.str();
        const std::string text = out.str();
        const std::string joints =
            "joints:         " + std::to_string(e.joints) + " (+" + std::to_string(e.endSites);
        EXPECT_NE(text.find(joints), std::string::npos) << text;
        const std::string frames = "frames:         " + std::to_string(e.rows) + " present, " +
                                   std::to_string(e.declared) + " declared";
        EXPECT_NE(text.find(frames), std::string::npos) << text;
        std::string orders = "rotation order:";
        for (const auto& [name, count] : e.orders) orders += " " + name + " x" + std::to_string(count);
        EXPECT_NE(text.find(orders + "\n"), std::string::npos) << text;
        EXPECT_NE(text.find("warnings:       " + std::to_string(e.warnings)), std::string::npos) << text;
    }
}

TEST(RealFilesInfo, QuirksSeenInSources) {
    const auto dir = test::sharedDataDir() / "bvh";
    // Boxing_Toes declares one frame fewer than it has: all rows load, with a warning.
    const io::BvhDocument boxing = io::readBvhFile(dir / "assimp_Boxing_Toes_100fps_frames_mismatch.bvh");
    ASSERT_EQ(boxing.warnings.size(), 1u);
    EXPECT_NE(boxing.warnings[0].find(":128: declares Frames: 3069 but has 3070 complete frame rows"),
              std::string::npos)
        << boxing.warnings[0];
    // CMU arms are ZXY, the rest ZYX; the Neuron file has position channels on every joint.
    const io::BvhDocument cmu = io::readBvhFile(dir / "cmu_cgspeed_131_01_startwalkstop.bvh");
    const int arm = cmu.skeleton.find("LeftShoulder");
    ASSERT_GE(arm, 0);
    EXPECT_EQ(cmu.skeleton.joint(arm).rotationOrder, core::RotationOrder::ZXY);
    EXPECT_EQ(cmu.skeleton.joint(cmu.skeleton.find("LeftHip")).rotationOrder, core::RotationOrder::ZYX);
    const io::BvhDocument neuron = io::readBvhFile(dir / "neuron_xyz_milad_125fps_blankline.bvh");
    for (const core::Joint& j : neuron.skeleton.joints()) EXPECT_EQ(j.channels.size(), j.isEndSite ? 0u : 6u);
}

}  // namespace
}  // namespace kinema
