#pragma once
// Gait band JSON files (docs/gait-bands.md, "Gait band JSON"): normative mean and SD over the gait cycle
// per gait variable, in Kinema's Plug-in Gait names and signs, one band per walking speed, with population,
// conventions, citation and licence. resources/gait/*.json (the Schwartz 2008 bands) and labs' own files.

#include <filesystem>
#include <string>
#include <vector>

#include "core/GaitBand.h"

namespace kinema::io {

/// The value of the file's "format" field.
inline constexpr const char* kGaitBandFormat = "kinema-gait-bands";
/// The format version this reader understands.
inline constexpr int kGaitBandFormatVersion = 1;

/// Parses a band set; `path` names the file in messages. Throws ParseError (path:line:column) for bad JSON
/// syntax and kinema::Error "PATH: FIELD: message" for a missing field, a wrong type or a bad value, e.g.
/// "lab.json: bands[1].curves.knee_flexion.sd[7]: must not be negative", "lab.json: citation: missing field",
/// "lab.json: bands[0].curves.knee_flex: unknown gait variable (expected pelvis_tilt, ...)". Curves given at
/// other points than every 1 % are resampled to 101 points (their own count kept in sourcePoints).
core::GaitBandSet parseGaitBandSetJson(const std::string& text, const std::string& path);
/// Reads and parses a band file. Throws IoError when unreadable, the errors of parseGaitBandSetJson else.
core::GaitBandSet readGaitBandSet(const std::filesystem::path& path);
/// The JSON text of a band set (the format read above). A curve read from 51 points (every 2 %) is written
/// at those 51 points, so a file read and written again keeps its values exactly; else at 101 points.
std::string gaitBandSetToJson(const core::GaitBandSet& set);
/// Writes gaitBandSetToJson atomically. Throws IoError.
void writeGaitBandSet(const std::filesystem::path& path, const core::GaitBandSet& set);

/// io::resourceDir()/gait (the shipped bands; io/ResourcePaths.h), or $KINEMA_GAIT_DIR when set.
std::filesystem::path builtInGaitBandDir();
/// The shipped band set's id ("schwartz2008").
inline constexpr const char* kDefaultGaitBandSetId = "schwartz2008";
/// Every band set in builtInGaitBandDir(), sorted by id. Throws like readGaitBandSet for a broken file.
std::vector<core::GaitBandSet> builtInGaitBandSets();
/// A band set by file path (when `nameOrPath` is an existing file), by built-in id ("schwartz2008") or by
/// name (case-insensitive). Throws kinema::Error listing the known ids when nothing matches.
core::GaitBandSet loadGaitBandSet(const std::string& nameOrPath = kDefaultGaitBandSetId);

}  // namespace kinema::io
