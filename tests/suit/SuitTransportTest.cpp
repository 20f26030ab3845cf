// The emulated and replayed suit transports, and the raw report log they are written to and read from.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/Error.h"
#include "core/SuitEmulator.h"
#include "io/SuitRawLog.h"
#include "io/SuitTransport.h"
#include "support/TestData.h"

namespace {

namespace cs = kinema::core::suit;
namespace is = kinema::io::suit;

cs::SensorTrack turningTrack(std::size_t frames) {
    std::vector<std::array<glm::dquat, cs::kSensorCount>> f(frames);
    for (std::size_t i = 0; i < frames; ++i)
        for (int s = 0; s < cs::kSensorCount; ++s)
            f[i][static_cast<std::size_t>(s)] = glm::angleAxis(0.01 * static_cast<double>(i) + 0.1 * s, glm::dvec3(0, 0, 1));
    return cs::fullSuitTrack(1.0 / 120.0, std::move(f));
}

cs::SuitEmulator emulator(double disconnectAfter = -1, int rateHz = 120) {
    cs::EmulatorOptions o;
    o.rateHz = rateHz;
    o.serial = "KEMU-0007";
    o.impairments.disconnectAfterSeconds = disconnectAfter;
    return cs::SuitEmulator(turningTrack(240), o);
}

// Reads reports until `frames` chunk-complete frames (3 chunks each) were seen; returns every report read.
std::vector<cs::Report> readFrames(is::SuitTransport& t, std::size_t frames) {
    std::vector<cs::Report> out;
    std::size_t chunks = 0;
    cs::Report r{};
    for (int guard = 0; chunks < frames * cs::kChunksPerFrame && guard < 1'000'000; ++guard) {
        const int n = t.read(r.data(), r.size(), 5);
        if (n < 0) break;
        if (n == 0) continue;
        EXPECT_EQ(n, 64);
        out.push_back(r);
        if (r[0] == static_cast<std::uint8_t>(cs::ReportId::FrameChunk)) ++chunks;
    }
    return out;
}

TEST(SuitTransport, EmulatedSuitStreamsEveryChunkInOrderAsFastAsRead) {
    auto t = is::openEmulatedSuit(emulator(), false);
    EXPECT_EQ(t->info().kind, is::SuitDeviceInfo::Kind::Emulator);
    EXPECT_EQ(t->info().serial, "KEMU-0007");
    const std::vector<cs::Report> reports = readFrames(*t, 600);  // 5 s of a 120 Hz suit
    std::size_t chunks = 0, statuses = 0;
    int expectedSequence = -1;
    for (const cs::Report& r : reports) {
        if (r[0] == static_cast<std::uint8_t>(cs::ReportId::Status)) {
            ++statuses;
            continue;
        }
        cs::FrameChunk c;
        ASSERT_EQ(cs::decodeChunk(r.data(), r.size(), c), cs::DecodeError::None);
        EXPECT_EQ(c.chunkIndex, static_cast<int>(chunks % 3));
        if (c.chunkIndex == 0) {
            if (expectedSequence >= 0) {
                EXPECT_EQ(c.sequence, static_cast<std::uint16_t>(expectedSequence));
            }
            expectedSequence = (c.sequence + 1) & 0xFFFF;
        }
        ++chunks;
    }
    EXPECT_EQ(chunks, 1800u);
    EXPECT_GE(statuses, 5u) << "a status report every simulated second";
    EXPECT_LE(statuses, 6u);
}

TEST(SuitTransport, EmulatedFeaturesAnswerAndAnUnknownOneStalls) {
    auto t = is::openEmulatedSuit(emulator(), false);
    cs::Report r{};
    ASSERT_EQ(t->getFeature(static_cast<std::uint8_t>(cs::ReportId::DeviceInfo), r.data(), r.size()), 64);
    cs::DeviceInfo info;
    ASSERT_EQ(cs::decodeDeviceInfo(r.data(), r.size(), info), cs::DecodeError::None);
    EXPECT_EQ(info.serial, "KEMU-0007");
    EXPECT_EQ(t->getFeature(0x7E, r.data(), r.size()), -1);
    EXPECT_NE(t->lastError().find("stalled"), std::string::npos) << t->lastError();
    const cs::Report stop = cs::encodeStreamControl({cs::StreamCommand::Stop, 0, false});
    EXPECT_EQ(t->sendFeature(stop.data(), stop.size()), 64);
    // Stopped: a read of a simulated second brings status reports only.
    for (int i = 0; i < 400; ++i) {
        const int n = t->read(r.data(), r.size(), 5);
        ASSERT_GE(n, 0);
        if (n > 0) {
            EXPECT_EQ(r[0], static_cast<std::uint8_t>(cs::ReportId::Status));
        }
    }
}

TEST(SuitTransport, EmulatedUnplugReadsAsDisconnected) {
    auto t = is::openEmulatedSuit(emulator(0.5), false);
    cs::Report r{};
    int n = 0, reports = 0;
    for (int guard = 0; guard < 100000 && (n = t->read(r.data(), r.size(), 5)) >= 0; ++guard) reports += n > 0;
    EXPECT_EQ(n, -1);
    EXPECT_NE(t->lastError().find("unplugged"), std::string::npos) << t->lastError();
    EXPECT_GE(reports, 3 * 59) << "half a second of 120 Hz frames before the unplug";
    EXPECT_EQ(t->read(r.data(), r.size(), 5), -1) << "gone stays gone";
}

TEST(SuitTransport, EmulatedRealTimeWaitsForTheClock) {
    // 1 Hz: the first frame is due at once, the next a second later, so a read that may not wait finds none.
    auto t = is::openEmulatedSuit(emulator(-1, 1), true);
    cs::Report r{};
    int got = 0;
    for (int i = 0; i < 1000 && got < 3 + 1; ++i) got += t->read(r.data(), r.size(), 5) > 0;
    EXPECT_EQ(got, 4) << "three chunks and a status report at time 0";
    EXPECT_EQ(t->read(r.data(), r.size(), 0), 0);
}

TEST(SuitTransport, ReplayGivesBackTheLoggedBytesAndFeatures) {
    auto source = is::openEmulatedSuit(emulator(), false);
    std::vector<is::RawReport> logged;
    is::RawReport info;
    ASSERT_EQ(source->getFeature(0x10, info.bytes.data(), info.bytes.size()), 64);
    logged.push_back(info);
    std::uint64_t t = 0;
    for (const cs::Report& r : readFrames(*source, 120)) logged.push_back({t += 2778, r});
    const auto path = kinema::test::scratchDir("SuitReplayBytes") / "s.suitlog";
    is::writeSuitRawLogFile(path, logged, 1'700'000'000'000'000);

    const is::RawLogContent back = is::readSuitRawLog(path);
    EXPECT_EQ(back.startedUnixUs, 1'700'000'000'000'000u);
    ASSERT_EQ(back.reports.size(), logged.size());
    EXPECT_TRUE(back.warnings.empty());

    auto replay = is::openReplay(path, false);
    EXPECT_EQ(replay->info().kind, is::SuitDeviceInfo::Kind::Replay);
    EXPECT_EQ(replay->info().serial, "KEMU-0007") << "from the logged DEVICE_INFO";
    cs::Report r{};
    ASSERT_EQ(replay->getFeature(0x10, r.data(), r.size()), 64);
    EXPECT_EQ(r, info.bytes);
    EXPECT_EQ(replay->getFeature(0x12, r.data(), r.size()), -1) << "not in the log";
    for (std::size_t i = 1; i < logged.size(); ++i) {
        ASSERT_EQ(replay->read(r.data(), r.size(), 5), 64);
        ASSERT_EQ(r, logged[i].bytes) << i;
    }
    EXPECT_EQ(replay->read(r.data(), r.size(), 5), -1);
    EXPECT_NE(replay->lastError().find("the log ended"), std::string::npos) << replay->lastError();
}

TEST(SuitRawLog, TruncatedTailIsDroppedAndSaid) {
    const auto dir = kinema::test::scratchDir("SuitRawLogTruncated");
    std::vector<is::RawReport> reports(5);
    for (std::size_t i = 0; i < reports.size(); ++i) {
        reports[i].hostTimeUs = 1000 * i;
        reports[i].bytes.fill(static_cast<std::uint8_t>(i + 1));
    }
    const auto path = dir / "cut.suitlog";
    is::writeSuitRawLogFile(path, reports);
    std::filesystem::resize_file(path, is::kRawLogHeaderSize + 4 * is::kRawLogRecordSize + 30);
    const is::RawLogContent back = is::readSuitRawLog(path);
    ASSERT_EQ(back.reports.size(), 4u);
    EXPECT_EQ(back.reports[3].hostTimeUs, 3000u);
    EXPECT_EQ(back.reports[3].bytes[10], 4);
    ASSERT_EQ(back.warnings.size(), 1u);
    const std::string offset = "offset " + std::to_string(is::kRawLogHeaderSize + 4 * is::kRawLogRecordSize);
    EXPECT_NE(back.warnings[0].find(path.string() + ": " + offset + ": the last record has 30 of 72 bytes"),
              std::string::npos)
        << back.warnings[0];
    EXPECT_NE(is::openReplay(path, false)->lastError().find("cut short"), std::string::npos);
}

TEST(SuitRawLog, WriterStoresTimesFromItsFirstReport) {
    const auto path = kinema::test::scratchDir("SuitRawLogWriter") / "w.suitlog";
    {
        is::SuitRawLogWriter w(path, 42);
        is::RawReport r;
        r.hostTimeUs = 5'000'000;
        w.append(r);
        r.hostTimeUs = 5'008'333;
        r.bytes[0] = 0x01;
        w.append(r);
        w.close();
        EXPECT_THROW(w.append(r), kinema::IoError);
    }
    const is::RawLogContent back = is::readSuitRawLog(path);
    ASSERT_EQ(back.reports.size(), 2u);
    EXPECT_EQ(back.startedUnixUs, 42u);
    EXPECT_EQ(back.reports[0].hostTimeUs, 0u);
    EXPECT_EQ(back.reports[1].hostTimeUs, 8333u);
    EXPECT_EQ(back.reports[1].bytes[0], 0x01);
}

TEST(SuitRawLog, ErrorsNameTheFileAndTheOffset) {
    const auto dir = kinema::test::scratchDir("SuitRawLogErrors");
    const auto notLog = dir / "walk.bvh";
    std::ofstream(notLog) << "HIERARCHY\nROOT Hips\n{\n}\n";
    try {
        is::readSuitRawLog(notLog);
        FAIL() << "a BVH is not a raw log";
    } catch (const kinema::Error& e) {
        EXPECT_NE(std::string(e.what()).find(notLog.string() + ": offset 0: not a Kinema raw suit log"), std::string::npos)
            << e.what();
    }
    const auto future = dir / "v2.suitlog";
    is::writeSuitRawLogFile(future, {});
    {
        std::fstream f(future, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(8);
        f.put(2);
    }
    try {
        is::openReplay(future, false);
        FAIL() << "version 2 is refused";
    } catch (const kinema::Error& e) {
        EXPECT_NE(std::string(e.what()).find(future.string() + ": offset 8: raw log version 2 is not supported"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(is::readSuitRawLog(dir / "missing.suitlog"), kinema::IoError);
}

}  // namespace
