#pragma once
// Atomic file writing: a temporary beside the target, flushed and fsync'ed, then renamed over it.

#include <filesystem>
#include <string_view>

namespace kinema::io {

/// Writes `content` to `path` atomically. Throws kinema::IoError naming the path on failure;
/// the target is either the old file or the complete new one, never a half file.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

/// Reads a whole file. Throws kinema::IoError naming the path.
std::string readWholeFile(const std::filesystem::path& path);

}  // namespace kinema::io
