// kinema record and kinema emulate as a user runs them: the software suit recorded to BVH, a capture emulated
// to a raw log and recorded back from it, and the messages of bad arguments.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include <glm/glm.hpp>

#include "io/AtomicFile.h"
#include "io/Bvh.h"
#include "io/JsonText.h"
#include "io/SuitRawLog.h"
#include "support/CliRun.h"
#include "support/TestData.h"

namespace {

using kinema::test::CliRun;
CliRun run(const std::vector<std::string>& args) { return kinema::test::runKinema(args); }

TEST(SuitRecordCli, RecordsTheEmulatedDemoGait) {
    const auto dir = kinema::test::scratchDir("SuitRecordEmulator");
    const std::string out = (dir / "demo.bvh").string();
    const CliRun r = run({"record", "--device", "emulator", "-o", out, "--seconds", "2", "--fast"});
    ASSERT_EQ(r.code, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("calibrating: stand still in the n-pose"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("recorded " + out + ": 240 frames (2 s at 120 Hz) from KEMU-0001; 0 interpolated, 0 held"),
              std::string::npos)
        << r.out;
    const kinema::io::BvhDocument doc = kinema::io::readBvhFile(out);
    EXPECT_EQ(doc.motion.frameCount(), 240u);
    EXPECT_TRUE(doc.warnings.empty());
    EXPECT_NEAR(doc.motion.frameTimeSeconds(), 1.0 / 120.0, 1e-15);
    const auto meta = kinema::io::parseJsonText(kinema::io::readWholeFile(out + ".recording.json"), "meta");
    EXPECT_TRUE(meta["complete"].get<bool>());
    EXPECT_EQ(meta["device"]["kind"].get<std::string>(), "emulator");
    EXPECT_FALSE(kinema::io::suit::readSuitRawLog(out + ".suitlog").reports.empty());
}

// Measured segment lengths replace those the height gives, in the recorded skeleton.
TEST(SuitRecordCli, MeasuredSegmentLengthsSizeTheRecordedSkeleton) {
    const auto dir = kinema::test::scratchDir("SuitRecordLengths");
    const std::string out = (dir / "measured.bvh").string();
    const CliRun r = run({"record", "--device", "emulator", "-o", out, "--seconds", "0.5", "--fast", "--height", "180",
                          "--thigh", "47.5", "--shank", "41"});
    ASSERT_EQ(r.code, 0) << r.err << r.out;
    const kinema::io::BvhDocument doc = kinema::io::readBvhFile(out);
    const auto boneLength = [&](const std::string& child) {
        for (const auto& j : doc.skeleton.joints())
            if (j.name == child) return glm::length(j.offset);
        ADD_FAILURE() << "no joint " << child;
        return 0.0;
    };
    for (const char* side : {"Left", "Right"}) {
        EXPECT_NEAR(boneLength(std::string(side) + "Leg"), 47.5, 1e-4) << side << " thigh: hip to knee";
        EXPECT_NEAR(boneLength(std::string(side) + "Foot"), 41.0, 1e-4) << side << " shank: knee to ankle";
    }
    EXPECT_EQ(run({"record", "--device", "emulator", "-o", (dir / "bad.bvh").string(), "--seconds", "1", "--thigh", "2"}).code,
              2) << "a thigh of 2 cm is refused";
}

TEST(SuitRecordCli, EmulateThenRecordTheLogBack) {
    const auto dir = kinema::test::scratchDir("SuitEmulateRecord");
    const std::string capture = (dir / "walk.bvh").string();
    ASSERT_EQ(run({"demo", "normal", "-o", capture, "--fps", "120", "--cycles", "2"}).code, 0);
    const std::string log = (dir / "walk.suitlog").string();
    const CliRun e = run({"emulate", capture, "-o", log, "--seed", "4"});
    ASSERT_EQ(e.code, 0) << e.err;
    EXPECT_NE(e.out.find("wrote " + log), std::string::npos) << e.out;
    EXPECT_NE(e.out.find("360 frames standing still"), std::string::npos) << e.out;
    const std::string out = (dir / "back.bvh").string();
    const CliRun r = run({"record", "--device", "replay:" + log, "-o", out, "--seconds", "1.5", "--fast"});
    ASSERT_EQ(r.code, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("recorded " + out + ": 180 frames"), std::string::npos) << r.out;
    EXPECT_EQ(kinema::io::readBvhFile(out).motion.frameCount(), 180u);
    // Asking for more than the log holds: it records what there is and says so.
    const CliRun longer = run({"record", "--device", "replay:" + log, "-o", out, "--seconds", "600", "--fast"});
    ASSERT_EQ(longer.code, 0) << longer.err;
    EXPECT_NE(longer.out.find("the stream ended after"), std::string::npos) << longer.out;
}

TEST(SuitRecordCli, BadArgumentsSayWhatIsWrong) {
    const auto dir = kinema::test::scratchDir("SuitRecordBad");
    const std::string out = (dir / "x.bvh").string();
    CliRun r = run({"record", "--device", "emulator", "-o", out});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--seconds is required"), std::string::npos) << r.err;
    r = run({"record", "--device", "emulator", "-o", out, "--seconds", "1", "--pose", "apose"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--pose must be npose or tpose, not \"apose\""), std::string::npos) << r.err;
    r = run({"record", "--device", "NO-SUCH-SUIT", "-o", out, "--seconds", "1"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("no suit NO-SUCH-SUIT is connected"), std::string::npos) << r.err;
    r = run({"record", "--device", "NO-SUCH-SUIT", "-o", out, "--seconds", "1", "--fast"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--fast is for --device emulator or replay:LOG"), std::string::npos) << r.err;
    const std::string notLog = (dir / "not.suitlog").string();
    kinema::io::writeFileAtomically(notLog, "HIERARCHY\n");
    r = run({"record", "--device", "replay:" + notLog, "-o", out, "--seconds", "1"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(notLog + ": offset 0: not a Kinema raw suit log"), std::string::npos) << r.err;
    r = run({"emulate", notLog});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("give either -o LOG.suitlog or --uhid"), std::string::npos) << r.err;
    r = run({"emulate", "/nonexistent/walk.bvh", "-o", out});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("/nonexistent/walk.bvh"), std::string::npos) << r.err;
}

TEST(SuitRecordCli, UhidIsRefusedInOneLineWhereThereIsNone) {
    if (std::filesystem::exists("/dev/uhid")) GTEST_SKIP() << "this machine has /dev/uhid: the refusal does not apply";
    const auto dir = kinema::test::scratchDir("SuitEmulateUhid");
    const std::string capture = (dir / "walk.bvh").string();
    ASSERT_EQ(run({"demo", "normal", "-o", capture}).code, 0);
    const CliRun r = run({"emulate", capture, "--uhid"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("--uhid needs /dev/uhid"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
