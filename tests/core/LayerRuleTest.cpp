// The layer rule of docs/architecture.md: core/ is C++17 + GLM only.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/TestData.h"

namespace {

// True when `line` is an #include whose target starts with one of `prefixes`.
bool includesOneOf(const std::string& line, const std::vector<std::string>& prefixes) {
    const auto hash = line.find_first_not_of(" \t");
    if (hash == std::string::npos || line[hash] != '#') return false;
    const auto word = line.find_first_not_of(" \t", hash + 1);
    if (word == std::string::npos || line.compare(word, 7, "include") != 0) return false;
    const auto open = line.find_first_of("<\"", word + 7);
    if (open == std::string::npos) return false;
    for (const std::string& p : prefixes)
        if (line.compare(open + 1, p.size(), p) == 0) return true;
    return false;
}

std::vector<std::string> forbiddenIncludes(const std::filesystem::path& dir, const std::vector<std::string>& forbidden) {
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
            if (includesOneOf(line, forbidden))
                hits.push_back(entry.path().filename().string() + ":" + std::to_string(n) + ": " + line);
        }
    }
    return hits;
}

const std::vector<std::string> kCoreForbidden = {"Q", "qt", "vtk", "hidapi", "nlohmann", "OpenImageIO", "CLI/"};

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
    const std::vector<std::string> hid = {"hidapi"};
    std::size_t n = 0;
    for (const char* layer : {"core", "io", "ui", "app"})
        if (std::filesystem::exists(kinema::test::sourceDir() / layer))
            n += forbiddenIncludes(kinema::test::sourceDir() / layer, hid).size();
    EXPECT_LE(n, 1u);
}

}  // namespace
