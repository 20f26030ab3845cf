// Where the built-in data is found (io/ResourcePaths.h): the environment first, then the installed tree
// beside the executable, then (only for a program in its build tree) the source tree's resources/.

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "io/NormSetFile.h"
#include "io/ResourcePaths.h"
#include "support/TestData.h"

namespace fs = std::filesystem;
using kinema::io::findResources;
using kinema::io::ResourceOrigin;
using kinema::io::ResourceSearch;

namespace {

/// A fake install and a fake build tree under one scratch folder: prefix/bin/kinema (with or without
/// prefix/share/kinema) and build/app/kinema beside src/resources.
struct Trees {
    fs::path root, prefix, build, sourceResources;
    explicit Trees(const std::string& name, bool installData) : root(kinema::test::scratchDir(name)) {
        prefix = root / "prefix";
        build = root / "build";
        sourceResources = root / "src" / "resources";
        fs::create_directories(prefix / "bin");
        fs::create_directories(build / "app");
        fs::create_directories(sourceResources / "norms");
        std::ofstream(prefix / "bin" / "kinema") << "";
        std::ofstream(build / "app" / "kinema") << "";
        if (installData) fs::create_directories(prefix / "share" / "kinema" / "norms");
    }
    ResourceSearch search(const fs::path& executable) const {
        return {std::nullopt, executable, "../share/kinema", build, sourceResources};
    }
};

}  // namespace

TEST(ResourcePaths, AnInstalledProgramReadsTheDataBesideIt) {
    const Trees t("ResourcePathsInstalled", true);
    const auto found = findResources(t.search(t.prefix / "bin" / "kinema"));
    EXPECT_EQ(found.origin, ResourceOrigin::Installed);
    EXPECT_EQ(found.dir, t.prefix / "share" / "kinema");
}

TEST(ResourcePaths, AMovedInstallFollowsTheExecutable) {
    const Trees t("ResourcePathsMoved", true);
    const fs::path moved = t.root / "elsewhere";
    fs::rename(t.prefix, moved);
    const auto found = findResources(t.search(moved / "bin" / "kinema"));
    EXPECT_EQ(found.origin, ResourceOrigin::Installed);
    EXPECT_EQ(found.dir, moved / "share" / "kinema");
}

TEST(ResourcePaths, TheBuildTreeReadsTheSourceTree) {
    const Trees t("ResourcePathsBuildTree", false);
    const auto found = findResources(t.search(t.build / "app" / "kinema"));
    EXPECT_EQ(found.origin, ResourceOrigin::BuildTree);
    EXPECT_EQ(found.dir, t.sourceResources);
}

TEST(ResourcePaths, AnInstallWithoutItsDataNeverFallsBackToTheSourceTree) {
    const Trees t("ResourcePathsMissing", false);
    const auto found = findResources(t.search(t.prefix / "bin" / "kinema"));
    EXPECT_EQ(found.origin, ResourceOrigin::Missing);
    EXPECT_EQ(found.dir, t.prefix / "share" / "kinema");
    EXPECT_EQ(kinema::io::toString(found.origin), "missing");
}

TEST(ResourcePaths, TheEnvironmentWinsOverEverything) {
    const Trees t("ResourcePathsEnvironment", true);
    ResourceSearch s = t.search(t.prefix / "bin" / "kinema");
    s.environment = t.root / "lab";
    const auto found = findResources(s);
    EXPECT_EQ(found.origin, ResourceOrigin::Environment);
    EXPECT_EQ(found.dir, t.root / "lab");
}

// The running test program lies in the build tree: it reads this source tree's resources/, and the
// variables (the folder, or one kind of data) still point the readers elsewhere.
TEST(ResourcePaths, TheRunningProgramAndTheVariables) {
    ::unsetenv("KINEMA_RESOURCE_DIR");
    EXPECT_EQ(kinema::io::resourceLocation().origin, ResourceOrigin::BuildTree);
    EXPECT_EQ(kinema::io::resourceDir(), kinema::test::sourceDir() / "resources");
    EXPECT_EQ(kinema::io::userGuidePath(), kinema::test::sourceDir() / "README.md");
    EXPECT_EQ(kinema::io::builtInNormDir(), kinema::test::sourceDir() / "resources" / "norms");

    const fs::path lab = kinema::test::scratchDir("ResourcePathsVariables");
    ::setenv("KINEMA_RESOURCE_DIR", lab.c_str(), 1);
    EXPECT_EQ(kinema::io::resourceLocation().origin, ResourceOrigin::Environment);
    EXPECT_EQ(kinema::io::builtInNormDir(), lab / "norms");
    EXPECT_EQ(kinema::io::userGuidePath(), lab / "guide" / "README.md");
    ::setenv("KINEMA_NORMS_DIR", (lab / "mine").c_str(), 1);
    EXPECT_EQ(kinema::io::builtInNormDir(), lab / "mine");
    ::unsetenv("KINEMA_NORMS_DIR");
    ::unsetenv("KINEMA_RESOURCE_DIR");
}
