// Bad and inconsistent BVH files: errors with file, line and column (checked exactly), and the
// tolerated inconsistencies that load with a warning. Regressions found by the fuzzer are at the end.

#include <gtest/gtest.h>

#include "support/SmallBvh.h"

#include <string>

#include "core/Error.h"
#include "io/Bvh.h"

namespace kinema::io {
namespace {

const std::string& kBase = kinema::test::kSmallBvh;

std::string replaced(const std::string& from, const std::string& to, std::string s = kBase) {
    const std::size_t at = s.find(from);
    if (at == std::string::npos) throw std::logic_error("test text has no " + from);
    return s.replace(at, from.size(), to);
}

// The ParseError that reading `text` throws (fails the test when there is none).
ParseError parseError(const std::string& text, const std::string& name = "walk.bvh") {
    try {
        readBvhText(text, name);
    } catch (const ParseError& e) {
        return e;
    }
    ADD_FAILURE() << "no ParseError";
    return ParseError(name, 0, 0, "none");
}

// Checks line, column and message of the error that `text` raises.
void expectParseError(const std::string& text, std::size_t line, std::size_t column,
                      const std::string& message) {
    const ParseError e = parseError(text);
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.column(), column) << e.what();
    EXPECT_EQ(e.message(), message);
    EXPECT_EQ(e.file(), "walk.bvh");
}

TEST(BvhError, MissingSeparatorNamesTheChannelExactly) {
    const ParseError e =
        parseError(replaced("10 11 12 13 14 15 16 17 18", "10 11 12 13 14 15 0.0-7.5094748 17 18"));
    EXPECT_STREQ(
        e.what(),
        "walk.bvh:20:19: expected a number for channel Zrotation of joint LeftKnee, found \"0.0-7.5094748\"");
    expectParseError(replaced("1 2 3 4", "1 2 3 4-5"), 19, 7,
                     "expected a number for channel Zrotation of joint Hips, found \"4-5\"");
    // Wrapped rows: the column counts from the start of the row, not of the line.
    expectParseError(replaced("1 2 3 4 5 6 7 8 9\n", "1 2 3\n4 5 6\n7 x 9\n"), 21, 3,
                     "expected a number for channel Xrotation of joint LeftKnee, found \"x\"");
    expectParseError(replaced("1 2 3 4 5 6 7 8 9\n", "1,5 2 3 4 5 6 7 8 9\n"), 19, 1,
                     "expected a number for channel Xposition of joint Hips, found \"1,5\"");
    expectParseError(replaced("10 11 12", "10 +-1 12"), 20, 4,
                     "expected a number for channel Yposition of joint Hips, found \"+-1\"");
}

// The bytes of a binary file are quoted escaped: "found "\xA5M..."" used to print them raw.
TEST(BvhError, BinaryBytesAreQuotedEscaped) {
    expectParseError(replaced("1 2 3 4", "1 2 3 \xa5M\x01\x1b[31m"), 19, 7,
                     "expected a number for channel Zrotation of joint Hips, found \"\\xA5M\\x01\\x1B[31m\"");
    // A file that is binary from its first byte.
    const std::string binary("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16);
    const ParseError e = parseError(binary);
    EXPECT_STREQ(e.what(), "walk.bvh:1:1: expected HIERARCHY, found \"\\x89PNG\"");  // the word ends at the line break
    // A long word is cut before a character, not inside one.
    const ParseError cut = parseError(replaced("HIERARCHY", std::string(39, 'A') + "\xe8\x86\x9d"));
    EXPECT_EQ(cut.message(), "expected HIERARCHY, found \"" + std::string(39, 'A') + "...\"");
}

TEST(BvhError, NonFiniteValues) {
    expectParseError(replaced("1 2 3 4 5 6 7 8 9", "1 2 3 4 5 nan 7 8 9"), 19, 11,
                     "expected a finite number for channel Yrotation of joint Hips, found \"nan\"");
    expectParseError(replaced("1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 8 -inf"), 19, 17,
                     "expected a finite number for channel Yrotation of joint LeftKnee, found \"-inf\"");
    expectParseError(replaced("10 11 12", "10 1e999 12"), 20, 4,
                     "expected a finite number for channel Yposition of joint Hips, found \"1e999\"");
    expectParseError(replaced("OFFSET 0 -10 0", "OFFSET 0 NaN 0"), 8, 14,
                     "expected a finite number for OFFSET of joint LeftKnee, found \"NaN\"");
}

TEST(BvhError, ChannelCountDoesNotMatchTheNames) {
    expectParseError(replaced("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 3 Zrotation Xrotation"),
                     9, 35, "expected 3 channel names for joint LeftKnee (CHANNELS 3), found 2");
    expectParseError(
        replaced("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 2 Zrotation Xrotation Yrotation"), 9,
        36,
        "expected the end of the line after 2 channel names for joint LeftKnee (CHANNELS 2), found "
        "\"Yrotation\"");
    expectParseError(replaced("CHANNELS 3 Zrotation", "CHANNELS 7 Zrotation"), 9, 14,
                     "expected a channel count from 0 to 6 for joint LeftKnee, found \"7\"");
    expectParseError(replaced("CHANNELS 3 Zrotation", "CHANNELS 2.5 Zrotation"), 9, 14,
                     "expected a channel count from 0 to 6 for joint LeftKnee, found \"2.5\"");
    expectParseError(replaced("CHANNELS 3 Zrotation", "CHANNELS three Zrotation"), 9, 14,
                     "expected a channel count for joint LeftKnee, found \"three\"");
}

TEST(BvhError, UnknownOrRepeatedChannelName) {
    expectParseError(
        replaced("Zrotation Xrotation Yrotation\n    End", "Zrotation Xrotaton Yrotation\n    End"), 9, 26,
        "expected a channel name (Xposition ... Zrotation) for joint LeftKnee, found \"Xrotaton\"");
    expectParseError(
        replaced("Zrotation Xrotation Yrotation\n    End", "Zrotation Zrotation Yrotation\n    End"), 9, 26,
        "channel Zrotation is listed twice for joint LeftKnee");
}

TEST(BvhError, FrameTimeMustBePositive) {
    expectParseError(replaced("Frame Time: 0.01", "Frame Time: 0"), 18, 13,
                     "expected a positive frame time in seconds, found \"0\"");
    expectParseError(replaced("Frame Time: 0.01", "Frame Time:   -0.01"), 18, 15,
                     "expected a positive frame time in seconds, found \"-0.01\"");
    expectParseError(replaced("Frame Time: 0.01", "Frame Time: inf"), 18, 13,
                     "expected a finite number for the frame time in seconds, found \"inf\"");
    // The value must be on the line: otherwise the first value of the first row would be taken.
    expectParseError(replaced("Frame Time: 0.01", "Frame Time:"), 18, 12,
                     "expected the frame time in seconds, found the end of the line");
    expectParseError(replaced("Frames: 2", "Frames:  "), 17, 10,
                     "expected the frame count after \"Frames:\", found the end of the line");
}

TEST(BvhError, BadStructure) {
    expectParseError("HIERARCH\n", 1, 1, "expected HIERARCHY, found \"HIERARCH\"");
    expectParseError(replaced("ROOT Hips\n{", "ROOT Hips\n("), 3, 1, "expected \"{\", found \"(\"");
    expectParseError(replaced("ROOT Hips", "ROOT"), 2, 5, "expected a joint name, found the end of the line");
    expectParseError(replaced("    End Site\n    {\n      OFFSET 0 -5 0\n",
                              "    End Site\n    {\n      CHANNELS 1 Xrotation\n"),
                     12, 7, "expected OFFSET or \"}\" in the End Site of joint LeftKnee, found \"CHANNELS\"");
    expectParseError(replaced("  JOINT LeftKnee", "  JOINTS LeftKnee"), 6, 3,
                     "expected OFFSET, CHANNELS, JOINT, End Site or \"}\" in joint Hips, found \"JOINTS\"");
    expectParseError(replaced("End Site", "End Sight"), 10, 9,
                     "expected \"Site\" after \"End\", found \"Sight\"");
    expectParseError(replaced("MOTION", "MOTON"), 16, 1, "expected MOTION, found \"MOTON\"");
    expectParseError(replaced("Frames: 2", "Frame: 2"), 17, 1, "expected \"Frames:\", found \"Frame:\"");
    expectParseError(replaced("Frames: 2", "Frames: -2"), 17, 9,
                     "expected a whole number of frames after \"Frames:\", found \"-2\"");
    expectParseError(replaced("Frames: 2", "Frames: 2.5"), 17, 9,
                     "expected a whole number of frames after \"Frames:\", found \"2.5\"");
    expectParseError(replaced("Frames: 2", "Frames: 1e300"), 17, 9,
                     "expected a whole number of frames after \"Frames:\", found \"1e300\"");
    expectParseError(replaced("Frame Time: 0.01", "Frame Tim: 0.01"), 18, 7,
                     "expected \"Time:\", found \"Tim:\"");
    expectParseError("HIERARCHY\nMOTION\n", 2, 1, "expected ROOT, found \"MOTION\"");
    expectParseError(
        "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 0\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n\n 5\n", 11,
        2, "expected the end of the file (the skeleton has no channels), found \"5\"");
}

TEST(BvhError, TruncatedFilesNeverCrashOrHang) {
    // Every prefix: a ParseError inside the header, a document with warnings inside the rows.
    const std::size_t rowsStart = kBase.find("1 2 3 4");
    for (std::size_t n = 0; n < kBase.size(); ++n) {
        const std::string text = kBase.substr(0, n);
        if (n < rowsStart - 1) {
            EXPECT_THROW(readBvhText(text), ParseError) << n;
        } else {
            const BvhDocument doc = readBvhText(text);
            EXPECT_LE(doc.motion.frameCount(), 2u);
            // Cut inside the last value "18" still leaves two complete rows ("...17 1"): no way to tell.
            if (n < kBase.size() - 3) {
                EXPECT_FALSE(doc.warnings.empty()) << n;
            }
        }
    }
    const ParseError e = parseError(kBase.substr(0, kBase.find("    End Site")));
    EXPECT_EQ(e.line(), 10u);
    EXPECT_EQ(e.column(), 1u);
    EXPECT_EQ(
        e.message(),
        "expected OFFSET, CHANNELS, JOINT, End Site or \"}\" in joint LeftKnee, found the end of the file");
}

TEST(BvhError, DeclaredFramesDifferFromRowsPresent) {
    BvhDocument doc = readBvhText(replaced("Frames: 2", "Frames: 3"), "x.bvh");
    EXPECT_EQ(doc.motion.frameCount(), 2u);
    EXPECT_EQ(doc.declaredFrames, 3u);
    ASSERT_EQ(doc.warnings.size(), 1u);
    EXPECT_EQ(doc.warnings[0],
              "x.bvh:17: declares Frames: 3 but has 2 complete frame rows; all 2 were loaded");

    doc = readBvhText(replaced("Frames: 2", "Frames: 1"), "x.bvh");  // assimp's Boxing_Toes.bvh case
    EXPECT_EQ(doc.motion.frameCount(), 2u);
    EXPECT_EQ(doc.motion.value(1, 8), 18.0);
    ASSERT_EQ(doc.warnings.size(), 1u);
    EXPECT_EQ(doc.warnings[0],
              "x.bvh:17: declares Frames: 1 but has 2 complete frame rows; all 2 were loaded");

    // A huge declared count with few rows: no giant allocation, no endless loop.
    doc = readBvhText(replaced("Frames: 2", "Frames: 4000000000000000"), "x.bvh");
    EXPECT_EQ(doc.motion.frameCount(), 2u);
}

TEST(BvhError, ShortLastRowIsDroppedWithAWarning) {
    const BvhDocument doc = readBvhText(kBase + "1 2 3\n", "x.bvh");
    EXPECT_EQ(doc.motion.frameCount(), 2u);
    EXPECT_EQ(doc.motion.values().size(), 18u);
    ASSERT_EQ(doc.warnings.size(), 1u);  // the declared count matches the complete rows
    EXPECT_EQ(doc.warnings[0], "x.bvh:21: the last frame row has 3 of 9 values; it was dropped");
    const BvhDocument declared3 = readBvhText(replaced("Frames: 2", "Frames: 3") + "1 2 3\n", "x.bvh");
    ASSERT_EQ(declared3.warnings.size(), 2u);
    EXPECT_EQ(declared3.warnings[1],
              "x.bvh:17: declares Frames: 3 but has 2 complete frame rows; all 2 were loaded");
}

TEST(BvhError, DeepNestingIsRefusedNotAStackOverflow) {
    std::string text = "HIERARCHY\nROOT R\n{\nOFFSET 0 0 0\n";
    for (int i = 0; i < 100000; ++i) text += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 0 0 0\n";
    const ParseError e = parseError(text);
    EXPECT_EQ(e.message(), "the hierarchy is nested more than 256 joints deep");
    EXPECT_EQ(e.line(), 5u + 255u * 3u);  // the JOINT line of the 257th level (J254)
}

TEST(BvhError, ManyJointsParseInReasonableWork) {
    // Names used to be checked against every earlier joint (quadratic); 20000 End Sites of one joint
    // were cubic with the suffix search. This must finish quickly (no timing assertion, just completion).
    std::string text = "HIERARCHY\nROOT R\n{\nOFFSET 0 0 0\nCHANNELS 0\n";
    for (int i = 0; i < 20000; ++i) text += "End Site\n{\nOFFSET 0 0 0\n}\n";
    text += "}\nMOTION\nFrames: 0\nFrame Time: 1\n";
    const BvhDocument doc = readBvhText(text);
    EXPECT_EQ(doc.skeleton.jointCount(), 20001);
    EXPECT_EQ(doc.skeleton.joint(20000).name, "R/End_20000");
}

}  // namespace
}  // namespace kinema::io
