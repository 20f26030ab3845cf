#include "app/cli/Translate.h"

#include <cstdint>
#include <cstdio>
#include <iomanip>
#include <locale>
#include <sstream>

namespace kinema::cli {
namespace {

/// The first code point of Hangul Jamo: from here on the scripts of East Asia, two columns wide.
constexpr std::uint32_t kFirstWideCodePoint = 0x1100;

/// The terminal columns `text` (UTF-8) takes.
std::size_t columnsOf(const std::string& text) {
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
    return used;
}

}  // namespace

std::string padded(const std::string& text, std::size_t columns) {
    const std::size_t used = columnsOf(text);
    return used >= columns ? text : text + std::string(columns - used, ' ');
}

std::string rightAligned(const std::string& text, std::size_t columns) {
    const std::size_t used = columnsOf(text);
    return used >= columns ? text : std::string(columns - used, ' ') + text;
}

std::string numberText(double v) {
    std::ostringstream s;
    s.imbue(std::locale::classic());
    s << v;
    return s.str();
}

std::string printed(const char* spec, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, spec, v);
    return buf;
}

std::string fixedText(double v, int decimals) {
    std::ostringstream s;
    s.imbue(std::locale::classic());
    s << std::fixed << std::setprecision(decimals) << v;
    return s.str();
}

}  // namespace kinema::cli
