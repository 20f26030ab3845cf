#pragma once
// The .cset curve-set file: versioned, human-readable JSON (see docs/curves.md for the format).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/CurveSet.h"
#include "core/Error.h"

namespace kinema::io {

/// Format name written as "format" and version written as "version".
inline constexpr const char* kCurveSetFormat = "kinema-cset";
inline constexpr int kCurveSetVersion = 1;

/// A .cset file is valid JSON but its content is wrong: what() reads "file: field: message".
class CurveSetFormatError : public kinema::Error {
public:
    CurveSetFormatError(std::string file, std::string field, const std::string& message)
        : Error(file + ": " + field + ": " + message), m_file(std::move(file)), m_field(std::move(field)) {}
    const std::string& file() const { return m_file; }
    /// JSON path of the offending field, e.g. "curves[0].keys[3].time".
    const std::string& field() const { return m_field; }

private:
    std::string m_file;
    std::string m_field;
};

/// Parses .cset text. `fileName` is used in messages only. Throws kinema::ParseError (bad JSON, with
/// line and column) or CurveSetFormatError (valid JSON, wrong content). Repairs of handles that would
/// let time run backwards are appended to `warnings` if given.
core::CurveSet parseCurveSet(std::string_view text, const std::string& fileName,
                             std::vector<std::string>* warnings = nullptr);

/// The canonical .cset text of a set: fixed field order, two-space indent, one key per line, numbers
/// in shortest round-trip form, unknown fields after the known ones. parse → serialize is byte-identical
/// for text this function wrote. Throws kinema::Error if an extra JSON string is not valid JSON.
std::string serializeCurveSet(const core::CurveSet& set);

/// Reads a .cset file. Throws kinema::IoError, kinema::ParseError or CurveSetFormatError.
core::CurveSet readCurveSet(const std::filesystem::path& path, std::vector<std::string>* warnings = nullptr);

/// Writes a .cset file atomically. Throws kinema::IoError.
void writeCurveSet(const std::filesystem::path& path, const core::CurveSet& set);

}  // namespace kinema::io
