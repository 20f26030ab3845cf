#pragma once
// Where Kinema's built-in data lives at run time: the norm sets (norms/), demo gaits (demos/), gait bands
// (gait/), compiled translations (translations/) and the user guide (guide/). The one place that decides
// it; every reader of built-in data asks here (docs/install.md, "Where Kinema finds its data").
//
// In order: $KINEMA_RESOURCE_DIR when set (tests, a lab's own copy); else <executable's folder>/../share/kinema
// when it exists (cmake --install, the Debian package: the install is relocatable); else, for a program
// run from its own build tree, the source tree's resources/. An installed copy never falls back to the
// source tree, so a relocated install that lost its data says so instead of reading a stale checkout.

#include <filesystem>
#include <optional>
#include <string_view>

namespace kinema::io {

/// Which rule found the resource folder.
enum class ResourceOrigin {
    Environment,  ///< $KINEMA_RESOURCE_DIR
    Installed,    ///< beside the executable: <bin>/../share/kinema
    BuildTree,    ///< the source tree's resources/ (the executable lies in the build tree)
    Missing,      ///< none exists: the folder is where an installed Kinema would have it
};

/// "environment", "installed", "build tree" or "missing".
std::string_view toString(ResourceOrigin origin);

/// The resource folder and the rule that found it.
struct ResourceLocation {
    std::filesystem::path dir;
    ResourceOrigin origin = ResourceOrigin::Missing;
};

/// What the search looks at, passed in so that tests can try every case without installing.
struct ResourceSearch {
    std::optional<std::filesystem::path> environment;  ///< $KINEMA_RESOURCE_DIR (unset or empty: none)
    std::filesystem::path executable;                  ///< the running program; empty when unknown
    std::filesystem::path installedRelative;          ///< from the executable's folder, e.g. ../share/kinema
    std::filesystem::path buildDir;                    ///< the build tree the program was built in
    std::filesystem::path sourceResources;             ///< that build's source tree's resources/
};

/// The search above on explicit inputs. An unknown executable (empty path) counts as in the build tree.
ResourceLocation findResources(const ResourceSearch& search);

/// The search for the running program: its own executable and the paths it was built with, looked at
/// once; $KINEMA_RESOURCE_DIR is read on every call (tests set it).
ResourceLocation resourceLocation();

/// resourceLocation().dir.
std::filesystem::path resourceDir();

/// One kind of built-in data: $`envVar` when set and not empty (KINEMA_NORMS_DIR, ...), else
/// resourceDir() / `name`.
std::filesystem::path resourceSubdir(std::string_view name, const char* envVar);

/// The user guide's front page, README.md with docs/ beside it: <resources>/guide/README.md, or the source
/// tree's own README.md for a program run from its build tree.
std::filesystem::path userGuidePath();

}  // namespace kinema::io
