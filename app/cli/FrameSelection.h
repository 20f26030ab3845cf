#pragma once
// Parsing of frame lists such as "0,10,-1" (0-based rows; negative counts from the end).

#include <cstddef>
#include <string>
#include <vector>

namespace kinema::cli {

/// Rows named by `spec` ("0,10,-1", "5:20" for a half-open range, empty for all) in a motion of
/// `frameCount` rows. Throws kinema::Error naming the bad item when a row is out of range.
std::vector<std::size_t> parseFrameSelection(const std::string& spec, std::size_t frameCount);

}  // namespace kinema::cli
