// Recording to BVH while the suit streams: rows by device sequence, gaps interpolated or held and flagged,
// the frame count patched in place, an unplug leaving a file Kinema opens, and a raw log that replays to the
// same BVH.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "core/Error.h"
#include "core/SuitBody.h"
#include "core/SuitEmulator.h"
#include "io/AtomicFile.h"
#include "io/Bvh.h"
#include "io/JsonText.h"
#include "io/SuitDemoTrack.h"
#include "io/SuitRecorder.h"
#include "io/SuitSession.h"
#include "support/TestData.h"

namespace {

namespace cs = kinema::core::suit;
namespace is = kinema::io::suit;

constexpr double kFrameTime = 1.0 / 120.0;
constexpr auto kGuard = std::chrono::seconds(60);  // only so that a broken build cannot hang CI

// The pelvis sensor turned about Z by `deg`; the solve below writes that angle into every channel.
cs::SuitFrame frameAt(std::uint64_t sequence, double deg) {
    cs::SuitFrame f;
    f.sequence = sequence;
    f.timestampUs = sequence * 8333;
    f.complete = true;
    for (auto& q : f.orientation) q = glm::angleAxis(glm::radians(deg), glm::dvec3(0, 0, 1));
    return f;
}

is::SuitRecorder::Solve angleSolve(std::size_t channels) {
    return [channels](const cs::SuitFrame& f, double* row) {
        const double deg = glm::degrees(2.0 * std::atan2(f.orientation[0].z, f.orientation[0].w));
        for (std::size_t c = 0; c < channels; ++c) row[c] = deg;
    };
}

TEST(SuitRecorder, ShortGapsAreInterpolatedLongOnesHeldAndBothFlagged) {
    const auto dir = kinema::test::scratchDir("SuitRecorderGaps");
    const kinema::core::Skeleton skeleton = cs::makeSuitSkeleton(175.0);
    const auto channels = static_cast<std::size_t>(skeleton.channelCount());
    is::SuitRecorder rec(dir / "gaps.bvh", skeleton, kFrameTime, angleSolve(channels), {});
    const std::uint64_t first = 1000;
    // Rows 0..9 received; 10..39 missing (30 frames = 0.25 s: interpolated); 40..49 received; 50..80
    // missing (31 frames: held); 81..89 received; then an old frame again (dropped).
    for (std::uint64_t k = 0; k < 90; ++k)
        if (k < 10 || (k >= 40 && k < 50) || k >= 81) {
            ASSERT_NE(rec.addFrame(frameAt(first + k, static_cast<double>(k)), 1, 0), nullptr);
        }
    EXPECT_EQ(rec.addFrame(frameAt(first + 5, 5.0), 1, 0), nullptr);
    EXPECT_EQ(rec.droppedFrames(), 1u);
    EXPECT_EQ(rec.rows(), 90u) << "later frames keep their place";
    const is::RowRanges interpolated{{10, 39}}, held{{50, 80}};
    EXPECT_EQ(rec.flagged(is::RowFlag::Interpolated), interpolated);
    EXPECT_EQ(rec.flagged(is::RowFlag::Held), held);
    rec.finish({});

    const kinema::io::BvhDocument doc = kinema::io::readBvhFile(dir / "gaps.bvh");
    EXPECT_TRUE(doc.warnings.empty()) << doc.warnings.front();
    ASSERT_EQ(doc.motion.frameCount(), 90u);
    EXPECT_EQ(doc.declaredFrames, 90u);
    EXPECT_EQ(doc.skeleton.channelCount(), skeleton.channelCount());
    EXPECT_NEAR(doc.motion.frameTimeSeconds(), kFrameTime, 1e-15);
    for (std::size_t k = 0; k < 90; ++k) {
        const double expected = k <= 80 && k >= 50 ? 49.0 : static_cast<double>(k);  // slerp of a turn about one axis is linear
        EXPECT_NEAR(doc.motion.value(k, 5), expected, 1e-9) << "row " << k;
    }
    const auto meta = kinema::io::parseJsonText(kinema::io::readWholeFile(dir / "gaps.bvh.recording.json"), "meta");
    EXPECT_TRUE(meta["complete"].get<bool>());
    EXPECT_EQ(meta["frames"].get<int>(), 90);
    EXPECT_EQ(meta["first_sequence"].get<int>(), 1000);
    EXPECT_EQ(meta["flagged"]["interpolated"].dump(), "[[10,39]]");
    EXPECT_EQ(meta["flagged"]["held"].dump(), "[[50,80]]");
    EXPECT_EQ(meta["raw_log"].get<std::string>(), "gaps.bvh.suitlog");
}

TEST(SuitRecorder, TheFrameCountIsPatchedInPlaceWhileRecording) {
    const auto dir = kinema::test::scratchDir("SuitRecorderPatch");
    const kinema::core::Skeleton skeleton = cs::makeSuitSkeleton(175.0);
    const auto channels = static_cast<std::size_t>(skeleton.channelCount());
    is::SuitRecorder rec(dir / "p.bvh", skeleton, kFrameTime, angleSolve(channels), {});
    EXPECT_EQ(kinema::io::readBvhFile(dir / "p.bvh").motion.frameCount(), 0u) << "a header alone opens";
    for (std::uint64_t k = 0; k < 70; ++k) rec.addFrame(frameAt(k, 1.0), 1, 0);
    EXPECT_EQ(rec.rowsOnDisk(), 60u) << "half a second of rows";
    // What a crash now would leave: the count says 60; every row flushed before it is there.
    const kinema::io::BvhDocument early = kinema::io::readBvhFile(dir / "p.bvh");
    EXPECT_EQ(early.declaredFrames, 60u);
    EXPECT_GE(early.motion.frameCount(), 60u);
    rec.checkpoint();
    const kinema::io::BvhDocument now = kinema::io::readBvhFile(dir / "p.bvh");
    EXPECT_EQ(now.declaredFrames, 70u);
    EXPECT_EQ(now.motion.frameCount(), 70u);
    EXPECT_TRUE(now.warnings.empty());
    const std::string text = kinema::io::readWholeFile(dir / "p.bvh");
    EXPECT_NE(text.find("\nFrames: 70          \nFrame Time: "), std::string::npos) << "a fixed-width field";
}

TEST(SuitRecorder, TheReaderOpensADeclaredCountLargerThanTheRows) {
    // Not what the recorder leaves (its count never runs ahead of the rows), but a reader of a cut file
    // must cope: all rows load, with the reader's warning.
    const auto dir = kinema::test::scratchDir("SuitRecorderReader");
    const kinema::core::Skeleton skeleton = cs::makeSuitSkeleton(175.0);
    const auto channels = static_cast<std::size_t>(skeleton.channelCount());
    {
        is::SuitRecorder rec(dir / "r.bvh", skeleton, kFrameTime, angleSolve(channels), {});
        for (std::uint64_t k = 0; k < 10; ++k) rec.addFrame(frameAt(k, 1.0), 1, 0);
        rec.finish({});
    }
    std::string text = kinema::io::readWholeFile(dir / "r.bvh");
    text.replace(text.find("Frames: 10  "), 12, "Frames: 12  ");
    text.resize(text.size() - 20);  // and the last row cut in half
    kinema::io::writeFileAtomically(dir / "r.bvh", text);
    const kinema::io::BvhDocument doc = kinema::io::readBvhFile(dir / "r.bvh");
    EXPECT_EQ(doc.motion.frameCount(), 9u);
    ASSERT_EQ(doc.warnings.size(), 2u);
    EXPECT_NE(doc.warnings[0].find("it was dropped"), std::string::npos) << doc.warnings[0];
    EXPECT_NE(doc.warnings[1].find("declares Frames: 12 but has 9 complete frame rows; all 9 were loaded"),
              std::string::npos)
        << doc.warnings[1];
}

// The demo gait worn by an emulated suit, read as fast as the session takes it.
cs::SensorTrack demo() {
    cs::MountingOptions m;
    m.calibrationSeconds = 2.0;
    m.seed = 3;
    return is::demoSensorTrack(m);
}

is::SessionOptions fastSession(const std::string& kind) {
    is::SessionOptions o;
    o.deviceKind = kind;
    o.acquisition.reconnectEveryMs = 1;
    o.acquisition.waitWhenFull = true;  // read as fast as taken: the same frames every time
    return o;
}

template <class Done>
void waitFor(const is::SuitSession& s, Done done) {
    const auto until = std::chrono::steady_clock::now() + kGuard;
    while (!done(s.status()) && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

TEST(SuitRecorder, AnUnplugMidRecordingLeavesABvhWithEveryFrameReceived) {
    const auto dir = kinema::test::scratchDir("SuitRecorderUnplug");
    const cs::SensorTrack track = demo();
    int opens = 0;
    is::SuitSession session(
        [&]() -> std::unique_ptr<is::SuitTransport> {
            if (++opens > 1) return nullptr;  // unplugged for good
            cs::EmulatorOptions o;
            o.impairments.disconnectAfterSeconds = 4.0;
            return is::openEmulatedSuit(cs::SuitEmulator(track, o), false);
        },
        fastSession("emulator"));
    session.calibrate({cs::CalibrationPose::NPose, 1.0, 0.0, 3.0});
    session.startRecording({dir / "walk.bvh", 0});
    session.start();
    waitFor(session, [&](const is::SessionStatus& st) {
        return st.state == is::SessionState::Disconnected && st.framesTaken == session.counters().frames &&
               kinema::io::readBvhFile(dir / "walk.bvh").declaredFrames == st.recordedFrames;
    });
    const is::SessionStatus st = session.status();
    ASSERT_EQ(st.state, is::SessionState::Disconnected);
    EXPECT_TRUE(st.recording);
    // The recording is still open (no finish): this is the file an unplug and a crash now would leave.
    const kinema::io::BvhDocument doc = kinema::io::readBvhFile(dir / "walk.bvh");
    EXPECT_TRUE(doc.warnings.empty());
    const std::uint64_t received = session.counters().frames;
    EXPECT_EQ(doc.motion.frameCount(), st.recordedFrames);
    EXPECT_GT(doc.motion.frameCount(), 300u);
    EXPECT_LE(doc.motion.frameCount(), received) << "calibration frames come before the first row";
    EXPECT_GE(doc.motion.frameCount(), received - 121) << "every frame after the second of calibration";
    session.stop();
    const auto meta = kinema::io::parseJsonText(kinema::io::readWholeFile(dir / "walk.bvh.recording.json"), "meta");
    EXPECT_TRUE(meta["complete"].get<bool>());
    EXPECT_EQ(meta["frames"].get<std::size_t>(), doc.motion.frameCount());
    EXPECT_EQ(meta["device"]["serial"].get<std::string>(), "KEMU-0001");
    EXPECT_EQ(meta["calibration"]["pose"].get<std::string>(), "n-pose");
}

TEST(SuitRecorder, TheRawLogReplaysToTheSameBvh) {
    const auto dir = kinema::test::scratchDir("SuitRecorderReplay");
    const cs::SensorTrack track = demo();
    const auto record = [&](is::SuitAcquisition::Opener opener, const std::filesystem::path& out, const std::string& kind) {
        is::SuitSession session(std::move(opener), fastSession(kind));
        session.calibrate({cs::CalibrationPose::NPose, 1.0, 0.5, 3.0});
        session.startRecording({out, 360});
        session.start();
        waitFor(session, [](const is::SessionStatus& st) { return st.recordingsFinished == 1; });
        session.stop();
        return session.status();
    };
    const is::SessionStatus live = record(
        [&] { return is::openEmulatedSuit(cs::SuitEmulator(track, {}), false); }, dir / "live.bvh", "emulator");
    ASSERT_EQ(live.recordingsFinished, 1u) << live.message;
    bool opened = false;
    const is::SessionStatus replayed = record(
        [&]() -> std::unique_ptr<is::SuitTransport> {
            if (std::exchange(opened, true)) return nullptr;
            return is::openReplay(dir / "live.bvh.suitlog", false);
        },
        dir / "replayed.bvh", "replay");
    ASSERT_EQ(replayed.recordingsFinished, 1u) << replayed.message;
    const std::string a = kinema::io::readWholeFile(dir / "live.bvh");
    const std::string b = kinema::io::readWholeFile(dir / "replayed.bvh");
    EXPECT_EQ(kinema::io::readBvhFile(dir / "live.bvh").motion.frameCount(), 360u);
    EXPECT_TRUE(a == b) << "the replay gives the same file, byte for byte";
    const auto meta = kinema::io::parseJsonText(kinema::io::readWholeFile(dir / "replayed.bvh.recording.json"), "meta");
    EXPECT_EQ(meta["device"]["serial"].get<std::string>(), "KEMU-0001") << "from the logged DEVICE_INFO";
    EXPECT_EQ(meta["device"]["kind"].get<std::string>(), "replay");
}

}  // namespace

// A producer that never lets the ring empty (the emulator read as fast as it is taken, as `kinema record
// --fast` and the benchmark do) once kept the consumer draining forever: stop() returned only when the
// producer happened to fall behind (81 s in one benchmark run, with 25 million frames taken after it). The
// consumer now takes at most a ring's worth of frames a pass, so stop() is heard within a few passes.
TEST(SuitRecorder, StopIsHeardWhileAFastSuitKeepsTheRingFull) {
    const cs::SensorTrack track = demo();
    is::SessionOptions o = fastSession("emulator");
    o.acquisition.frameRingCapacity = 64;
    o.acquisition.keepRawReports = false;
    is::SuitSession session([&] { return is::openEmulatedSuit(cs::SuitEmulator(track, {}), false); }, o);
    session.calibrate({cs::CalibrationPose::NPose, 1.0, 0.0, 3.0});
    session.start();
    waitFor(session, [](const is::SessionStatus& st) { return st.calibrated && st.framesTaken > 2000; });
    ASSERT_TRUE(session.status().calibrated);
    const std::uint64_t before = session.status().framesTaken;
    session.stop();
    const std::uint64_t after = session.status().framesTaken;
    // The frames of the pass under way, then the ring's and the assembler's rest after the producer stopped.
    EXPECT_LE(after - before, 4u * o.acquisition.frameRingCapacity) << "frames taken after stop() was asked";
}
