#pragma once
// Paths to the shared real captures and a scratch folder for test output.

#include <filesystem>
#include <string>
#include <vector>

namespace kinema::test {

/// ../shared/data (holds bvh/ and reference/). Fails the calling test when it is missing.
std::filesystem::path sharedDataDir();
/// Every *.bvh in ../shared/data/bvh, sorted by name.
std::vector<std::filesystem::path> realBvhFiles();
/// The walking captures among them (those whose clinical curves must look like walking).
std::vector<std::filesystem::path> realWalkingFiles();
/// A fresh folder under the build tree for files one test writes (emptied first: the name must be the
/// test's own, as ctest runs tests in parallel processes).
std::filesystem::path scratchDir(const std::string& testName);
/// A folder under the build tree that several tests write into at once (created, never emptied), e.g.
/// screenshots kept for people to look at.
std::filesystem::path sharedOutputDir(const std::string& name);
/// The repository root (for resources/).
std::filesystem::path sourceDir();

}  // namespace kinema::test
