#pragma once
// A small lexer over BVH text that tracks line and column for messages (used by the BVH reader).

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "core/Error.h"
#include "core/Translate.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "BvhLexer's digit parsing assumes a little-endian CPU");

namespace kinema::io::detail {

/// True for the separators of BVH text: space, tab, line ends, form feed, vertical tab.
inline bool isBvhSpace(char c) {
    return c == ' ' ||
           static_cast<unsigned char>(c - '\t') <= static_cast<unsigned char>('\r' - '\t');  // \t \n \v \f \r
}

/// The leading decimal digits of the 8 bytes at p (which must all be readable): returns how many there
/// are (0..8) and sets `value` to the number they spell. SWAR: one load, a mask of the non-digit bytes,
/// and the three-multiply conversion of fast_float's parse_eight_digits_unrolled.
inline int leadingDigits8(const char* p, std::uint64_t& value) {
    std::uint64_t bytes;
    std::memcpy(&bytes, p, 8);
    const std::uint64_t t = bytes ^ 0x3030303030303030ull;  // a digit byte becomes 0..9
    const std::uint64_t nonDigit =
        (t & 0xF0F0F0F0F0F0F0F0ull) | ((t + 0x0606060606060606ull) & 0x1010101010101010ull);
    const int n = nonDigit ? (__builtin_ctzll(nonDigit) >> 3) : 8;
    if (n == 0) {
        value = 0;
        return 0;
    }
    std::uint64_t x = t << (8 * (8 - n));  // the n digits in the high bytes, zeros (leading digits) below
    x = x * 10 + (x >> 8);
    x = (((x & 0x000000FF000000FFull) * (100 + (1000000ull << 32))) +
         (((x >> 16) & 0x000000FF000000FFull) * (1 + (10000ull << 32)))) >>
        32;
    value = static_cast<std::uint32_t>(x);
    return n;
}

/// Parses the common plain decimal `[+-]digits[.digits]` (at least one digit) at p when it is followed
/// by a separator or the end, and returns the end; returns nullptr for anything else (exponents, long
/// mantissas, "nan", "0.0-7.5"), which the caller hands to the general parser. The result is the
/// correctly rounded double, the same one fast_float gives: the mantissa is below 2^53 and 10^k is
/// exact for k <= 22, so mantissa / 10^k is one correctly rounded IEEE division (Clinger's fast path).
inline const char* parseSimpleDecimal(const char* p, const char* end, double& value) {
    static constexpr double kPowersOfTen[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                                1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    static constexpr std::uint64_t kIntPowersOfTen[9] = {1,      10,      100,      1000,     10000,
                                                         100000, 1000000, 10000000, 100000000};
    bool negative = false;
    if (p < end && (*p == '-' || *p == '+')) {
        negative = *p == '-';
        ++p;
    }
    std::uint64_t mantissa = 0;
    int digits = 0;
    int fraction = 0;
    // Digits of one part (before or after the point); false when the number is too long for this path.
    auto readDigits = [&](int& count) {
        count = 0;
        for (;;) {
            if (end - p >= 8) {
                std::uint64_t chunk;
                const int n = leadingDigits8(p, chunk);
                mantissa = mantissa * kIntPowersOfTen[n] + chunk;
                p += n;
                count += n;
                if (count + digits > 19) return false;
                if (n < 8) return true;
            } else {
                while (p < end && static_cast<unsigned>(*p - '0') < 10u) {
                    mantissa = mantissa * 10u + static_cast<unsigned>(*p - '0');
                    ++p;
                    if (++count + digits > 19) return false;
                }
                return true;
            }
        }
    };
    int integer = 0;
    if (!readDigits(integer)) return nullptr;
    digits = integer;
    if (p < end && *p == '.') {
        ++p;
        if (!readDigits(fraction)) return nullptr;
        digits += fraction;
    }
    if (digits == 0 || fraction > 22 || mantissa > (std::uint64_t{1} << 53)) return nullptr;
    if (p < end && !isBvhSpace(*p)) return nullptr;
    double d = static_cast<double>(mantissa);
    if (fraction > 0) d /= kPowersOfTen[fraction];
    value = negative ? -d : d;
    return p;
}

/// Bytes parseShortDecimal may read from its start.
inline constexpr std::ptrdiff_t kShortDecimalReadBytes = 17;

/// The hot case of frame rows, `[-]d{1,7}` or `[-]d{1,7}.d{0,7}` followed by a separator, with two
/// 8-byte loads and no loop; nullptr for anything else. The caller guarantees kShortDecimalReadBytes
/// readable bytes at p. Same double as parseSimpleDecimal (at most 14 digits, below 2^53).
inline const char* parseShortDecimal(const char* p, double& value) {
    static constexpr double kPowersOfTen[8] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7};
    static constexpr std::uint64_t kIntPowersOfTen[8] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000};
    const bool negative = *p == '-';
    p += negative ? 1 : 0;
    std::uint64_t integer;
    const int n = leadingDigits8(p, integer);
    if (n == 0 || n == 8) return nullptr;
    p += n;
    double d;
    if (*p == '.') {
        std::uint64_t fraction;
        const int m = leadingDigits8(p + 1, fraction);
        if (m == 8) return nullptr;
        p += 1 + m;
        d = static_cast<double>(integer * kIntPowersOfTen[m] + fraction) / kPowersOfTen[m];
    } else {
        d = static_cast<double>(integer);
    }
    if (!isBvhSpace(*p)) return nullptr;
    value = negative ? -d : d;
    return p;
}

