#include "io/JsonText.h"

#include <algorithm>
#include <charconv>
#include <vector>

#include "core/Translate.h"

namespace kinema::io {
namespace {

using Json = nlohmann::json;

/// nlohmann's own id for "number overflow parsing" (a number beyond the range of a double).
constexpr int kNumberOverflowId = 406;

/// The library's words without its "[json.exception.parse_error.101] " tag and its own
/// "parse error at line L, column C: " (the message names the position in Kinema's way).
std::string libraryWords(const std::string& what) {
    std::string words = what;
    if (!words.empty() && words.front() == '[') {
        const std::size_t close = words.find("] ");
        if (close != std::string::npos) words = words.substr(close + 2);
    }
    const std::size_t column = words.find("column ");
    if (words.rfind("parse error", 0) == 0 && column != std::string::npos) {
        const std::size_t colon = words.find(": ", column);
        if (colon != std::string::npos) words = words.substr(colon + 2);
    }
    return words;
}

/// Builds the document as nlohmann's own parser does, but keeps the position of an error (its
/// exceptions carry none for a number out of range) instead of throwing it.
class DomWithPositions : public nlohmann::detail::json_sax_dom_parser<Json> {
public:
    explicit DomWithPositions(Json& root) : json_sax_dom_parser<Json>(root, false) {}

    bool parse_error(std::size_t position, const std::string& lastToken, const nlohmann::detail::exception& e) {
        failed = true;
        if (e.id == kNumberOverflowId) {
            // The position is the end of the number: point at its first character.
            byte = position >= lastToken.size() ? position - lastToken.size() : 0;
            message = core::format(
                core::translate("kinema::io::JsonText", "expected a number within ±1.8e308, found %1"),
                {lastToken});
        } else {
            // The position is one past the character the parser did not expect.
            byte = position > 0 ? position - 1 : 0;
            message = core::format(core::translate("kinema::io::JsonText", "invalid JSON: %1"),
                                   {libraryWords(e.what())});
        }
        return false;
    }

    bool failed = false;
    std::size_t byte = 0;
    std::string message;
};

/// Where an opening bracket first nests deeper than `maxDepth` (outside strings), or npos.
std::size_t tooDeepAt(std::string_view text, int maxDepth) {
    int depth = 0;
    bool inString = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '{' || c == '[') {
            if (++depth > maxDepth) return i;
        } else if (c == '}' || c == ']') {
            --depth;
        }
    }
    return std::string_view::npos;
}

/// Walks well-formed JSON text (it has been parsed) to find where a value starts.
class Scanner {
public:
    explicit Scanner(std::string_view text) : m_t(text) { skipSpace(); }
    std::size_t at() const { return m_i; }
    char peek() const { return m_i < m_t.size() ? m_t[m_i] : '\0'; }

    /// Moves to the value of member `key` of the object here; false (not moved) when it has none.
    bool enterMember(const std::string& key) {
        if (peek() != '{') return false;
        const std::size_t start = m_i;
        ++m_i;
        for (skipSpace(); peek() == '"';) {
            const std::string name = readString();
            skipSpace();
            ++m_i;  // ':'
            skipSpace();
            if (name == key) return true;
            skipToNext();
        }
        m_i = start;
        return false;
    }

    /// Moves to element `index` of the array here; false (not moved) when it has fewer.
    bool enterElement(std::size_t index) {
        if (peek() != '[') return false;
        const std::size_t start = m_i;
        ++m_i;
        skipSpace();
        for (std::size_t k = 0; peek() != ']' && m_i < m_t.size(); ++k) {
            if (k == index) return true;
            skipToNext();
        }
        m_i = start;
        return false;
    }

private:
    /// Past the value here and its comma: at the next member or element (or the closing bracket).
    void skipToNext() {
        skipValue();
        skipSpace();
        if (peek() == ',') ++m_i;
        skipSpace();
    }
    void skipSpace() {
        while (m_i < m_t.size() && (m_t[m_i] == ' ' || m_t[m_i] == '\t' || m_t[m_i] == '\n' || m_t[m_i] == '\r'))
            ++m_i;
    }

