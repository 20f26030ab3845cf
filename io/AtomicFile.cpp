#include "io/AtomicFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "core/Error.h"
#include "core/Platform.h"

namespace kinema::io {
namespace {

std::string osError(const std::string& what, const std::filesystem::path& path) {
    return what + " " + path.string() + ": " + std::strerror(errno);
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
    const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    // Say what is wrong with the destination, not with the temporary file beside it.
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
        throw IoError("cannot write " + path.string() + ": the folder " + dir.string() +
                      (std::filesystem::exists(dir, ec) ? " is not a folder" : " does not exist"));
    if (path.filename().empty() || std::filesystem::is_directory(path, ec))
        throw IoError("cannot write " + path.string() + ": it is a folder; give a file name");
    std::random_device rd;
    const std::filesystem::path temp =
        dir / ("." + path.filename().string() + ".tmp" + std::to_string(rd() % 1000000u));
    core::platform::writeNewFileSynced(temp, content, path);
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        const std::string message = osError("cannot replace", path);
        std::error_code ignored;
        std::filesystem::remove(temp, ignored);
        throw IoError(message);
    }
}

std::string readWholeFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError("cannot open " + path.string() + ": " + std::strerror(errno));
    std::ostringstream out;
    out << in.rdbuf();
    if (in.bad()) throw IoError("cannot read " + path.string());
    return out.str();
}

}  // namespace kinema::io
