#pragma once
// Parsing JSON text with errors that name the file, the line and the column (every JSON format Kinema
// reads: norm sets, curve sets, joint mappings, gait bands, gait events).

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace kinema::io {

/// The byte offset `byte` (0-based) of `text` as a 1-based line and column.
struct TextPosition {
    std::size_t line = 1, column = 1;
};
TextPosition textPositionOf(std::string_view text, std::size_t byte);

/// Parses `text`; a syntax error throws kinema::ParseError "PATH:LINE:COLUMN: invalid JSON: ..." with the
/// parser's own words after its position. `maxDepth` (> 0) also refuses nesting deeper than that, as
/// ParseError at 1:1.
nlohmann::json parseJsonText(std::string_view text, const std::string& path, int maxDepth = 0);

/// Throws kinema::Error "PATH: FIELD: MESSAGE" (a missing field, a wrong type, a bad value).
[[noreturn]] void failJsonField(const std::string& path, const std::string& field, const std::string& message);

}  // namespace kinema::io
