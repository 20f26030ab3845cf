#pragma once
// The libraries the command line and the file formats are built with, and their versions, for Help ▸ About
// (ui/app/HelpReactions.h). The desktop program adds Qt and VTK, which io does not link.

#include <string>
#include <vector>

namespace kinema::io {

/// One library: its name and version ("OpenImageIO", "2.4.7"), and what Kinema uses it for.
struct LibraryVersion {
    std::string name;
    std::string version;
    std::string use;
};

/// GLM, nlohmann_json, fast_float (versions the build saw) and OpenImageIO (the version running).
std::vector<LibraryVersion> ioLibraryVersions();

}  // namespace kinema::io
