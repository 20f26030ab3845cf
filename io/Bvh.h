#pragma once
// Reading and writing BVH files. What the reader accepts, warns about and rejects: docs/file-formats.md.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/ForwardKinematics.h"
#include "core/Motion.h"
#include "core/Skeleton.h"

namespace kinema::io {

/// A file's content: the skeleton, the motion and what the reader noticed.
struct BvhDocument {
    core::Skeleton skeleton;
    core::Motion motion;
    std::size_t declaredFrames = 0;     ///< the "Frames:" value
    std::vector<std::string> warnings;  ///< "file:line: ..." for inconsistencies that were tolerated
};

struct BvhReadOptions {
    /// Called with the fraction of bytes read; return false to cancel (throws kinema::CancelledError).
    core::ProgressCallback progress;
    /// Only read the hierarchy and count the frame rows, keeping no values: for quick inspection. The
    /// motion then has no channels (channelCount() == 0) and frameCount() is the complete rows present;
    /// the values are still checked, so the same errors are thrown as by a full read.
    bool hierarchyOnly = false;
};

/// Reads a BVH file. Throws kinema::ParseError ("file:line:column: expected X, found Y") on a bad
/// file, kinema::IoError when it cannot be opened, kinema::CancelledError when cancelled.
BvhDocument readBvhFile(const std::filesystem::path& path, const BvhReadOptions& options = {});

/// Parses BVH text held in memory; `name` is used in messages as the file name.
BvhDocument readBvhText(std::string_view text, const std::string& name = "<memory>",
                        const BvhReadOptions& options = {});

/// BVH text of a skeleton and motion: names, channel orders and counts preserved; numbers in the
/// shortest form that reads back to the same double.
std::string writeBvhText(const core::Skeleton& skeleton, const core::Motion& motion);

/// Writes atomically (temporary beside the target, flush, rename). Throws kinema::IoError.
void writeBvhFile(const std::filesystem::path& path, const core::Skeleton& skeleton,
                  const core::Motion& motion);

}  // namespace kinema::io
