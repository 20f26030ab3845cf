// Bytes of a file quoted in a message: printable text kept, the rest escaped (core/Escape.h).
#include <gtest/gtest.h>

#include "core/Error.h"
#include "core/Escape.h"

namespace kinema::core {
namespace {

TEST(Escape, PrintableTextAndUtf8StayAsTheyAre) {
    EXPECT_EQ(printableBytes("expected a number, found \"0.0-7.5\""), "expected a number, found \"0.0-7.5\"");
    EXPECT_EQ(printableBytes("Genou gauche \xc3\xa9 \xe8\x86\x9d \xf0\x9f\x98\x80"), "Genou gauche \xc3\xa9 \xe8\x86\x9d \xf0\x9f\x98\x80");
    EXPECT_EQ(printableBytes("C:\\data\\walk.bvh"), "C:\\data\\walk.bvh");
}

TEST(Escape, OtherBytesAreEscapedInHex) {
    EXPECT_EQ(printableBytes("\xa5M\x01\x1b[31m\x7f"), "\\xA5M\\x01\\x1B[31m\\x7F");
    EXPECT_EQ(printableBytes(std::string("a\0b", 3)), "a\\x00b");
    EXPECT_EQ(printableBytes("tab\there\r\n"), "tab\\x09here\\x0D\\x0A");
    EXPECT_EQ(printableBytes("two\nlines", LineBreaks::Keep), "two\nlines");
    // Broken UTF-8: a cut sequence, a stray continuation byte, an overlong form, a surrogate.
    EXPECT_EQ(printableBytes("\xe8\x86"), "\\xE8\\x86");
    EXPECT_EQ(printableBytes("\x86x"), "\\x86x");
    EXPECT_EQ(printableBytes("\xc0\xaf"), "\\xC0\\xAF");
    EXPECT_EQ(printableBytes("\xed\xa0\x80"), "\\xED\\xA0\\x80");
}

TEST(Escape, EscapingTwiceChangesNothingMore) {
    const std::string once = printableBytes("\xa5\x00\xff\n", LineBreaks::Escape);
    EXPECT_EQ(printableBytes(once), once);
}

TEST(Escape, APrefixIsNotCutInsideACharacter) {
    EXPECT_EQ(utf8Prefix("ab\xe8\x86\x9d", 4), "ab");
    EXPECT_EQ(utf8Prefix("ab\xe8\x86\x9d", 5), "ab\xe8\x86\x9d");
    EXPECT_EQ(utf8Prefix("abcdef", 3), "abc");
}

TEST(Escape, AParseErrorShowsNoRawBytes) {
    const ParseError e("walk.bvh", 3, 7, "expected a number, found \"\xa5M\x01\"");
    EXPECT_STREQ(e.what(), "walk.bvh:3:7: expected a number, found \"\\xA5M\\x01\"");
    EXPECT_EQ(e.message(), "expected a number, found \"\\xA5M\\x01\"");
}

}  // namespace
}  // namespace kinema::core
