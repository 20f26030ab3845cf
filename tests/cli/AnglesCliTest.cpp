// kinema angles / analyze / norms.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/CliRun.h"
#include "support/SmallBvh.h"
#include "support/TestData.h"

using kinema::test::runKinema;

namespace {

std::string walk() {
    return (kinema::test::sharedDataDir() / "bvh" / "pymo_AV_8Walk_Meredith_xyz.bvh").string();
}

// A BVH with a trunk and arms but no legs.
std::string armsOnlyFile() {
    const auto path = kinema::test::scratchDir("AnglesCliArms") / "arms.bvh";
    std::ofstream(path) << kinema::test::kArmsOnlyBvh;
    return path.string();
}

}  // namespace

TEST(AnglesCli, CsvHeaderNamesEveryAngle) {
    const auto r = runKinema({"angles", walk()});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string header = r.out.substr(0, r.out.find('\n'));
    EXPECT_EQ(header.rfind("frame,time_s,hip_left_flexion,hip_left_abduction,hip_left_internal_rotation,", 0),
              0u)
        << header;
    for (const char* c : {"knee_left_flexion", "hip_right_abduction", "shoulder_left_internal_rotation",
                          "ankle_right_dorsiflexion", "ankle_left_inversion", "elbow_right_pronation"})
        EXPECT_NE(header.find(c), std::string::npos) << c;
    const auto lines = std::count(r.out.begin(), r.out.end(), '\n');
    EXPECT_GT(lines, 100);
}

