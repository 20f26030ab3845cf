// Every JSON reader (norm set, joint mapping, curve set, gait bands, gait events) reports a malformed file
// as "file:line:column: ..." at the offending value, as the BVH reader does, and no exception of the JSON
// library reaches a caller: a number out of range (1e400), a truncated file, a value of the wrong type.

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "core/Error.h"
#include "core/JointRoles.h"
#include "io/Bvh.h"
#include "io/CurveSetFile.h"
#include "io/GaitBandFile.h"
#include "io/GaitEventsFile.h"
#include "io/JointMappingFile.h"
#include "io/JsonText.h"
#include "io/NormSetFile.h"
#include "support/SmallBvh.h"

namespace kinema::io {
namespace {

/// One reader: its name, how it reads a text, a valid file and where to break it.
struct Reader {
    std::string name;
    std::function<void(const std::string& text)> read;
    std::string valid;
    std::string number;  ///< a number of `valid` to replace by 1e400
    std::string typed;   ///< a value of `valid` to replace by a string of the wrong type
    std::string field;   ///< the field that `typed` is
};

std::vector<Reader> readers() {
    static const core::Skeleton skeleton = readBvhText(test::kSmallBvh).skeleton;
    return {
        {"norm set", [](const std::string& t) { parseNormSetJson(t, "norms.json"); },
         "{\n  \"name\": \"n\",\n  \"citation\": \"c\",\n  \"limits\": {\n    \"knee\": {\"flexion\": {\"min\": -5, \"max\": 140}}\n  }\n}\n",
         "140", "-5", "limits.knee.flexion.min"},
        {"joint mapping",
         [](const std::string& t) {
             core::JointRoleMap roles;
             applyJointMappingJson(t, "map.json", skeleton, roles);
         },
         "{\n  \"roles\": {\n    \"pelvis\": \"Hips\",\n    \"left_knee\": \"LeftKnee\",\n    \"left_toe\": null\n  }\n}\n",
         "null", "\"LeftKnee\"", "roles.left_knee"},
        {"curve set", [](const std::string& t) { parseCurveSet(t, "walk.cset"); },
         "{\n  \"format\": \"kinema-cset\",\n  \"version\": 1,\n  \"timeBase\": \"gaitCyclePercent\",\n"
         "  \"cursors\": {\"left\": 0.0, \"right\": 50.0},\n  \"curves\": []\n}\n",
         "50.0", "0.0", "cursors.left"},
        {"gait bands", [](const std::string& t) { parseGaitBandSetJson(t, "bands.json"); },
         "{\n  \"format\": \"kinema-gait-bands\",\n  \"name\": \"lab\",\n  \"citation\": \"us\",\n"
         "  \"percent\": [0, 100],\n  \"bands\": [\n    {\"speed\": \"Slow\", \"speed_m_per_s\": 0.9,\n"
         "     \"curves\": {\"knee_flexion\": {\"mean\": [0, 40], \"sd\": [1, 2]}}}\n  ]\n}\n",
         "40", "0.9", "bands[0].speed_m_per_s"},
        {"gait events", [](const std::string& t) { parseGaitEventsJson(t, "walk.bvh.events.json"); },
         "{\n  \"format\": \"kinema-gait-events\",\n  \"version\": 1,\n  \"frame_count\": 100,\n"
         "  \"frame_time\": 0.01,\n  \"events\": [\n    {\"side\": \"left\", \"kind\": \"foot_off\", \"frame\": 3}\n  ]\n}\n",
         "0.01", "100", "frame_count"},
    };
}

/// The 1-based line and column of byte `at` of `text`.
std::pair<std::size_t, std::size_t> lineColumn(const std::string& text, std::size_t at) {
    const TextPosition p = textPositionOf(text, at);
    return {p.line, p.column};
}

/// The error `read` throws for `text`; fails the test when it throws anything but a kinema::Error.
std::string errorOf(const Reader& r, const std::string& text, std::pair<std::size_t, std::size_t>* where = nullptr) {
    try {
        r.read(text);
    } catch (const ParseError& e) {
        if (where) *where = {e.line(), e.column()};
        return e.what();
    } catch (const CurveSetFormatError& e) {
        if (where) *where = {e.line(), e.column()};
        return e.what();
    } catch (const Error& e) {
        ADD_FAILURE() << r.name << ": an error without a position: " << e.what();
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << r.name << ": not a kinema::Error: " << e.what();
        return e.what();
    }
    ADD_FAILURE() << r.name << ": no error for\n" << text;
    return {};
}

std::string replaced(std::string text, const std::string& what, const std::string& by) {
    return text.replace(text.find(what), what.size(), by);
}

TEST(JsonErrors, TheValidFilesAreRead) {
    for (const Reader& r : readers()) EXPECT_NO_THROW(r.read(r.valid)) << r.name;
}

TEST(JsonErrors, ANumberOutOfRangeNamesItsLineAndColumn) {
    for (const Reader& r : readers()) {
        const std::string text = replaced(r.valid, r.number, "1e400");
        std::pair<std::size_t, std::size_t> where;
        const std::string e = errorOf(r, text, &where);
        EXPECT_EQ(where, lineColumn(text, text.find("1e400"))) << r.name << ": " << e;
        EXPECT_NE(e.find("expected a number within \u00b11.8e308, found 1e400"), std::string::npos) << e;
        EXPECT_EQ(e.find("json.exception"), std::string::npos) << e;
        EXPECT_EQ(e.find("out_of_range"), std::string::npos) << e;
    }
}

// The position is just past the last character: where the file ends.
TEST(JsonErrors, ATruncatedFileNamesWhereItEnds) {
    for (const Reader& r : readers()) {
        const std::string text = r.valid.substr(0, r.valid.size() / 2);
        std::pair<std::size_t, std::size_t> where;
        const std::string e = errorOf(r, text, &where);
        EXPECT_EQ(where, lineColumn(text, text.size())) << r.name << ": " << e;
        EXPECT_NE(e.find("invalid JSON"), std::string::npos) << e;
        EXPECT_EQ(e.find("json.exception"), std::string::npos) << e;
    }
}

TEST(JsonErrors, AValueOfTheWrongTypeNamesItsLineColumnAndField) {
    for (const Reader& r : readers()) {
        const std::string text = replaced(r.valid, r.typed, "\"ten\"");
        std::pair<std::size_t, std::size_t> where;
        const std::string e = errorOf(r, text, &where);
        EXPECT_EQ(where, lineColumn(text, text.find("\"ten\""))) << r.name << ": " << e;
        EXPECT_NE(e.find(": " + r.field + ": "), std::string::npos) << r.name << ": " << e;
    }
}

TEST(JsonErrors, AMissingFieldPointsAtTheObjectThatLacksIt) {
    const std::string text = "{\n  \"name\": \"n\",\n  \"limits\": {}\n}\n";
    EXPECT_EQ(errorOf(readers().front(), text), "norms.json:1:1: citation: missing field");
}

TEST(JsonErrors, FieldsAreFoundByTheirPath) {
    const std::string text = "{\"a\": {\"b c\": [10, {\"d\": \"x\\\"}\"}, [1, 2]]}, \"e\": 5}";
    EXPECT_EQ(locateJsonField(text, "e").column, text.find('5') + 1);
    EXPECT_EQ(locateJsonField(text, "a.b c[1].d").column, text.find("\"x") + 1);
    EXPECT_EQ(locateJsonField(text, "a.b c[2][1]").column, text.find('2') + 1);
    EXPECT_EQ(locateJsonField(text, "a.b c[7]").column, text.find('[') + 1);  // no such element: its array
    EXPECT_EQ(locateJsonField(text, "a.nothing").column, text.find("{\"b") + 1);
    EXPECT_EQ(locateJsonField(text, "(top level)").column, 1u);
}

TEST(JsonErrors, TooDeepNestingNamesWhereItGoesTooDeep) {
    try {
        parseJsonText("[\n [\n  [\n   [1]]]]", "deep.json", 3);
        FAIL() << "no error";
    } catch (const ParseError& e) {
        EXPECT_EQ(e.line(), 4u);
        EXPECT_EQ(e.column(), 4u);
    }
}

}  // namespace
}  // namespace kinema::io
