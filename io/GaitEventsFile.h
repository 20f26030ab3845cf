#pragma once
// Gait events beside a capture (docs/file-formats.md, "Gait events JSON"): the events the user checked or
// edited, saved next to the BVH file as "<capture>.events.json" and never inside it, so captured data is
// never overwritten by edits.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "core/Gait.h"

namespace kinema::io {

/// The events of one capture as saved.
struct GaitEventsFile {
    std::string capture;         ///< the capture's file name (not its folder)
    std::size_t frameCount = 0;  ///< the capture's frames when saved (events are checked against it)
    double frameTimeSeconds = 0.0;
    std::vector<core::GaitEvent> events;  ///< sorted by frame
};

/// "<capture path>.events.json".
std::filesystem::path gaitEventsPathFor(const std::filesystem::path& capture);

/// Parses the JSON text; `path` names the file in messages. Throws ParseError for bad JSON and
/// kinema::Error "PATH: FIELD: message" for a missing field, a wrong type, an unknown side or kind, or a
/// frame that is negative or beyond frame_count.
GaitEventsFile parseGaitEventsJson(const std::string& text, const std::string& path);
/// The JSON text of `file`.
std::string gaitEventsToJson(const GaitEventsFile& file);
/// Reads a file. Throws IoError when unreadable, else as parseGaitEventsJson.
GaitEventsFile readGaitEventsFile(const std::filesystem::path& path);
/// Writes a file atomically. Throws IoError.
void writeGaitEventsFile(const std::filesystem::path& path, const GaitEventsFile& file);

}  // namespace kinema::io
