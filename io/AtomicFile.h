#pragma once
// Atomic file writing: a temporary beside the target, flushed and fsync'ed, then renamed over it.

#include <filesystem>
#include <string_view>

namespace kinema::io {

/// Writes `content` to `path` atomically. Throws kinema::IoError naming the path (never the temporary
/// file) on failure: "cannot write /a/b.cset: the folder /a does not exist", "... is not a folder",
/// "...: it is a folder; give a file name", "cannot create /a/b.cset: Permission denied". The target is
/// either the old file or the complete new one, never a half file.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

/// Reads a whole file. Throws kinema::IoError naming the path.
std::string readWholeFile(const std::filesystem::path& path);

}  // namespace kinema::io
