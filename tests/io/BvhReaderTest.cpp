// The text variants of docs/file-formats.md (BVH) that must parse, each as a small synthetic file,
// plus progress and cancellation.

#include <gtest/gtest.h>

#include "support/SmallBvh.h"

#include <clocale>
#include <cmath>
#include <fstream>
#include <string>

#include "core/Error.h"
#include "io/Bvh.h"
#include "support/TestData.h"

namespace kinema::io {
namespace {

using core::Channel;

const std::string& kBase = kinema::test::kSmallBvh;

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
        s.replace(at, from.size(), to);
    return s;
}

// The checks every variant of kBase must pass.
void expectBase(const BvhDocument& doc) {
    const core::Skeleton& s = doc.skeleton;
    ASSERT_EQ(s.jointCount(), 3);
    EXPECT_EQ(s.joint(0).name, "Hips");
    EXPECT_EQ(s.joint(1).name, "LeftKnee");
    EXPECT_EQ(s.joint(2).name, "LeftKnee/End");
    EXPECT_TRUE(s.joint(2).isEndSite);
    EXPECT_EQ(s.joint(1).parent, 0);
    EXPECT_EQ(s.joint(2).parent, 1);
    EXPECT_EQ(s.joint(0).offset, glm::dvec3(1, 2, 3));
    EXPECT_EQ(s.joint(1).offset, glm::dvec3(0, -10, 0));
    EXPECT_EQ(s.joint(2).offset, glm::dvec3(0, -5, 0));
    EXPECT_EQ(s.joint(0).rotationOrder, core::RotationOrder::ZXY);
    EXPECT_EQ(s.joint(1).rotationOrder, core::RotationOrder::ZXY);
    EXPECT_EQ(s.channelCount(), 9);
    ASSERT_EQ(doc.motion.frameCount(), 2u);
    EXPECT_EQ(doc.declaredFrames, 2u);
    EXPECT_EQ(doc.motion.frameTimeSeconds(), 0.01);
    for (std::size_t c = 0; c < 9; ++c) {
        EXPECT_EQ(doc.motion.value(0, c), static_cast<double>(c + 1));
        EXPECT_EQ(doc.motion.value(1, c), static_cast<double>(c + 10));
    }
    EXPECT_TRUE(doc.warnings.empty()) << doc.warnings.front();
}

TEST(BvhReader, ReadsTheBaseFile) {
    expectBase(readBvhText(kBase));
}

TEST(BvhReader, LineEndings) {
    expectBase(readBvhText(replaceAll(kBase, "\n", "\r\n")));
    expectBase(readBvhText(replaceAll(kBase, "\n", "\r")));
    // A mix as in CMU files: CRLF except a few bare LF lines.
    std::string mixed = replaceAll(kBase, "\n", "\r\n");
    mixed = replaceAll(mixed, "ROOT Hips\r\n", "ROOT Hips\n");
    mixed = replaceAll(mixed, "Frames: 2\r\n", "Frames: 2\n");
    mixed = replaceAll(mixed, "7 8 9\r\n", "7 8 9\r");
    expectBase(readBvhText(mixed));
    // No line end after the last row.
    expectBase(readBvhText(kBase.substr(0, kBase.size() - 1)));
}

TEST(BvhReader, ByteOrderMark) {
    expectBase(readBvhText("\xEF\xBB\xBF" + kBase));
}

TEST(BvhReader, Separators) {
    expectBase(readBvhText(replaceAll(kBase, " ", "\t")));
    expectBase(readBvhText(replaceAll(kBase, " ", "    ")));
    expectBase(readBvhText(replaceAll(kBase, " ", " \t  ")));
    expectBase(readBvhText(replaceAll(kBase, "\n", "   \n")));  // trailing spaces, names trimmed
    expectBase(readBvhText(replaceAll(kBase, "\n", "\t\n")));
    expectBase(readBvhText(replaceAll(kBase, "OFFSET 1 2 3", "OFFSET\t1\t 2\t3")));  // Mixamo-style tabs
}

TEST(BvhReader, KeywordCase) {
    std::string s = kBase;
    for (const auto& [from, to] :
         std::initializer_list<std::pair<std::string, std::string>>{{"HIERARCHY", "hierarchy"},
                                                                    {"ROOT", "Root"},
                                                                    {"JOINT", "joint"},
                                                                    {"OFFSET", "Offset"},
                                                                    {"CHANNELS", "channels"},
                                                                    {"End Site", "END SITE"},
                                                                    {"MOTION", "Motion"},
                                                                    {"Frames:", "FRAMES:"},
                                                                    {"Frame Time:", "frame time:"},
                                                                    {"Xposition", "XPOSITION"},
                                                                    {"Zrotation", "zrotation"}})
        s = replaceAll(s, from, to);
    expectBase(readBvhText(s));
}

TEST(BvhReader, MotionHeaderVariants) {
    expectBase(readBvhText(replaceAll(kBase, "Frames: 2", "Frames:\t2")));
    expectBase(readBvhText(replaceAll(kBase, "Frames: 2", "Frames:        2")));
    expectBase(readBvhText(replaceAll(kBase, "Frames: 2", "Frames:2")));
    expectBase(readBvhText(replaceAll(kBase, "Frames: 2", "Frames : 2")));
    expectBase(readBvhText(replaceAll(kBase, "MOTION\n", "MOTION\n\n")));  // Neuron: blank line
    expectBase(readBvhText(replaceAll(kBase, "MOTION\n", "MOTION\r\n\r\n")));
    expectBase(readBvhText(replaceAll(kBase, "Frame Time: 0.01", "Frame Time:\t0.01")));
    const BvhDocument doc = readBvhText(replaceAll(kBase, "Frame Time: 0.01", "Frame Time: .0083333"));
    EXPECT_EQ(doc.motion.frameTimeSeconds(), 0.0083333);
}

std::string withRows(const std::string& rows) {
    return kBase.substr(0, kBase.find("1 2 3 4 5 6 7 8 9")) + rows;
}

TEST(BvhReader, NumberForms) {
    const BvhDocument doc = readBvhText(
        withRows("-0 .5 1.87007e-05 1E-7 +1.0 -.25 2.5e+2 -1.5E2 0.000000\n"
                 "12345678901234567890 3.14159265358979323846 1e-320 -0.0 9007199254740993 5. 0 1 2\n"));
    const core::Motion& m = doc.motion;
    EXPECT_EQ(m.value(0, 0), 0.0);
    EXPECT_TRUE(std::signbit(m.value(0, 0)));
    EXPECT_EQ(m.value(0, 1), 0.5);
    EXPECT_EQ(m.value(0, 2), 1.87007e-05);
    EXPECT_EQ(m.value(0, 3), 1e-7);
    EXPECT_EQ(m.value(0, 4), 1.0);
    EXPECT_EQ(m.value(0, 5), -0.25);
    EXPECT_EQ(m.value(0, 6), 250.0);
    EXPECT_EQ(m.value(0, 7), -150.0);
    EXPECT_EQ(m.value(0, 8), 0.0);
    EXPECT_EQ(m.value(1, 0), 12345678901234567890.0);  // too long for the fast path
    EXPECT_EQ(m.value(1, 1), 3.14159265358979323846);
    EXPECT_EQ(m.value(1, 2), 1e-320);  // subnormal
    EXPECT_TRUE(std::signbit(m.value(1, 3)));
    EXPECT_EQ(m.value(1, 4), 9007199254740992.0);  // 2^53 + 1 rounds to even
    EXPECT_EQ(m.value(1, 5), 5.0);
}

// The fast paths must give the very double that the correctly rounded conversion gives.
TEST(BvhReader, FastPathsAgreeWithCorrectRounding) {
    const char* samples[] = {"0.1",
                             "0.2",
                             "0.3",
                             "-172.442856",
                             "34.631580",
                             "97.12",
                             "1.0000001",
                             "9999999.9999999",
                             "0.0000001",
                             "123456.7",
                             "1234567.1234567",
                             "-0.000001",
                             "7",
                             "-9999999"};
    std::string row;
    for (int i = 0; i < 9; ++i) row += std::string(samples[i]) + " ";
    row += "\n";
    for (int i = 9; i < 14; ++i) row += std::string(samples[i]) + " ";
    row += "1 2 3 4\n";
    const core::Motion m = readBvhText(withRows(row)).motion;
    for (int i = 0; i < 14; ++i) {
        double expected = 0;
        std::sscanf(samples[i], "%lf", &expected);  // C locale here: the reference conversion
        EXPECT_EQ(m.values()[static_cast<std::size_t>(i)], expected) << samples[i];
    }
}

TEST(BvhReader, NumbersIgnoreTheCLocale) {
    const char* previous = std::setlocale(LC_ALL, nullptr);
    const std::string saved = previous ? previous : "C";
    // de_DE.UTF-8 writes 0,5; it is generated on the build machines (locale-gen). Without it the
    // test still checks that the reader runs under whatever locale the environment has.
    const bool german = std::setlocale(LC_ALL, "de_DE.UTF-8") != nullptr;
    if (german) {
        char buffer[16];
        std::snprintf(buffer, sizeof buffer, "%.1f", 0.5);
        EXPECT_STREQ(buffer, "0,5");  // the locale is really in effect
    }
    BvhDocument doc;
    try {
        doc = readBvhText(withRows("0.5 -1.25 .75 1e-3 2.5E+1 -0 3.0 4 5.5\n10 11 12 13 14 15 16 17 18\n"));
    } catch (...) {
        std::setlocale(LC_ALL, saved.c_str());
        throw;
    }
    std::setlocale(LC_ALL, saved.c_str());
    EXPECT_EQ(doc.motion.value(0, 0), 0.5);
    EXPECT_EQ(doc.motion.value(0, 1), -1.25);
    EXPECT_EQ(doc.motion.value(0, 2), 0.75);
    EXPECT_EQ(doc.motion.value(0, 3), 1e-3);
    EXPECT_EQ(doc.motion.value(0, 4), 25.0);
    EXPECT_EQ(doc.motion.value(0, 8), 5.5);
    if (!german) GTEST_SKIP() << "de_DE.UTF-8 is not installed (run locale-gen); the C locale was used";
}

TEST(BvhReader, JointNamesWithColonsDotsAndSpaces) {
    std::string s = replaceAll(kBase, "ROOT Hips", "ROOT mixamorig:Hips");
    s = replaceAll(s, "JOINT LeftKnee", "JOINT  Left Knee.001 \t");
    const BvhDocument doc = readBvhText(s);
    EXPECT_EQ(doc.skeleton.joint(0).name, "mixamorig:Hips");
    EXPECT_EQ(doc.skeleton.joint(1).name, "Left Knee.001");
    EXPECT_EQ(doc.skeleton.joint(2).name, "Left Knee.001/End");
}

TEST(BvhReader, WrappedFrameRows) {
    expectBase(readBvhText(withRows("1 2 3\n4 5 6\n7 8 9 10\n11 12 13 14 15 16 17\n18\n")));
    expectBase(readBvhText(withRows("1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18\n")));
}

TEST(BvhReader, ZeroThreeAndSixChannelsInAnyOrder) {
    const std::string text =
        "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 0\n"
        " JOINT B\n {\n  OFFSET 1 0 0\n  CHANNELS 3 Yrotation Zrotation Xrotation\n"
        "  JOINT C\n  {\n   OFFSET 0 1 0\n   CHANNELS 6 Zrotation Xposition Yrotation Zposition Xrotation "
        "Yposition\n"
        "   JOINT D\n   {\n    OFFSET 0 0 1\n    CHANNELS 2 Zposition Xrotation\n"
        "    End Site\n    {\n     OFFSET 0 0 0\n    }\n   }\n  }\n }\n}\n"
        "MOTION\nFrames: 1\nFrame Time: 0.04\n1 2 3 4 5 6 7 8 9 10 11\n";
    const BvhDocument doc = readBvhText(text);
    const core::Skeleton& s = doc.skeleton;
    EXPECT_TRUE(s.joint(0).channels.empty());
    EXPECT_EQ(s.joint(1).rotationOrder, core::RotationOrder::YZX);
    EXPECT_EQ(s.joint(2).channels,
              (std::vector<Channel>{Channel::Zrotation, Channel::Xposition, Channel::Yrotation,
                                    Channel::Zposition, Channel::Xrotation, Channel::Yposition}));
    EXPECT_EQ(s.joint(2).rotationOrder, core::RotationOrder::ZYX);
    EXPECT_EQ(s.joint(2).positionColumn, (std::array<int, 3>{4, 8, 6}));
    EXPECT_EQ(s.joint(3).rotationCount, 1);
    EXPECT_FALSE(s.joint(3).rotationOrder.has_value());
    EXPECT_EQ(s.channelCount(), 11);
    EXPECT_EQ(doc.motion.value(0, 10), 11.0);
}

TEST(BvhReader, SkeletonWithoutChannels) {
    const BvhDocument doc = readBvhText(
        "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 0\n}\nMOTION\nFrames: 3\nFrame Time: 0.1\n\n\n\n");
    EXPECT_EQ(doc.motion.frameCount(), 3u);
    EXPECT_EQ(doc.motion.channelCount(), 0u);
}

TEST(BvhReader, SeveralRoots) {
    const std::string text =
        "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n}\n"
        "ROOT B\n{\nOFFSET 5 0 0\nCHANNELS 1 Yrotation\nEnd Site\n{\nOFFSET 1 0 0\n}\n}\n"
        "MOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3 90\n";
    const BvhDocument doc = readBvhText(text);
    EXPECT_EQ(doc.skeleton.roots(), (std::vector<int>{0, 1}));
    EXPECT_EQ(doc.skeleton.joint(1).firstChannel, 3);
    EXPECT_EQ(doc.motion.value(0, 3), 90.0);
}

TEST(BvhReader, RepeatedEndSiteNamesStayUnique) {
    const std::string text =
        "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 0\nEnd Site\n{\nOFFSET 1 0 0\n}\nEnd Site\n{\nOFFSET 0 "
        "1 0\n}\n"
        "JOINT A/End\n{\nOFFSET 0 0 1\nCHANNELS 0\n}\n}\nMOTION\nFrames: 0\nFrame Time: 0.1\n";
    const BvhDocument doc = readBvhText(text);
    ASSERT_EQ(doc.skeleton.jointCount(), 4);
    EXPECT_EQ(doc.skeleton.joint(1).name, "A/End");
    EXPECT_EQ(doc.skeleton.joint(2).name, "A/End_2");
    EXPECT_EQ(doc.skeleton.joint(3).name, "A/End");  // a real joint keeps its name, with a warning
    ASSERT_EQ(doc.warnings.size(), 1u);
    EXPECT_NE(doc.warnings[0].find(":14: joint name \"A/End\" is used twice"), std::string::npos)
        << doc.warnings[0];
}

TEST(BvhReader, HierarchyOnlyCountsRowsWithoutValues) {
    BvhReadOptions options;
    options.hierarchyOnly = true;
    const BvhDocument doc = readBvhText(kBase, "x.bvh", options);
    EXPECT_EQ(doc.skeleton.channelCount(), 9);
    EXPECT_EQ(doc.motion.frameCount(), 2u);  // failed before: 0 (channels kept, no values)
    EXPECT_TRUE(doc.motion.values().empty());
}

TEST(BvhReader, ReadsFilesAndReportsProgress) {
    // Big enough for several progress reports (one per MiB) and for the page-release path.
    std::string text = withRows("");
    std::size_t rows = 0;
    while (text.size() < (3u << 20)) {
        text += "1.5 -2.25 3 4 5 6 7 8 9.125\n";
        ++rows;
    }
    text = replaceAll(text, "Frames: 2", "Frames: " + std::to_string(rows));
    const auto path = test::scratchDir("BvhReaderProgress") / "big.bvh";
    std::ofstream(path, std::ios::binary) << text;
    std::vector<double> fractions;
    BvhReadOptions options;
    options.progress = [&fractions](double f) {
        fractions.push_back(f);
        return true;
    };
    const BvhDocument doc = readBvhFile(path, options);
    EXPECT_EQ(doc.motion.frameCount(), rows);
    EXPECT_EQ(doc.motion.value(rows - 1, 8), 9.125);
    EXPECT_TRUE(doc.warnings.empty());
    ASSERT_GE(fractions.size(), 3u);
    for (std::size_t i = 1; i < fractions.size(); ++i) EXPECT_GE(fractions[i], fractions[i - 1]);
    EXPECT_GT(fractions.front(), 0.0);
    EXPECT_EQ(fractions.back(), 1.0);
    EXPECT_EQ(readBvhText(text).motion, doc.motion);
}

TEST(BvhReader, CancelStopsWithCancelledError) {
    std::string text = withRows("");
    for (int i = 0; i < 200000; ++i) text += "1 2 3 4 5 6 7 8 9\n";
    int calls = 0;
    BvhReadOptions options;
    options.progress = [&calls](double) {
        ++calls;
        return false;
    };
    EXPECT_THROW(readBvhText(text, "x.bvh", options), CancelledError);
    EXPECT_EQ(calls, 1);  // stopped at the first report, not at the end
    const auto path = test::scratchDir("BvhReaderCancel") / "c.bvh";
    std::ofstream(path, std::ios::binary) << text;
    EXPECT_THROW(readBvhFile(path, options), CancelledError);
}

TEST(BvhReader, MissingFileIsAnIoError) {
    EXPECT_THROW(readBvhFile(test::scratchDir("BvhReaderMissing") / "none.bvh"), IoError);
    EXPECT_THROW(readBvhFile(test::scratchDir("BvhReaderDir")), IoError);
}

}  // namespace
}  // namespace kinema::io
