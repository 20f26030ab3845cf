// BVH writer: what it writes reads back to the same skeleton and the same doubles.

#include <gtest/gtest.h>

#include <fstream>

#include <cmath>
#include <limits>

#include "core/Error.h"
#include "io/AtomicFile.h"
#include "io/Bvh.h"
#include "support/TestData.h"

namespace kinema::io {
namespace {

const char* kText =
    "HIERARCHY\nROOT mixamorig:Hips\n{\n\tOFFSET 0 97.12 0\n"
    "\tCHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation\n"
    "\tJOINT Left Up Leg.001\n\t{\n\t\tOFFSET 1.5 -2 .25\n\t\tCHANNELS 3 Xrotation Zrotation Yrotation\n"
    "\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 -40 0\n\t\t}\n\t}\n"
    "\tJOINT NoChannels\n\t{\n\t\tOFFSET 0 1 0\n\t\tCHANNELS 0\n\t}\n}\n"
    "ROOT Second\n{\n\tOFFSET 3 0 0\n\tCHANNELS 2 Zposition Yrotation\n}\n"
    "MOTION\nFrames: 2\nFrame Time: .0083333\n"
    "0.1 97.12 -0 1.87007e-05 1E-7 +1.0 0.3 -172.442856 1e-300 5 6\n"
    "1 2 3 4 5 6 7 8 9 10 11\n";

TEST(BvhWriter, RoundTripIsExact) {
    const BvhDocument doc = readBvhText(kText);
    const std::string written = writeBvhText(doc.skeleton, doc.motion);
    const BvhDocument again = readBvhText(written);
    EXPECT_EQ(again.skeleton, doc.skeleton);
    EXPECT_EQ(again.motion, doc.motion);
    EXPECT_TRUE(again.warnings.empty());
    EXPECT_EQ(again.skeleton.joint(1).name, "Left Up Leg.001");
    EXPECT_EQ(again.skeleton.joint(3).channels.size(), 0u);
    EXPECT_EQ(again.skeleton.roots().size(), 2u);
    EXPECT_TRUE(std::signbit(again.motion.value(0, 2)));
    // A second write is byte-identical.
    EXPECT_EQ(writeBvhText(again.skeleton, again.motion), written);
}

TEST(BvhWriter, WritesShortestRoundTripNumbers) {
    const BvhDocument doc = readBvhText(kText);
    const std::string written = writeBvhText(doc.skeleton, doc.motion);
    EXPECT_NE(written.find("Frame Time: 0.0083333\n"), std::string::npos) << written;
    EXPECT_NE(written.find("0.1 97.12 -0 1.87007e-05 1e-07 1 0.3 -172.442856 1e-300 5 6\n"),
              std::string::npos)
        << written;
    EXPECT_NE(written.find("CHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation\n"),
              std::string::npos);
    EXPECT_NE(written.find("End Site\n"), std::string::npos);
    EXPECT_EQ(written.find("/End"), std::string::npos);  // the End Site's internal name is not written
}

TEST(BvhWriter, ExtremeDoublesRoundTrip) {
    core::Skeleton skeleton(std::vector<core::Joint>{[] {
        core::Joint j;
        j.name = "R";
        j.channels = {core::Channel::Xposition, core::Channel::Yposition, core::Channel::Zposition};
        return j;
    }()});
    const double values[] = {std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::denorm_min(),
                             -std::numeric_limits<double>::min(),
                             0.1 + 0.2,
                             1.0 / 3.0,
                             -123456789.123456789};
    core::Motion motion(std::vector<double>(std::begin(values), std::end(values)), 3, 1.0 / 120.0);
    const BvhDocument again = readBvhText(writeBvhText(skeleton, motion));
    EXPECT_EQ(again.motion, motion);
    EXPECT_EQ(again.skeleton, skeleton);
}

TEST(BvhWriter, WritesFilesAtomically) {
    const BvhDocument doc = readBvhText(kText);
    const auto dir = test::scratchDir("BvhWriterFile");
    const auto path = dir / "out.bvh";
    writeBvhFile(path, doc.skeleton, doc.motion);
    const BvhDocument again = readBvhFile(path);
    EXPECT_EQ(again.motion, doc.motion);
    EXPECT_EQ(again.skeleton, doc.skeleton);
    EXPECT_THROW(writeBvhFile(dir / "missing" / "out.bvh", doc.skeleton, doc.motion), IoError);
}

// Saving into a folder that does not exist says so, and names the file the user chose, not the
// temporary file written beside it.
TEST(BvhWriter, AMissingFolderIsNamedNotTheTemporaryFile) {
    const BvhDocument doc = readBvhText(kText);
    const auto dir = test::scratchDir("BvhWriterMissingFolder");
    const auto target = dir / "missing" / "out.bvh";
    try {
        writeBvhFile(target, doc.skeleton, doc.motion);
        FAIL() << "no error";
    } catch (const IoError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(target.string()), std::string::npos) << what;
        EXPECT_NE(what.find("does not exist"), std::string::npos) << what;
        EXPECT_EQ(what.find(".tmp"), std::string::npos) << what;
    }
    std::ofstream(dir / "plain") << "x";
    try {
        writeBvhFile(dir / "plain" / "out.bvh", doc.skeleton, doc.motion);
        FAIL() << "no error";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("is not a folder"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace kinema::io
