// Every JSON reader names the file, the line and the column of a syntax error (io/JsonText.h).
#include <gtest/gtest.h>

#include "core/Error.h"
#include "core/JointRoles.h"
#include "io/Bvh.h"
#include "io/JointMappingFile.h"
#include "io/JsonText.h"
#include "io/NormSetFile.h"
#include "support/SmallBvh.h"

namespace kinema::io {
namespace {

// The line and column of the ParseError `parse` throws.
template <class Parse>
std::pair<std::size_t, std::size_t> errorPosition(Parse parse, std::string* message = nullptr) {
    try {
        parse();
    } catch (const ParseError& e) {
        if (message) *message = e.what();
        return {e.line(), e.column()};
    }
    ADD_FAILURE() << "no ParseError";
    return {0, 0};
}

TEST(JsonText, ASyntaxErrorNamesItsLineAndColumn) {
    const std::string text = "{\n  \"a\": 1,\n  \"b\": tru\n}\n";
    std::string message;
    const auto [line, column] = errorPosition([&] { parseJsonText(text, "x.json"); }, &message);
    EXPECT_EQ(line, 3u);
    EXPECT_GE(column, 8u);
    EXPECT_EQ(message.rfind("x.json:3:", 0), 0u) << message;
    EXPECT_NE(message.find("invalid JSON"), std::string::npos) << message;
}

TEST(JsonText, TooDeepNestingIsRefused) {
    EXPECT_THROW(parseJsonText("[[[[1]]]]", "deep.json", 3), ParseError);
    EXPECT_NO_THROW(parseJsonText("[[[[1]]]]", "deep.json", 8));
}

// Joint mapping files used to report line 1 and the byte offset as the column.
TEST(JsonText, AJointMappingErrorNamesItsLine) {
    const core::Skeleton skeleton = readBvhText(test::kSmallBvh).skeleton;
    core::JointRoleMap roles;
    const std::string text = "{\n  \"roles\": {\n    \"left_hip\": \"Hips\",,\n  }\n}\n";
    const auto [line, column] =
        errorPosition([&] { applyJointMappingJson(text, "map.json", skeleton, roles); });
    EXPECT_EQ(line, 3u);
    EXPECT_GT(column, 1u);
}

TEST(JsonText, ANormSetErrorNamesItsLine) {
    const std::string text = "{\n\"name\": \"x\",\n\"citation\": \"y\"\n\"limits\": {}\n}\n";
    const auto [line, column] = errorPosition([&] { parseNormSetJson(text, "norms.json"); });
    EXPECT_EQ(line, 4u);  // the parser stops at the end of the token it did not expect there
    EXPECT_GE(column, 1u);
}

}  // namespace
}  // namespace kinema::io
