// kinema gait: events, cycles, parameters and scores from the command line (app/cli/CmdGait.cpp), the
// events saved beside the capture, the comparison of two sessions, and clips without walking.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/CliRun.h"
#include "support/TestData.h"

using kinema::test::runKinema;

namespace {

// A demo gait baked to a BVH file in `dir` (cycles of 1.1 s at 100 fps).
std::string bakedDemo(const std::filesystem::path& dir, const std::string& name, int cycles = 6) {
    const std::string path = (dir / (name + ".bvh")).string();
    const auto run = runKinema({"demo", name, "-o", path, "--cycles", std::to_string(cycles), "--fps", "100"});
    EXPECT_EQ(run.code, 0) << run.err;
    return path;
}

nlohmann::json gaitJson(const std::vector<std::string>& args) {
    std::vector<std::string> all{"gait"};
    all.insert(all.end(), args.begin(), args.end());
    all.push_back("--format");
    all.push_back("json");
    const auto run = runKinema(all);
    EXPECT_EQ(run.code, 0) << run.err;
    return nlohmann::json::parse(run.out);
}

}  // namespace

TEST(GaitCli, HelpNamesTheOptions) {
    const auto run = runKinema({"gait", "--help"});
    EXPECT_EQ(run.code, 0);
    for (const char* option : {"--band", "--speed", "--compare", "--events", "--save-events", "--format"})
        EXPECT_NE(run.out.find(option), std::string::npos) << option;
}

TEST(GaitCli, ADemoWalkHasCyclesOnBothSidesParametersAndScores) {
    const auto dir = kinema::test::scratchDir("GaitCliDemo");
    const nlohmann::json j = gaitJson({bakedDemo(dir, "normal")});
    EXPECT_EQ(j["locomotion"], "walking");
    int left = 0, right = 0;
    for (const auto& c : j["cycles"]) (c["side"] == "left" ? left : right)++;
    EXPECT_GE(left, 4);
    EXPECT_GE(right, 4);
    bool cadence = false;
    for (const auto& p : j["parameters"])
        if (p["id"] == "cadence") {
            cadence = true;
            // 1.1 s per cycle: two steps per cycle.
            EXPECT_NEAR(p["both"].get<double>(), 2.0 * 60.0 / 1.1, 2.0);
        }
    EXPECT_TRUE(cadence);
    ASSERT_TRUE(j.contains("scores"));
    EXPECT_GT(j["scores"]["gps"].get<double>(), 0.0);
    EXPECT_EQ(j["scores"]["points"], 51);
    EXPECT_EQ(j["kinematics"]["knee_flexion_left"]["mean"].size(), 101u);
    EXPECT_TRUE(j["band"]["id"].get<std::string>().rfind("schwartz2008", 0) == 0) << j["band"];
}

TEST(GaitCli, SavedEventsAreUsedNextTimeAndTheBvhIsUntouched) {
    const auto dir = kinema::test::scratchDir("GaitCliEvents");
    const std::string file = bakedDemo(dir, "normal", 4);
    const auto before = std::filesystem::last_write_time(file);
    const auto size = std::filesystem::file_size(file);
    const auto saved = runKinema({"gait", file, "--save-events"});
    ASSERT_EQ(saved.code, 0) << saved.err;
    ASSERT_TRUE(std::filesystem::exists(file + ".events.json"));
    EXPECT_EQ(std::filesystem::file_size(file), size);
    EXPECT_EQ(std::filesystem::last_write_time(file), before);
    const nlohmann::json j = gaitJson({file});
    EXPECT_NE(j["events_source"].get<std::string>().find("events.json"), std::string::npos) << j["events_source"];
    const nlohmann::json detected = gaitJson({file, "--detect"});
    EXPECT_EQ(detected["events"].size(), j["events"].size());
    EXPECT_EQ(detected["events_source"].get<std::string>().rfind("detected", 0), 0u);
}

TEST(GaitCli, TheComparisonFlagsChangesBeyondTheMcid) {
    const auto dir = kinema::test::scratchDir("GaitCliCompare");
    const nlohmann::json j = gaitJson({bakedDemo(dir, "normal"), "--compare", bakedDemo(dir, "crouch")});
    ASSERT_TRUE(j.contains("comparison"));
    bool gps = false;
    for (const auto& r : j["comparison"]["scores"])
        if (r["id"] == "gps") {
            gps = true;
            EXPECT_GT(r["difference"].get<double>(), 1.6);  // crouch is far from a normal walk
            EXPECT_TRUE(r["beyond_mcid"].get<bool>());
        }
    EXPECT_TRUE(gps);
    const auto table = runKinema({"gait", (dir / "normal.bvh").string(), "--compare", (dir / "crouch.bvh").string()});
    EXPECT_NE(table.out.find("comparison: before"), std::string::npos);
    EXPECT_NE(table.out.find(" *"), std::string::npos);
}

TEST(GaitCli, AClipWithoutWalkingSaysWhyAndKeepsTheRest) {
    const std::string jacks = (kinema::test::sharedDataDir() / "bvh" / "cmu_mixed_rotorder_jumping_jacks.bvh").string();
    const auto run = runKinema({"gait", jacks});
    EXPECT_EQ(run.code, 0) << run.err;
    EXPECT_NE(run.out.find("note:"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("0 cycles"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("scaling:"), std::string::npos) << run.out;
}

TEST(GaitCli, AnUnknownSpeedIsAnErrorListingTheBands) {
    const auto dir = kinema::test::scratchDir("GaitCliSpeed");
    const auto run = runKinema({"gait", bakedDemo(dir, "normal", 2), "--speed", "Sprint"});
    EXPECT_EQ(run.code, 1);
    EXPECT_NE(run.err.find("Free"), std::string::npos) << run.err;
}
