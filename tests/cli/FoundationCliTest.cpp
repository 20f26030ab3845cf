// The foundation commands as a user runs them: info, positions, convert, exit codes and --help.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/Cli.h"
#include "app/cli/FrameSelection.h"
#include "core/Error.h"
#include "core/Translate.h"
#include "io/Bvh.h"
#include "support/CliRun.h"
#include "support/TestData.h"

namespace {

using kinema::test::CliRun;
CliRun run(const std::vector<std::string>& args) { return kinema::test::runKinema(args); }

std::string realFile(const std::string& name) { return (kinema::test::sharedDataDir() / "bvh" / name).string(); }

TEST(FoundationCli, EveryCommandHasHelp) {
    for (const char* cmd : {"info", "positions", "convert", "demo"}) {
        const CliRun r = run({cmd, "--help"});
        EXPECT_EQ(r.code, 0) << cmd;
        EXPECT_NE(r.out.find("Usage:"), std::string::npos) << cmd << ": " << r.out;
    }
    const CliRun top = run({"--help"});
    EXPECT_EQ(top.code, 0);
    EXPECT_NE(top.out.find("positions"), std::string::npos);
}

TEST(FoundationCli, UsageErrorsExitWithTwo) {
    EXPECT_EQ(run({}).code, 2);
    EXPECT_EQ(run({"nonsense"}).code, 2);
    EXPECT_EQ(run({"info"}).code, 2);
    const CliRun r = run({"positions", realFile("cmu_mixed_rotorder_jumping_jacks.bvh"), "--format", "xml"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--format"), std::string::npos) << r.err;
}

TEST(FoundationCli, BadInputExitsWithOneAndNamesTheProblem) {
    const CliRun missing = run({"info", "/nonexistent/walk.bvh"});
    EXPECT_EQ(missing.code, 1);
    EXPECT_NE(missing.err.find("/nonexistent/walk.bvh"), std::string::npos) << missing.err;

    const auto dir = kinema::test::scratchDir("FoundationCliBad");
    const auto bad = (dir / "walk.bvh").string();
    std::ofstream(bad) << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n}\n"
                          "MOTION\nFrames: 1\nFrame Time: 0.01\n0.0 0.0-7.5 1\n";
    const CliRun r = run({"info", bad});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(bad + ":10:5: expected a number for channel Xrotation of joint Hips"), std::string::npos)
        << r.err;
}

TEST(FoundationCli, InfoReportsJointsFramesAndOrders) {
    const CliRun r = run({"info", realFile("assimp_Boxing_Toes_100fps_frames_mismatch.bvh")});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("3070 present, 3069 declared"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("ZXY x21"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("nearest common rate 100 fps"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("warnings:       1"), std::string::npos) << r.out;
}

TEST(FoundationCli, PositionsJsonHasTheReferenceShape) {
    const std::string file = realFile("cmu_mixed_rotorder_jumping_jacks.bvh");
    const CliRun r = run({"positions", file, "--frames", "0,10,-1", "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j.contains("frames"));
    EXPECT_EQ(j["frames"].size(), 3u);
    EXPECT_TRUE(j["frames"].contains("124")) << "-1 is the last row";
    const auto& hips = j["frames"]["0"]["Hips"];
    ASSERT_EQ(hips.size(), 3u);
    // Row 0 root position is the first three channel values of the file.
    EXPECT_DOUBLE_EQ(hips[0].get<double>(), -1.9935);
    EXPECT_DOUBLE_EQ(hips[1].get<double>(), 17.6817);
    EXPECT_FALSE(j["end_sites"].empty());
    EXPECT_TRUE(j["frames"]["0"].contains(j["end_sites"][0].get<std::string>()));
}

TEST(FoundationCli, PositionsCsvHasHeaderAndOneRowPerFrameAndJoint) {
    const std::string file = realFile("cmu_mixed_rotorder_jumping_jacks.bvh");
    const CliRun r = run({"positions", file, "--frames", "2:4"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto doc = kinema::io::readBvhFile(file);
    std::istringstream in(r.out);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "frame,joint,x,y,z");
    int rows = 0;
    while (std::getline(in, line)) ++rows;
    EXPECT_EQ(rows, 2 * doc.skeleton.jointCount());
}

TEST(FoundationCli, ConvertRoundTripsExactly) {
    const std::string file = realFile("fair_dab_xyz_mixed_thumbs.bvh");
    const auto out = (kinema::test::scratchDir("FoundationCliConvert") / "dab.bvh").string();
    const CliRun r = run({"convert", file, "-o", out});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto a = kinema::io::readBvhFile(file);
    const auto b = kinema::io::readBvhFile(out);
    EXPECT_EQ(a.skeleton, b.skeleton);
    EXPECT_EQ(a.motion, b.motion);
}

TEST(FrameSelection, ListsRangesAndNegativeRows) {
    using kinema::cli::parseFrameSelection;
    EXPECT_EQ(parseFrameSelection("0,10,-1", 20), (std::vector<std::size_t>{0, 10, 19}));
    EXPECT_EQ(parseFrameSelection("3:6", 20), (std::vector<std::size_t>{3, 4, 5}));
    EXPECT_EQ(parseFrameSelection("18:", 20), (std::vector<std::size_t>{18, 19}));
    EXPECT_EQ(parseFrameSelection("", 3).size(), 3u);
    EXPECT_THROW(parseFrameSelection("20", 20), kinema::Error);
    EXPECT_THROW(parseFrameSelection("-21", 20), kinema::Error);
    EXPECT_THROW(parseFrameSelection("1,x", 20), kinema::Error);
}

}  // namespace

namespace {

// Regression: rounding noise (-1e-15) in zero angles printed as "-0.0" in the table of the demo.
TEST(FoundationCli, AnalyzeTablePrintsNoNegativeZero) {
    const auto out = (kinema::test::scratchDir("FoundationCliNegativeZero") / "normal.bvh").string();
    ASSERT_EQ(run({"demo", "normal", "-o", out}).code, 0);
    const CliRun r = run({"analyze", out, "--norms", "aaos"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find(" 0.0 "), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("-0.0 "), std::string::npos) << r.out;
}

}  // namespace

namespace {

TEST(FoundationCli, AnglesOffersTheIsbShoulderSequence) {
    const CliRun r = run({"angles", realFile("cmu_cgspeed_131_01_startwalkstop.bvh"), "--joints", "shoulder",
                          "--shoulder-isb"});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string header = r.out.substr(0, r.out.find('\n'));
    for (const char* column : {"shoulder_left_plane_of_elevation", "shoulder_right_elevation",
                               "shoulder_right_isb_axial_rotation", "shoulder_left_flexion"})
        EXPECT_NE(header.find(column), std::string::npos) << column << " in " << header;
    EXPECT_NE(r.err.find("--shoulder-isb"), std::string::npos) << "the lock warning points at the option";
}

}  // namespace

// The version comes from project() in CMakeLists.txt, the one place it is written.
TEST(FoundationCli, VersionIsTheProjectVersion) {
    std::ifstream cmake(std::string(KINEMA_SOURCE_DIR) + "/CMakeLists.txt");
    std::string line, version;
    while (std::getline(cmake, line))
        if (const auto at = line.find("project(Kinema VERSION "); at != std::string::npos) {
            const auto start = at + std::string("project(Kinema VERSION ").size();
            version = line.substr(start, line.find(' ', start) - start);
        }
    ASSERT_FALSE(version.empty());
    const auto r = kinema::test::runKinema({"--version"});
    EXPECT_EQ(r.code, 0);
    // Then where the built-in data comes from: a test program in the build tree reads the source tree's.
    EXPECT_EQ(r.out, "kinema " + version + "\nResources: " + std::string(KINEMA_SOURCE_DIR) +
                         "/resources (build tree)\n");
}

namespace {

/// A translation that marks what it was asked: "[context|text]".
std::string marked(const char* context, const char* text, const char*, int) {
    return std::string("[") + context + "|" + text + "]";
}

/// Uninstalls the hook when the test ends, even on a failure, so that the other tests stay English.
struct HookGuard {
    explicit HookGuard(kinema::core::TranslateHook hook) { kinema::core::setTranslateHook(hook); }
    ~HookGuard() { kinema::core::setTranslateHook(nullptr); }
    HookGuard(const HookGuard&) = delete;
    HookGuard& operator=(const HookGuard&) = delete;
};

// The text table's value, a progress-like "wrote" line and an error that were English in every language: they
// are looked up (app/cli/Translate.h), the numbers filled into the looked-up pattern after it.
TEST(FoundationCli, LabelsValuesAndErrorsGoThroughTheTranslation) {
    const std::string file = realFile("assimp_Boxing_Toes_100fps_frames_mismatch.bvh");
    const HookGuard guard(&marked);
    const CliRun info = run({"info", file});
    ASSERT_EQ(info.code, 0) << info.err;
    EXPECT_NE(info.out.find("[kinema::cli|frame time:]"), std::string::npos) << info.out;
    EXPECT_NE(info.out.find("[kinema::cli|0.01 s (100 fps exact, nearest common rate 100 fps)]"),
              std::string::npos)
        << info.out;

    const auto out = (kinema::test::scratchDir("FoundationCliTranslated") / "boxing.bvh").string();
    const CliRun convert = run({"convert", file, "-o", out});
    ASSERT_EQ(convert.code, 0) << convert.err;
    EXPECT_EQ(convert.out, "[kinema::cli|wrote " + out + ": 21 joints, 3070 frames]\n");

    const CliRun positions = run({"positions", file, "--frames", "5000"});
    EXPECT_EQ(positions.code, 1);
    EXPECT_NE(positions.err.find("[kinema::cli|--frames: row 5000 is outside the 3070 frames of the file]"),
              std::string::npos)
        << positions.err;
}

}  // namespace
