#pragma once
// Parsing JSON text with errors that name the file, the line and the column (every JSON format Kinema
// reads: norm sets, curve sets, joint mappings, gait bands, gait events). No exception of the JSON
// library reaches a caller: each becomes a kinema::ParseError (or, without a position, a kinema::Error
// naming the file).

#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/Error.h"

namespace kinema::io {

/// The byte offset `byte` (0-based) of `text` as a 1-based line and column.
struct TextPosition {
    std::size_t line = 1, column = 1;
};
TextPosition textPositionOf(std::string_view text, std::size_t byte);

/// Parses `text`; every error throws kinema::ParseError "PATH:LINE:COLUMN: ..." at the offending token:
/// a syntax error ("invalid JSON: " and the parser's own words), a number out of range (`1e400`:
/// "expected a number within ±1.8e308, found 1e400") and, with `maxDepth` > 0, nesting deeper than that.
nlohmann::json parseJsonText(std::string_view text, const std::string& path, int maxDepth = 0);

/// Where the value of `field` starts in `text` (valid JSON): a path of keys and indices as the readers
/// name fields, "limits.knee.flexion", "bands[0].curves.knee_flexion.sd[1]". A field that is missing
/// gives the position of the deepest object or array on its path that is there; "(top level)" and ""
/// the top-level value.
TextPosition locateJsonField(std::string_view text, std::string_view field);

/// A JSON file that parses but holds a wrong value: what() reads "PATH: FIELD: MESSAGE" until
/// readJsonContent() gives it its position.
class JsonFieldError : public Error {
public:
    JsonFieldError(std::string path, std::string field, std::string message)
        : Error(core::printableBytes(path + ": " + field + ": " + message)),
          m_path(std::move(path)),
          m_field(std::move(field)),
          m_message(std::move(message)) {}
    const std::string& path() const { return m_path; }
    const std::string& field() const { return m_field; }  ///< e.g. "limits.knee.flexion"
    const std::string& message() const { return m_message; }

private:
    std::string m_path, m_field, m_message;
};

/// Throws JsonFieldError (a missing field, a wrong type, a bad value).
[[noreturn]] void failJsonField(const std::string& path, const std::string& field, const std::string& message);

/// A library exception met while reading the content of `path` as a kinema::Error naming the file, its
/// words without the library's "[json.exception...]" tag.
[[noreturn]] void failJsonLibrary(const std::string& path, const std::exception& e);

/// Runs `read` (which reads the content of the JSON `text` of file `path`) and returns its result: a
/// JsonFieldError it throws becomes ParseError "PATH:LINE:COLUMN: FIELD: MESSAGE" at the field
/// (locateJsonField), and an exception of the JSON library a kinema::Error naming the file.
template <class Read>
auto readJsonContent(std::string_view text, const std::string& path, Read&& read) -> decltype(read()) {
    try {
        return read();
    } catch (const JsonFieldError& e) {
        const TextPosition at = locateJsonField(text, e.field());
        throw ParseError(path, at.line, at.column, e.field() + ": " + e.message());
    } catch (const nlohmann::json::exception& e) {
        failJsonLibrary(path, e);
    }
}

}  // namespace kinema::io
