#pragma once
// A small lexer over BVH text that tracks line and column for messages (used by the BVH reader).

#include <cstddef>
#include <string>
#include <string_view>

#include "core/Error.h"

namespace kinema::io::detail {

/// Cursor over [begin, end) counting lines: LF, CRLF and lone CR all end a line.
class BvhLexer {
public:
    BvhLexer(const char* begin, const char* end, std::string fileName)
        : m_p(begin), m_begin(begin), m_end(end), m_lineStart(begin), m_file(std::move(fileName)) {}

    /// Skips spaces, tabs and line ends.
    void skipSpace() {
        while (m_p < m_end) {
            const char c = *m_p;
            if (c == ' ' || c == '\t' || c == '\f' || c == '\v') {
                ++m_p;
            } else if (c == '\n') {
                ++m_p;
                newLine();
            } else if (c == '\r') {
                ++m_p;
                if (m_p < m_end && *m_p == '\n') ++m_p;
                newLine();
            } else {
                break;
            }
        }
    }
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

    /// A ParseError at the current position: "file:line:col: expected X, found "Y"".
    [[noreturn]] void fail(const std::string& expected) const {
        throw ParseError(m_file, line(), column(), "expected " + expected + ", found " + describeHere());
    }
    /// A ParseError at the current position with a free-form message.
    [[noreturn]] void failMessage(const std::string& message) const {
        throw ParseError(m_file, line(), column(), message);
    }
    /// What stands at the current position, quoted, for messages.
    std::string describeHere() const {
        if (m_p >= m_end) return "the end of the file";
        if (*m_p == '\n' || *m_p == '\r') return "the end of the line";
        std::string_view w = peekWord();
        if (w.size() > 40) return "\"" + std::string(w.substr(0, 40)) + "...\"";
        return "\"" + std::string(w) + "\"";
    }

    static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

private:
    void newLine() {
        ++m_line;
        m_lineStart = m_p;
    }

    const char* m_p;
    const char* m_begin;
    const char* m_end;
    const char* m_lineStart;
    std::size_t m_line = 1;
    std::string m_file;
};

}  // namespace kinema::io::detail