    /// The string here, its simple escapes decoded (a \u escape stays as written).
    std::string readString() {
        std::string s;
        for (++m_i; m_i < m_t.size() && m_t[m_i] != '"'; ++m_i) {
            if (m_t[m_i] == '\\' && m_i + 1 < m_t.size()) {
                const char e = m_t[++m_i];
                switch (e) {
                    case 'n': s += '\n'; break;
                    case 't': s += '\t'; break;
                    case 'r': s += '\r'; break;
                    case 'b': s += '\b'; break;
                    case 'f': s += '\f'; break;
                    case 'u': s += "\\u"; break;
                    default: s += e; break;
                }
            } else {
                s += m_t[m_i];
            }
        }
        ++m_i;  // the closing quote
        return s;
    }

    void skipValue() {
        const char c = peek();
        if (c == '"') {
            readString();
        } else if (c == '{' || c == '[') {
            int depth = 0;
            do {
                const char d = peek();
                if (d == '"') {
                    readString();
                    continue;
                }
                if (d == '{' || d == '[') ++depth;
                if (d == '}' || d == ']') --depth;
                ++m_i;
            } while (depth > 0 && m_i < m_t.size());
        } else {
            while (m_i < m_t.size() && m_t[m_i] != ',' && m_t[m_i] != '}' && m_t[m_i] != ']' && m_t[m_i] != ' ' &&
                   m_t[m_i] != '\n' && m_t[m_i] != '\r' && m_t[m_i] != '\t')
                ++m_i;
        }
    }

    std::string_view m_t;
    std::size_t m_i = 0;
};

}  // namespace

TextPosition textPositionOf(std::string_view text, std::size_t byte) {
    TextPosition p;
    const std::size_t end = std::min(byte, text.size());
    for (std::size_t i = 0; i < end; ++i) {
        if (text[i] == '\n') {
            ++p.line;
            p.column = 1;
        } else {
            ++p.column;
        }
    }
    return p;
}

nlohmann::json parseJsonText(std::string_view text, const std::string& path, int maxDepth) {
    if (maxDepth > 0) {
        if (const std::size_t deep = tooDeepAt(text, maxDepth); deep != std::string_view::npos) {
            const TextPosition at = textPositionOf(text, deep);
            throw ParseError(path, at.line, at.column,
                             core::format(core::translate("kinema::io::JsonText", "nesting deeper than %1"),
                                          {std::to_string(maxDepth)}));
        }
    }
    Json doc;
    DomWithPositions sax(doc);
    try {
        Json::sax_parse(text.begin(), text.end(), &sax);
    } catch (const Json::exception& e) {
        failJsonLibrary(path, e);  // not expected: the handler above keeps the parser's errors
    }
    if (sax.failed) {
        const TextPosition at = textPositionOf(text, sax.byte);
        throw ParseError(path, at.line, at.column, sax.message);
    }
    return doc;
}

TextPosition locateJsonField(std::string_view text, std::string_view field) {
    Scanner scan(text);
    std::size_t i = 0;
    while (i < field.size() && field != "(top level)") {
        if (field[i] == '.') ++i;
        if (i < field.size() && field[i] == '[') {
            const std::size_t close = field.find(']', i);
            if (close == std::string_view::npos) break;
            std::size_t index = 0;
            const auto digits = field.substr(i + 1, close - i - 1);
            if (std::from_chars(digits.data(), digits.data() + digits.size(), index).ec != std::errc()) break;
            if (!scan.enterElement(index)) break;
            i = close + 1;
            continue;
        }
        const std::size_t end = std::min(field.find('.', i), field.find('[', i));
        const std::string key(field.substr(i, end == std::string_view::npos ? std::string_view::npos : end - i));
        if (!scan.enterMember(key)) break;
        i = end == std::string_view::npos ? field.size() : end;
    }
    return textPositionOf(text, scan.at());
}

void failJsonField(const std::string& path, const std::string& field, const std::string& message) {
    throw JsonFieldError(path, field, message);
}

void failJsonLibrary(const std::string& path, const std::exception& e) {
    throw Error(core::printableBytes(path + ": " + libraryWords(e.what())));
}

}  // namespace kinema::io
