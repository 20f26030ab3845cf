// The layer rule of docs/architecture.md: core/ is C++17 + GLM only.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "support/TestData.h"

namespace {

std::vector<std::string> forbiddenIncludes(const std::filesystem::path& dir, const std::regex& forbidden) {
    std::vector<std::string> hits;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        const auto ext = entry.path().extension();
        if (ext != ".h" && ext != ".cpp" && ext != ".hpp") continue;
        std::ifstream in(entry.path());
        std::string line;
        int n = 0;
        while (std::getline(in, line)) {
            ++n;
            if (std::regex_search(line, forbidden))
                hits.push_back(entry.path().filename().string() + ":" + std::to_string(n) + ": " + line);
        }
    }
    return hits;
}

const std::regex kCoreForbidden(R"(#\s*include\s*[<"](Q[A-Za-z]|qt|vtk|hidapi|nlohmann|OpenImageIO|CLI/))");

TEST(LayerRule, CoreIncludesNoQtVtkHidapiOrJson) {
    const auto hits = forbiddenIncludes(kinema::test::sourceDir() / "core", kCoreForbidden);
    EXPECT_TRUE(hits.empty()) << "core/ must stay C++17 + GLM only; found:\n" << ::testing::PrintToString(hits);
}

TEST(LayerRule, CheckerFindsAForbiddenInclude) {
    // The rule must be able to fail: a file with a Qt include is caught.
    const auto dir = kinema::test::scratchDir("LayerRule");
    std::ofstream(dir / "Bad.h") << "#pragma once\n#include <QString>\n#include \"vtkActor.h\"\n";
    EXPECT_EQ(forbiddenIncludes(dir, kCoreForbidden).size(), 2u);
}

TEST(LayerRule, OnlyTheHidapiTransportIncludesHidapi) {
    const std::regex hid(R"(#\s*include\s*[<"]hidapi)");
    std::size_t n = 0;
    for (const char* layer : {"core", "io", "ui", "app"})
        if (std::filesystem::exists(kinema::test::sourceDir() / layer))
            n += forbiddenIncludes(kinema::test::sourceDir() / layer, hid).size();
    EXPECT_LE(n, 1u);
}

}  // namespace
