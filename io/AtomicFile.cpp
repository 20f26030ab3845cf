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
#include "core/Translate.h"

namespace kinema::io {

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
    const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    // Say what is wrong with the destination, not with the temporary file beside it.
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
        throw IoError(std::filesystem::exists(dir, ec)
                          ? core::format(core::translate("kinema::io::AtomicFile",
                                                         "cannot write %1: the folder %2 is not a folder"),
                                         {path.string(), dir.string()})
                          : core::format(core::translate("kinema::io::AtomicFile",
                                                         "cannot write %1: the folder %2 does not exist"),
                                         {path.string(), dir.string()}));
    if (path.filename().empty() || std::filesystem::is_directory(path, ec))
        throw IoError(core::format(
            core::translate("kinema::io::AtomicFile", "cannot write %1: it is a folder; give a file name"),
            {path.string()}));
    std::random_device rd;
    const std::filesystem::path temp =
        dir / ("." + path.filename().string() + ".tmp" + std::to_string(rd() % 1000000u));
    core::platform::writeNewFileSynced(temp, content, path);
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        // errno before anything else runs: the look-up of the message may change it.
        const std::string why = std::strerror(errno);
        const std::string message = core::format(
            core::translate("kinema::io::AtomicFile", "cannot replace %1: %2"), {path.string(), why});
        std::error_code ignored;
        std::filesystem::remove(temp, ignored);
        throw IoError(message);
    }
}

std::string readWholeFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const std::string why = std::strerror(errno);  // before the look-up of the message can change errno
        throw IoError(core::format(core::translate("kinema::io::AtomicFile", "cannot open %1: %2"),
                                   {path.string(), why}));
    }
    std::ostringstream out;
    out << in.rdbuf();
    if (in.bad())
        throw IoError(
            core::format(core::translate("kinema::io::AtomicFile", "cannot read %1"), {path.string()}));
    return out.str();
}

}  // namespace kinema::io