/// Skips spaces, tabs and line ends from p (before end), counting lines: LF, CRLF and lone CR each end
/// one; `lineStart` follows the last line end. Shared by the lexer and the MOTION loop.
inline const char* skipSeparators(const char* p, const char* end, std::size_t& line, const char*& lineStart) {
    while (p < end) {
        const char c = *p;
        if (c == ' ' || c == '\t' || c == '\f' || c == '\v') {
            ++p;
        } else if (c == '\n') {
            ++p;
            ++line;
            lineStart = p;
        } else if (c == '\r') {
            ++p;
            if (p < end && *p == '\n') ++p;
            ++line;
            lineStart = p;
        } else {
            break;
        }
    }
    return p;
}

/// Cursor over [begin, end) counting lines: LF, CRLF and lone CR all end a line.
class BvhLexer {
public:
    BvhLexer(const char* begin, const char* end, std::string fileName)
        : m_p(begin), m_begin(begin), m_end(end), m_lineStart(begin), m_file(std::move(fileName)) {}

    /// Skips spaces, tabs and line ends.
    void skipSpace() { m_p = skipSeparators(m_p, m_end, m_line, m_lineStart); }
    /// Skips spaces and tabs only (not line ends).
    void skipBlanks() {
        while (m_p < m_end && (*m_p == ' ' || *m_p == '\t' || *m_p == '\f' || *m_p == '\v')) ++m_p;
    }
    bool atEnd() const { return m_p >= m_end; }
    /// The next whitespace-delimited word (empty at the end), without consuming it.
    std::string_view peekWord() const {
        const char* q = m_p;
        while (q < m_end && !isSpace(*q)) ++q;
        return std::string_view(m_p, static_cast<std::size_t>(q - m_p));
    }
    /// Consumes and returns the next word (after skipping whitespace).
    std::string_view word() {
        skipSpace();
        std::string_view w = peekWord();
        m_p += w.size();
        return w;
    }
    /// The rest of the current line, trimmed; consumes it (not the line end).
    std::string_view restOfLine() {
        skipBlanks();
        const char* q = m_p;
        while (q < m_end && *q != '\n' && *q != '\r') ++q;
        const char* e = q;
        while (e > m_p && (e[-1] == ' ' || e[-1] == '\t')) --e;
        std::string_view s(m_p, static_cast<std::size_t>(e - m_p));
        m_p = q;
        return s;
    }

    const char* position() const { return m_p; }
    void advance(std::size_t n) { m_p += n; }
    void setPosition(const char* p) { m_p = p; }
    const char* end() const { return m_end; }
    const char* begin() const { return m_begin; }
    std::size_t line() const { return m_line; }
    std::size_t column() const { return static_cast<std::size_t>(m_p - m_lineStart) + 1; }
    const std::string& file() const { return m_file; }

    /// A ParseError at the current position: `pattern` (a whole translated sentence, "expected a joint name,
    /// found %1") with `args` filled in and what stands here (describeHere()) as its last argument.
    template <class... Args>
    [[noreturn]] void fail(const std::string& pattern, const Args&... args) const {
        throw ParseError(m_file, line(), column(),
                         core::format(pattern, {std::string(args)..., describeHere()}));
    }
    /// A ParseError at the current position with a free-form message.
    [[noreturn]] void failMessage(const std::string& message) const {
        throw ParseError(m_file, line(), column(), message);
    }
    /// At most this many bytes of a word are quoted in a message.
    static constexpr std::size_t kQuotedBytes = 40;
    /// What stands at the current position, for messages: the word quoted (ParseError escapes bytes that
    /// would not print), or the end of the line or of the file in the user's language.
    std::string describeHere() const {
        if (m_p >= m_end) return core::translate("kinema::io::BvhLexer", "the end of the file");
        if (*m_p == '\n' || *m_p == '\r')
            return core::translate("kinema::io::BvhLexer", "the end of the line");
        std::string_view w = peekWord();
        if (w.size() > kQuotedBytes) return "\"" + std::string(core::utf8Prefix(w, kQuotedBytes)) + "...\"";
        return "\"" + std::string(w) + "\"";
    }

    static bool isSpace(char c) { return isBvhSpace(c); }

private:
    const char* m_p;
    const char* m_begin;
    const char* m_end;
    const char* m_lineStart;
    std::size_t m_line = 1;
    std::string m_file;
};

}  // namespace kinema::io::detail
