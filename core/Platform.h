#pragma once
// The only place with operating-system calls (POSIX: mmap, madvise, open/fsync, readlink): every other file is
// portable C++17. Ports to another system replace core/Platform.cpp alone.

#include <cstddef>
#include <filesystem>
#include <string_view>

namespace kinema::core::platform {

/// Advises transparent huge pages for the 2 MiB-aligned interior of [data, data + bytes); small buffers
/// are left alone. Only advice: failures are ignored.
void adviseHugePages(void* data, std::size_t bytes);

/// A read-only mapping of a whole file, walked as a window: the pages ahead of the reader are prefaulted
/// in one call (no page fault per 4 KiB), the pages behind it are dropped from this process (they stay
/// in the page cache), so the text and everything parsed from it are never resident at once.
class MappedFile {
public:
    /// Throws kinema::IoError naming the file when it cannot be opened, is not a regular file or cannot
    /// be mapped.
    explicit MappedFile(const std::filesystem::path& path);
    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    const char* data() const { return m_data ? m_data : ""; }
    std::size_t size() const { return m_size; }
    /// The reader has consumed everything before `upTo`: drop those pages, prefault the next window.
    void consumed(const char* upTo);
    std::size_t releasedBytes() const { return m_released; }

private:
    void prefault(std::size_t upTo);

    static constexpr std::size_t kWindowBytes = 2u << 20;
    int m_fd = -1;
    const char* m_data = nullptr;
    std::size_t m_size = 0;
    std::size_t m_page = 4096;
    std::size_t m_released = 0;
    std::size_t m_populated = 0;
};

/// Creates `path` (which must not exist), writes `content` and flushes it to the disk (fsync) before
/// closing. Removes the file and throws kinema::IoError naming `errorPath` on any failure.
void writeNewFileSynced(const std::filesystem::path& path, std::string_view content,
                        const std::filesystem::path& errorPath);

/// The running program's own file, absolute and with symbolic links resolved (Linux: /proc/self/exe), or
/// an empty path when the system cannot tell. io/ResourcePaths finds the installed data beside it.
std::filesystem::path executablePath();

}  // namespace kinema::core::platform
