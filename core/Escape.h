#pragma once
// Bytes of a file shown in a message: what a reader quotes from the file it could not read ("found "...""),
// with every byte that would not print as itself escaped, so that a binary file's bytes neither garble a
// terminal nor a dialog. The one place every reader's messages go through (kinema::ParseError does).

#include <string>
#include <string_view>

namespace kinema::core {

/// Whether line breaks in `bytes` are kept (a message of several lines) or escaped (a quoted token).
enum class LineBreaks { Escape, Keep };

/// `bytes` with printable ASCII and well-formed UTF-8 characters (é, 膝) kept, and every other byte written
/// as `\xHH` (two upper-case hex digits): control characters (tab, carriage return and, unless `breaks`
/// is Keep, line feed included), DEL, and each byte of a broken or overlong UTF-8 sequence, e.g.
/// "\xA5M\x01" for the bytes A5 4D 01. Text without such bytes is returned unchanged, so the function
/// may be applied twice. Never throws (but std::bad_alloc).
std::string printableBytes(std::string_view bytes, LineBreaks breaks = LineBreaks::Escape);

/// At most `maxBytes` of `bytes`, cut before a UTF-8 character rather than inside one.
std::string_view utf8Prefix(std::string_view bytes, std::size_t maxBytes);

}  // namespace kinema::core
