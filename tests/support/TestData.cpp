#include "support/TestData.h"

#include <algorithm>
#include <stdexcept>

namespace kinema::test {

std::filesystem::path sharedDataDir() {
    std::filesystem::path dir = KINEMA_SHARED_DATA_DIR;
    if (!std::filesystem::is_directory(dir / "bvh"))
        throw std::runtime_error("the shared real data is missing: " + (dir / "bvh").string());
    return dir;
}

std::vector<std::filesystem::path> realBvhFiles() {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(sharedDataDir() / "bvh"))
        if (entry.path().extension() == ".bvh") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

std::vector<std::filesystem::path> realWalkingFiles() {
    std::vector<std::filesystem::path> files;
    for (const auto& name : {"cmu_cgspeed_131_01_startwalkstop.bvh", "cmu_cgspeed_walk_motionbuilder_names.bvh",
                             "xia_style_neutral_01_000.bvh", "pymo_AV_8Walk_Meredith_xyz.bvh"})
        files.push_back(sharedDataDir() / "bvh" / name);
    return files;
}

std::filesystem::path scratchDir(const std::string& testName) {
    std::filesystem::path dir = std::filesystem::path(KINEMA_TEST_OUTPUT_DIR) / testName;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

std::filesystem::path sharedOutputDir(const std::string& name) {
    std::filesystem::path dir = std::filesystem::path(KINEMA_TEST_OUTPUT_DIR) / name;
    std::filesystem::create_directories(dir);
    return dir;
}

std::filesystem::path sourceDir() { return KINEMA_SOURCE_DIR; }

}  // namespace kinema::test
