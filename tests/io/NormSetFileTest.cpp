#include <gtest/gtest.h>

#include <fstream>

#include "core/Error.h"
#include "io/NormSetFile.h"
#include "support/TestData.h"

using namespace kinema;
using core::ClinicalJoint;

namespace {

std::string errorOf(const std::string& text, const std::string& path = "mine.json") {
    try {
        io::parseNormSetJson(text, path);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST(NormSetFile, BuiltInSetsLoadWithCitations) {
    const auto sets = io::builtInNormSets();
    std::vector<std::string> ids;
    for (const auto& s : sets) {
        ids.push_back(s.id);
        EXPECT_FALSE(s.citation.empty()) << s.id;
    }
    for (const char* id : {"aaos", "merck", "va", "zhao2012"})
        EXPECT_NE(std::find(ids.begin(), ids.end(), id), ids.end()) << id;
}

TEST(NormSetFile, Zhao2012IsTheTableAsPublished) {
    const core::NormSet z = io::loadNormSet("zhao2012");
    EXPECT_EQ(z.name, "Zhao 2012 (source paper)");
    EXPECT_EQ(io::loadNormSet("Zhao 2012 (source paper)").id, "zhao2012");
    // (joint, slot) -> (min, max) in Kinema's signs, from the paper's Table 1.
    const std::vector<std::tuple<ClinicalJoint, int, double, double>> expected = {
        {ClinicalJoint::Hip, 0, -40, 145},     {ClinicalJoint::Hip, 1, -50, 50},
        {ClinicalJoint::Hip, 2, -30, 45},      {ClinicalJoint::Knee, 0, -10, 145},
        {ClinicalJoint::Knee, 1, 0, 0},        {ClinicalJoint::Knee, 2, -20, 10},
        {ClinicalJoint::Ankle, 0, -50, 30},    {ClinicalJoint::Ankle, 1, -30, 35},
        {ClinicalJoint::Ankle, 2, 0, 0},       {ClinicalJoint::Shoulder, 0, -45, 180},
        {ClinicalJoint::Shoulder, 1, -90, 90}, {ClinicalJoint::Shoulder, 2, -30, 80},
        {ClinicalJoint::Elbow, 0, -10, 140},   {ClinicalJoint::Elbow, 1, 0, 0},
        {ClinicalJoint::Elbow, 2, -90, 90}};
    for (const auto& [j, k, mn, mx] : expected) {
        EXPECT_DOUBLE_EQ(*z.limit(j, k).minDeg, mn) << core::toString(j) << k;
        EXPECT_DOUBLE_EQ(*z.limit(j, k).maxDeg, mx) << core::toString(j) << k;
    }
    ASSERT_EQ(z.published.size(), 15u);
    for (const auto& p : z.published)
        if (p.joint == "knee" && p.column == "sagittal") {
            ASSERT_EQ(p.values.size(), 2u);
            EXPECT_EQ(*p.values[0], 10);
            EXPECT_EQ(*p.values[1], -145);
        }
}

TEST(NormSetFile, MissingValuesAreAbsentNotZero) {
    const core::NormSet m = io::loadNormSet("merck");
    EXPECT_FALSE(m.limit(ClinicalJoint::Knee, 0).minDeg);
    EXPECT_DOUBLE_EQ(*m.limit(ClinicalJoint::Knee, 0).maxDeg, 130);
    EXPECT_TRUE(m.limit(ClinicalJoint::Shoulder, 1).empty());
    EXPECT_TRUE(io::loadNormSet("va").limit(ClinicalJoint::Ankle, 1).empty());
}

TEST(NormSetFile, BadFilesNameThePathAndTheField) {
    const std::string ok =
        R"({"name": "n", "citation": "c", "limits": {"knee": {"flexion": {"min": -5, "max": 140}}}})";
    EXPECT_EQ(io::parseNormSetJson(ok, "x.json").id, "x");
    std::string e = errorOf(R"({"name": "n", "limits": {}})");
    EXPECT_NE(e.find("mine.json"), std::string::npos) << e;
    EXPECT_NE(e.find("citation"), std::string::npos) << e;
    e = errorOf(
        R"({"name": "n", "citation": "c", "limits": {"knee": {"flexion": {"min": 150, "max": 140}}}})");
    EXPECT_NE(e.find("mine.json:1:63: limits.knee.flexion: min 150"), std::string::npos) << e;
    e = errorOf(R"({"name": "n", "citation": "c", "limits": {"knee": {"flexion": {}}}})");
    EXPECT_NE(e.find("limits.knee.flexion"), std::string::npos) << e;
    e = errorOf(R"({"name": "n", "citation": "c", "limits": {"knee": {"dorsiflexion": {"max": 3}}}})");
    EXPECT_NE(e.find("limits.knee.dorsiflexion: unknown DOF"), std::string::npos) << e;
    e = errorOf(R"({"name": "n", "citation": "c", "limits": {"wrist": {}}})");
    EXPECT_NE(e.find("limits.wrist"), std::string::npos) << e;
    e = errorOf("{\"name\": \n 3,");
    EXPECT_NE(e.find("mine.json:2:"), std::string::npos) << e;
}

TEST(NormSetFile, UsersOwnFileLoadsByPathAndRoundTrips) {
    const auto dir = test::scratchDir("NormSetFile");
    const core::NormSet z = io::loadNormSet("aaos");
    const auto path = dir / "copy.json";
    std::ofstream(path) << io::normSetToJson(z);
    const core::NormSet back = io::loadNormSet(path.string());
    for (ClinicalJoint j : core::kAllClinicalJoints)
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(back.limit(j, k).minDeg, z.limit(j, k).minDeg);
            EXPECT_EQ(back.limit(j, k).maxDeg, z.limit(j, k).maxDeg);
        }
    try {
        io::loadNormSet("nosuchset");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("zhao2012"), std::string::npos) << e.what();
    }
}
