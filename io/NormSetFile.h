#pragma once
// Norm-set JSON files (docs/file-formats.md, "Norm set JSON"): resources/norms/*.json and users' own.

#include <filesystem>
#include <string>
#include <vector>

#include "core/NormSet.h"

namespace kinema::io {

/// Parses a norm set; `path` names the file in messages. Throws ParseError (path:line:column) for bad JSON
/// syntax and kinema::Error "PATH: FIELD: message" for a missing field, a wrong type or min > max, e.g.
/// "my.json: limits.knee.flexion: min 10 > max 5", "my.json: citation: missing field".
core::NormSet parseNormSetJson(const std::string& text, const std::string& path);
/// Reads and parses a norm-set file. Throws IoError when unreadable, ParseError as parseNormSetJson.
core::NormSet readNormSetFile(const std::filesystem::path& path);
/// The JSON text of a norm set (the format read above).
std::string normSetToJson(const core::NormSet& norms);

/// io::resourceDir()/norms (the built-in sets; io/ResourcePaths.h), or $KINEMA_NORMS_DIR when set.
std::filesystem::path builtInNormDir();
/// Every built-in norm set, sorted by id. Throws like readNormSetFile for a broken file.
std::vector<core::NormSet> builtInNormSets();
/// The gait norms: every shipped gait band set (io/GaitBandFile.h) as a norm set judging the walk against
/// its bands (core::gaitBandNormSet), e.g. "schwartz2008". Throws like readGaitBandSet for a broken file.
std::vector<core::NormSet> builtInGaitNormSets();
/// A norm set by file path (when `nameOrPath` is an existing file), by built-in id ("zhao2012", or a gait
/// norm's "schwartz2008") or by name (case-insensitive). Throws kinema::Error listing the known ids when
/// nothing matches.
core::NormSet loadNormSet(const std::string& nameOrPath);

}  // namespace kinema::io
