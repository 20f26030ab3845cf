#include "io/JsonText.h"

#include <algorithm>

#include "core/Error.h"

namespace kinema::io {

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
    using Json = nlohmann::json;
    int deepest = 0;
    Json doc;
    try {
        doc = Json::parse(text.begin(), text.end(), [&](int depth, Json::parse_event_t, Json&) {
            deepest = std::max(deepest, depth);
            return true;
        });
    } catch (const Json::parse_error& e) {
        // nlohmann's byte is 1-based and points one past the offending character.
        const TextPosition at = textPositionOf(text, e.byte > 0 ? e.byte - 1 : 0);
        std::string message = e.what();
        const std::size_t colon = message.find(": ", message.find("column"));
        if (colon != std::string::npos) message = message.substr(colon + 2);
        throw ParseError(path, at.line, at.column, "invalid JSON: " + message);
    } catch (const Json::exception& e) {
        throw ParseError(path, 1, 1, std::string("invalid JSON: ") + e.what());
    }
    if (maxDepth > 0 && deepest > maxDepth)
        throw ParseError(path, 1, 1, "nesting deeper than " + std::to_string(maxDepth));
    return doc;
}

void failJsonField(const std::string& path, const std::string& field, const std::string& message) {
    throw Error(path + ": " + field + ": " + message);
}

}  // namespace kinema::io
