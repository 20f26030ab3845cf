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

/// A .cset file is valid JSON but its content is wrong: what() reads "file:line:column: field: message"
/// (parseCurveSet gives it the position of the field; "file: field: message" while it has none).
class CurveSetFormatError : public kinema::Error {
public:
    CurveSetFormatError(std::string file, std::string field, const std::string& message, std::size_t line = 0,
                        std::size_t column = 0)
        : Error(core::printableBytes(file + (line > 0 ? ":" + std::to_string(line) + ":" + std::to_string(column)
                                                       : std::string()) +
                                     ": " + field + ": " + message)),
          m_file(std::move(file)),
          m_field(std::move(field)),
          m_message(message),
          m_line(line),
          m_column(column) {}
    const std::string& file() const { return m_file; }
    /// JSON path of the offending field, e.g. "curves[0].keys[3].time".
    const std::string& field() const { return m_field; }
    /// What is wrong, without the file and the field.
    const std::string& message() const { return m_message; }
    std::size_t line() const { return m_line; }      ///< 1-based; 0 while unknown
    std::size_t column() const { return m_column; }  ///< 1-based, in bytes; 0 while unknown

private:
    std::string m_file;
    std::string m_field;
    std::string m_message;
    std::size_t m_line;
    std::size_t m_column;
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
