#include "io/ResourcePaths.h"

#include <cstdlib>
#include <string>
#include <system_error>

#include "core/Platform.h"

// Set on this file only by io/CMakeLists.txt: the build tree, the source tree's resources/ and the
// installed data's path relative to the installed executable (from GNUInstallDirs).
#ifndef KINEMA_BUILD_DIR
#error "io/CMakeLists.txt defines KINEMA_BUILD_DIR, KINEMA_SOURCE_RESOURCE_DIR and KINEMA_INSTALLED_RESOURCE_DIR"
#endif

namespace kinema::io {
namespace {

bool isDirectory(const std::filesystem::path& p) {
    std::error_code ec;
    return !p.empty() && std::filesystem::is_directory(p, ec);
}

/// True when `path` is `dir` or lies below it (both made absolute, symbolic links resolved where they exist).
bool isWithin(const std::filesystem::path& path, const std::filesystem::path& dir) {
    std::error_code ec;
    const std::filesystem::path p = std::filesystem::weakly_canonical(path, ec);
    if (ec) return false;
    const std::filesystem::path d = std::filesystem::weakly_canonical(dir, ec);
    if (ec || d.empty()) return false;
    const std::filesystem::path rel = p.lexically_relative(d);
    return !rel.empty() && *rel.begin() != "..";
}

std::optional<std::filesystem::path> environmentDir() {
    if (const char* env = std::getenv("KINEMA_RESOURCE_DIR"); env && *env) return std::filesystem::path(env);
    return std::nullopt;
}

}  // namespace

std::string_view toString(ResourceOrigin origin) {
    switch (origin) {
    case ResourceOrigin::Environment: return "environment";
    case ResourceOrigin::Installed: return "installed";
    case ResourceOrigin::BuildTree: return "build tree";
    case ResourceOrigin::Missing: return "missing";
    }
    return "missing";
}

ResourceLocation findResources(const ResourceSearch& search) {
    if (search.environment && !search.environment->empty())
        return {*search.environment, ResourceOrigin::Environment};
    std::filesystem::path installed;
    if (!search.executable.empty()) {
        installed = (search.executable.parent_path() / search.installedRelative).lexically_normal();
        if (isDirectory(installed)) return {installed, ResourceOrigin::Installed};
    }
    if (search.executable.empty() || isWithin(search.executable, search.buildDir))
        return {search.sourceResources, ResourceOrigin::BuildTree};
    return {installed, ResourceOrigin::Missing};
}

ResourceLocation resourceLocation() {
    if (auto env = environmentDir()) return {*env, ResourceOrigin::Environment};
    // The executable and the folders beside it do not change while the program runs.
    static const ResourceLocation found = findResources({std::nullopt, core::platform::executablePath(),
                                                         KINEMA_INSTALLED_RESOURCE_DIR, KINEMA_BUILD_DIR,
                                                         KINEMA_SOURCE_RESOURCE_DIR});
    return found;
}

std::filesystem::path resourceDir() { return resourceLocation().dir; }

std::filesystem::path resourceSubdir(std::string_view name, const char* envVar) {
    if (const char* env = std::getenv(envVar); env && *env) return env;
    return resourceDir() / std::string(name);
}

std::filesystem::path userGuidePath() {
    const ResourceLocation where = resourceLocation();
    if (where.origin == ResourceOrigin::BuildTree) return where.dir.parent_path() / "README.md";
    return where.dir / "guide" / "README.md";
}

}  // namespace kinema::io