TEST(AnglesCli, JointsFilterAndJson) {
    const auto r = runKinema({"angles", walk(), "--joints", "knee", "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["angles"].size(), 6u);
    EXPECT_TRUE(j["angles"].contains("knee_right_internal_rotation"));
    EXPECT_EQ(j["neutral"]["kind"], "motion");
    EXPECT_EQ(j["zero"], j["neutral"]["description"]);
    EXPECT_NE(j["zero"].get<std::string>().find("from the motion: knee axes from"), std::string::npos);
    EXPECT_EQ(j["roles"]["left_knee"], "LeftLeg");
    const auto bad = runKinema({"angles", walk(), "--joints", "wrist"});
    EXPECT_EQ(bad.code, 1);
    EXPECT_NE(bad.err.find("wrist"), std::string::npos);
}

TEST(AnglesCli, AnalyzeZhao2012ReproducesTable1) {
    const auto r = runKinema({"analyze", walk(), "--norms", "zhao2012", "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["norms"]["name"], "Zhao 2012 (source paper)");
    EXPECT_EQ(j["norms"]["published"]["rows"]["knee"]["sagittal"], nlohmann::json::array({10, -145}));
    const std::map<std::string, std::pair<double, double>> table = {
        {"hip flexion", {-40, 145}},          {"hip abduction", {-50, 50}},
        {"hip internal_rotation", {-30, 45}}, {"knee flexion", {-10, 145}},
        {"knee abduction", {0, 0}},           {"knee internal_rotation", {-20, 10}},
        {"ankle dorsiflexion", {-50, 30}},    {"ankle inversion", {-30, 35}},
        {"ankle internal_rotation", {0, 0}},  {"shoulder flexion", {-45, 180}},
        {"shoulder abduction", {-90, 90}},    {"shoulder internal_rotation", {-30, 80}},
        {"elbow flexion", {-10, 140}},        {"elbow abduction", {0, 0}},
        {"elbow pronation", {-90, 90}}};
    std::size_t seen = 0;
    for (const auto& row : j["rows"]) {
        const auto key = row["joint"].get<std::string>() + " " + row["dof"].get<std::string>();
        ASSERT_TRUE(table.count(key)) << key;
        EXPECT_EQ(row["normal_min"].get<double>(), table.at(key).first) << key;
        EXPECT_EQ(row["normal_max"].get<double>(), table.at(key).second) << key;
        const std::string sev = row["severity"];
        EXPECT_TRUE(sev == "within" || sev == "borderline" || sev == "outside");
        ++seen;
    }
    EXPECT_EQ(seen, 30u);
    const auto t = runKinema({"analyze", walk(), "--norms", "zhao2012"});
    ASSERT_EQ(t.code, 0);
    EXPECT_NE(t.out.find("Zhao 2012 (source paper)"), std::string::npos);
    EXPECT_NE(t.out.find("tolerance:  5.0 deg for (0, 0) entries"), std::string::npos);
    EXPECT_NE(t.out.find("zero:       from the motion: knee axes from"), std::string::npos);
    EXPECT_NE(t.out.find("knee      left   flexion"), std::string::npos) << t.out;
}

TEST(AnalyzeCli, ArmsOnlySkeletonAnalysesArmsAndNamesTheLegs) {
    const auto r = runKinema({"analyze", armsOnlyFile(), "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("left_hip"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("left_knee"), std::string::npos) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    bool shoulder = false, knee = false;
    for (const auto& row : j["rows"]) {
        shoulder |= row["joint"] == "shoulder";
        knee |= row["joint"] == "knee";
    }
    EXPECT_TRUE(shoulder);
    EXPECT_FALSE(knee);
}

TEST(AnalyzeCli, BadNormFileFailsWithPathAndField) {
    const auto dir = kinema::test::scratchDir("AnalyzeCliNorms");
    const auto path = (dir / "bad.json").string();
    std::ofstream(path)
        << R"({"name": "bad", "citation": "me", "limits": {"hip": {"flexion": {"min": 50, "max": 10}}}})";
    const auto r = runKinema({"analyze", walk(), "--norms", path});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(path + ":1:65: limits.hip.flexion: min 50"), std::string::npos) << r.err;
    std::ofstream(path) << R"({"name": "bad", "limits": {}})";
    const auto r2 = runKinema({"analyze", walk(), "--norms", path});
    EXPECT_EQ(r2.code, 1);
    EXPECT_NE(r2.err.find(path + ":1:1: citation: missing field"), std::string::npos) << r2.err;
}

// A number beyond a double's range used to read "internal error: [json.exception.out_of_range.406] ...".
TEST(AnalyzeCli, ANumberOutOfRangeInANormOrMappingFileIsAPositionedMessage) {
    const auto dir = kinema::test::scratchDir("AnalyzeCliOutOfRange");
    const auto norms = (dir / "norms.json").string();
    std::ofstream(norms) << "{\"name\": \"n\", \"citation\": \"c\",\n \"limits\": {\"hip\": {\"flexion\": {\"max\": 1e400}}}}";
    const auto r = runKinema({"analyze", walk(), "--norms", norms});
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "kinema analyze: " + norms + ":2:40: expected a number within \u00b11.8e308, found 1e400\n");
    const auto mapping = (dir / "mapping.json").string();
    std::ofstream(mapping) << "{\"roles\": {\"pelvis\": 1e400}}";
    const auto m = runKinema({"analyze", walk(), "--mapping", mapping});
    EXPECT_EQ(m.code, 1);
    EXPECT_EQ(m.err, "kinema analyze: " + mapping + ":1:22: expected a number within \u00b11.8e308, found 1e400\n");
}

TEST(AnalyzeCli, CsvAndFrameRange) {
    const auto r = runKinema({"analyze", walk(), "--format", "csv", "--from", "1", "--to", "2"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out.rfind("joint,side,dof,min,max,range,normal_min,normal_max,", 0), 0u);
    const auto j = nlohmann::json::parse(
        runKinema({"analyze", walk(), "--format", "json", "--from", "1", "--to", "2"}).out);
    EXPECT_EQ(j["frames"]["first"], 120);
    EXPECT_EQ(j["frames"]["last"], 240);
}

TEST(NormsCli, ListsTheBuiltInSets) {
    const auto r = runKinema({"norms", "--list"});
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* id : {"aaos", "merck", "va", "zhao2012"})
        EXPECT_NE(r.out.find(id), std::string::npos) << id;
    const auto show = runKinema({"norms", "--show", "va"});
    ASSERT_EQ(show.code, 0);
    EXPECT_TRUE(nlohmann::json::parse(show.out).contains("limits"));
}
