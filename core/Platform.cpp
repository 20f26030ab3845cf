#include "core/Platform.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/Error.h"
#include "core/Translate.h"

namespace kinema::core::platform {
namespace {

/// `pattern` ("cannot open %1: %2") with the path and the OS's text of `error` (errno, read before the
/// pattern was looked up: the look-up may change errno).
std::string osError(const std::string& pattern, const std::filesystem::path& path, int error) {
    return core::format(pattern, {path.string(), std::strerror(error)});
}

}  // namespace

void adviseHugePages(void* data, std::size_t bytes) {
    constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
    if (bytes < 2 * kHuge) return;
    const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

MappedFile::MappedFile(const std::filesystem::path& path) {
    m_fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (m_fd < 0) {
        const int error = errno;
        throw IoError(osError(core::translate("kinema::core::Platform", "cannot open %1: %2"), path, error));
    }
    struct stat st {};
    if (::fstat(m_fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(m_fd);
        throw IoError(
            core::format(core::translate("kinema::core::Platform", "cannot read %1: not a regular file"),
                         {path.string()}));
    }
    m_size = static_cast<std::size_t>(st.st_size);
    if (m_size > 0) {
        void* m = ::mmap(nullptr, m_size, PROT_READ, MAP_PRIVATE, m_fd, 0);
        if (m == MAP_FAILED) {
            const int error = errno;
            const std::string message =
                osError(core::translate("kinema::core::Platform", "cannot map %1: %2"), path, error);
            ::close(m_fd);
            throw IoError(message);
        }
        m_data = static_cast<const char*>(m);
        ::madvise(m, m_size, MADV_SEQUENTIAL);
        m_page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
        prefault(kWindowBytes);
    }
}

MappedFile::~MappedFile() {
    if (m_data) ::munmap(const_cast<char*>(m_data), m_size);
    if (m_fd >= 0) ::close(m_fd);
}

void MappedFile::consumed(const char* upTo) {
    if (!m_data) return;
    const std::size_t offset = static_cast<std::size_t>(upTo - m_data);
    const std::size_t done = offset / m_page * m_page;
    if (done > m_released) {
        ::madvise(const_cast<char*>(m_data) + m_released, done - m_released, MADV_DONTNEED);
        m_released = done;
    }
    prefault(offset + kWindowBytes);
}

void MappedFile::prefault(std::size_t upTo) {
#ifdef MADV_POPULATE_READ
    upTo = std::min(upTo, m_size);
    if (upTo > m_populated) {
        const std::size_t from = m_populated / m_page * m_page;
        ::madvise(const_cast<char*>(m_data) + from, upTo - from, MADV_POPULATE_READ);  // advice only
        m_populated = upTo;
    }
#else
    (void)upTo;
#endif
}

void writeNewFileSynced(const std::filesystem::path& path, std::string_view content,
                        const std::filesystem::path& errorPath) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) {
        const int error = errno;  // the user's file in the message, not the temporary one
        throw IoError(
            osError(core::translate("kinema::core::Platform", "cannot create %1: %2"), errorPath, error));
    }
    std::size_t done = 0;
    while (done < content.size()) {
        const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            const int error = errno;
            const std::string message =
                osError(core::translate("kinema::core::Platform", "cannot write %1: %2"), errorPath, error);
            ::close(fd);
            ::unlink(path.c_str());
            throw IoError(message);
        }
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        const int error = errno;
        const std::string message =
            osError(core::translate("kinema::core::Platform", "cannot flush %1: %2"), errorPath, error);
        ::unlink(path.c_str());
        throw IoError(message);
    }
}

std::filesystem::path executablePath() {
    // PATH_MAX is only a hint on Linux: the buffer grows until the link's target fits.
    std::string buffer(256, '\0');
    for (;;) {
        const ssize_t n = ::readlink("/proc/self/exe", buffer.data(), buffer.size());
        if (n < 0) return {};
        if (static_cast<std::size_t>(n) < buffer.size()) {
            buffer.resize(static_cast<std::size_t>(n));
            return buffer;
        }
        buffer.resize(buffer.size() * 2);
    }
}

}  // namespace kinema::core::platform
