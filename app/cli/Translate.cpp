#include "app/cli/Translate.h"

#include <cstdint>

namespace kinema::cli {
namespace {

TranslateHook g_hook = nullptr;

/// The first code point of Hangul Jamo: from here on the scripts of East Asia, two columns wide.
constexpr std::uint32_t kFirstWideCodePoint = 0x1100;

}  // namespace

void setTranslateHook(TranslateHook hook) { g_hook = hook; }

std::string translate(const char* context, const char* text, const char* disambiguation, int n) {
    if (g_hook) return g_hook(context, text, disambiguation, n);
    std::string out(text);
    if (n >= 0)
        for (std::size_t at = out.find("%n"); at != std::string::npos; at = out.find("%n", at))
            out.replace(at, 2, std::to_string(n));
    return out;
}

std::string format(const std::string& pattern, std::initializer_list<std::string> args) {
    std::string out = pattern;
    int index = 1;
    for (const std::string& a : args) {
        const std::string marker = "%" + std::to_string(index++);
        const std::size_t at = out.find(marker);
        if (at != std::string::npos) out.replace(at, marker.size(), a);
    }
    return out;
}

std::string padded(const std::string& text, std::size_t columns) {
    std::size_t used = 0;
    for (std::size_t i = 0; i < text.size();) {
        const auto c = static_cast<unsigned char>(text[i]);
        // The UTF-8 sequence's length from its first byte, and the code point it starts.
        const std::size_t length = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
        std::uint32_t code = length == 1 ? c : length == 2 ? (c & 0x1Fu) : length == 3 ? (c & 0x0Fu) : (c & 0x07u);
        for (std::size_t k = 1; k < length && i + k < text.size(); ++k)
            code = (code << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3Fu);
        used += code >= kFirstWideCodePoint ? 2 : 1;
        i += length;
    }
    return used >= columns ? text : text + std::string(columns - used, ' ');
}

}  // namespace kinema::cli
