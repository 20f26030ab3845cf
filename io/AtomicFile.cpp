#include "io/AtomicFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <fcntl.h>
#include <unistd.h>

#include "core/Error.h"

namespace kinema::io {
namespace {

std::string osError(const std::string& what, const std::filesystem::path& path) {
    return what + " " + path.string() + ": " + std::strerror(errno);
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
    const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    std::random_device rd;
    const std::filesystem::path temp =
        dir / ("." + path.filename().string() + ".tmp" + std::to_string(rd() % 1000000u));
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) throw IoError(osError("cannot create", temp));
    std::size_t done = 0;
    while (done < content.size()) {
        const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            const std::string message = osError("cannot write", path);
            ::close(fd);
            ::unlink(temp.c_str());
            throw IoError(message);
        }
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        const std::string message = osError("cannot flush", path);
        ::unlink(temp.c_str());
        throw IoError(message);
    }
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        const std::string message = osError("cannot replace", path);
        ::unlink(temp.c_str());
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
