// The layer rules of docs/architecture.md: app -> ui -> io -> core (ui may use core directly); core is C++17
// + GLM only; io uses no Qt or VTK; only core/Platform.cpp calls the operating system; only the hidapi
// transport includes hidapi. Inside ui/ the rooms: document <- scene, panels <- app, and only scene has VTK.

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

// Each layer includes nothing of the layers above it.
TEST(LayerRule, NoLayerIncludesALayerAboveIt) {
    struct Rule {
        const char* layer;
        std::vector<std::string> forbidden;
    };
    const std::vector<Rule> rules = {{"core", {"io/", "ui/", "app/"}},
                                     {"io", {"ui/", "app/", "Q", "qt", "vtk"}},
                                     {"ui", {"app/"}}};
    for (const Rule& r : rules) {
        const auto hits = forbiddenIncludes(kinema::test::sourceDir() / r.layer, r.forbidden);
        EXPECT_TRUE(hits.empty()) << r.layer << "/ includes a layer above it:\n" << ::testing::PrintToString(hits);
    }
}

// The rooms of ui/ (docs/architecture.md): the document knows no view; the scene and the panels know the
// document, not each other or the app (nor does the chart); VTK only in the scene. ui/CMakeLists.txt links them the same way.
TEST(LayerRule, UiRoomsIncludeOnlyTheRoomsBelowThem) {
    struct Rule {
        const char* room;
        std::vector<std::string> forbidden;
    };
    const std::vector<std::string> vtk = {"vtk", "QVTK"};
    auto with = [](std::vector<std::string> a, const std::vector<std::string>& b) {
        a.insert(a.end(), b.begin(), b.end());
        return a;
    };
    const std::vector<Rule> rules = {
        {"document", with({"ui/acquisition/", "ui/scene/", "ui/panels/", "ui/chart/", "ui/gait/", "ui/report/", "ui/app/"}, vtk)},
        {"scene", {"ui/acquisition/", "ui/panels/", "ui/chart/", "ui/gait/", "ui/report/", "ui/app/"}},
        {"panels", with({"ui/acquisition/", "ui/scene/", "ui/chart/", "ui/gait/", "ui/report/", "ui/app/"}, vtk)},
        {"chart", with({"ui/acquisition/", "ui/scene/", "ui/panels/", "ui/gait/", "ui/report/", "ui/app/"}, vtk)},
        {"gait", with({"ui/acquisition/", "ui/scene/", "ui/panels/", "ui/chart/", "ui/report/", "ui/app/"}, vtk)},
        // The suit's live view and recording: only the document (the 3D view shows its live content).
        {"acquisition", with({"ui/scene/", "ui/panels/", "ui/chart/", "ui/gait/", "ui/report/", "ui/app/"}, vtk)},
        // The report draws what the other views draw (the chart, the cycle page, the table, the 3D figure).
        {"report", with({"ui/app/"}, vtk)},
        {"app", vtk}};
    std::size_t rooms = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kinema::test::sourceDir() / "ui"))
        if (entry.is_directory()) ++rooms;
    EXPECT_EQ(rooms, rules.size()) << "a new room in ui/ needs its rule here and in docs/architecture.md";
    for (const Rule& r : rules) {
        const auto dir = kinema::test::sourceDir() / "ui" / r.room;
        ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
        const auto hits = forbiddenIncludes(dir, r.forbidden);
        EXPECT_TRUE(hits.empty()) << "ui/" << r.room << " includes a room it must not:\n" << ::testing::PrintToString(hits);
    }
    EXPECT_FALSE(forbiddenIncludes(kinema::test::sourceDir() / "ui" / "scene", vtk).empty())
        << "ui/scene is expected to hold the VTK code";
    EXPECT_TRUE(forbiddenIncludes(kinema::test::sourceDir() / "app", vtk).empty()) << "app/ includes VTK";
}

// Operating-system headers appear in one file only, so that the rest is portable C++17.
TEST(LayerRule, OnlyPlatformCppCallsTheOperatingSystem) {
    const std::vector<std::string> os = {"sys/", "unistd.h", "fcntl.h", "windows.h", "dlfcn.h", "pthread.h"};
    std::vector<std::string> hits;
    for (const char* layer : {"core", "io", "ui", "app"})
        for (const std::string& h : forbiddenIncludes(kinema::test::sourceDir() / layer, os))
            if (h.rfind("Platform.cpp:", 0) != 0) hits.push_back(std::string(layer) + "/" + h);
    EXPECT_TRUE(hits.empty()) << "operating-system calls belong in core/Platform.cpp:\n" << ::testing::PrintToString(hits);
    EXPECT_FALSE(forbiddenIncludes(kinema::test::sourceDir() / "core", os).empty())
        << "core/Platform.cpp is expected to hold them";
}

TEST(LayerRule, CheckerFindsAForbiddenInclude) {
    // The rule must be able to fail: a file with a Qt include is caught.
    const auto dir = kinema::test::scratchDir("LayerRule");
    std::ofstream(dir / "Bad.h") << "#pragma once\n#include <QString>\n#include \"vtkActor.h\"\n";
    EXPECT_EQ(forbiddenIncludes(dir, kCoreForbidden).size(), 2u);
}

// hidapi.h in io/SuitHid.cpp and nowhere else, tests and benchmarks included (tests/hid/ drives the real
// library through io/SuitTransport.h).
TEST(LayerRule, OnlyTheHidapiTransportIncludesHidapi) {
    const std::vector<std::string> hid = {"hidapi"};
    std::vector<std::string> elsewhere;
    bool transport = false;
    for (const std::string dir : {"core", "io", "ui", "app", "tests", "bench"}) {
        if (!std::filesystem::exists(kinema::test::sourceDir() / dir)) continue;
        for (const std::string& h : forbiddenIncludes(kinema::test::sourceDir() / dir, hid)) {
            if (dir == "io" && h.rfind("SuitHid.cpp:", 0) == 0) transport = true;
            else elsewhere.push_back(dir + "/" + h);
        }
    }
    EXPECT_TRUE(elsewhere.empty()) << "only io/SuitHid.cpp may include hidapi:\n" << ::testing::PrintToString(elsewhere);
    EXPECT_TRUE(transport) << "io/SuitHid.cpp is expected to include hidapi.h";
}

}  // namespace
