// The software suit: its feature reports (an unknown one stalls), streaming control and rate (resampled by
// slerp), status reports, the test pattern, each seeded impairment doing exactly what it says (checked
// through the assembler against the emulator's own tally), disconnect and reconnect, the sequence and
// timestamp wraps, and ten simulated minutes at 120 Hz and 1000 Hz with no frame lost.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/Error.h"
#include "core/SuitEmulator.h"
#include "core/SuitFrames.h"

namespace kinema::core::suit {
namespace {

constexpr std::uint64_t kSecond = 1000000;
constexpr std::uint64_t kPollUs = 10000;  // the host reads every 10 ms

glm::dquat truth(std::size_t frame, int sensor) {
    const double t = static_cast<double>(frame) / 120.0;
    const glm::dvec3 axis = glm::normalize(glm::dvec3(1.0 + sensor % 3, 0.5 * sensor - 3.0, 2.0));
    return glm::angleAxis(glm::radians(40.0 * std::sin(2.0 * M_PI * 0.7 * t) + 7.0 * sensor), axis);
}

// Two seconds at 120 Hz of every sensor swinging about its own axis.
SensorTrack swingTrack(bool loop = true, std::size_t frames = 240) {
    std::vector<std::array<glm::dquat, kSensorCount>> f(frames);
    for (std::size_t n = 0; n < frames; ++n)
        for (int s = 0; s < kSensorCount; ++s) f[n][static_cast<std::size_t>(s)] = truth(n, s);
    return fullSuitTrack(1.0 / 120.0, std::move(f), loop);
}

double angleDeg(const glm::dquat& a, const glm::dquat& b) {
    return glm::degrees(2.0 * std::acos(std::min(1.0, std::abs(glm::dot(a, b)))));
}

// Polls every 10 ms from `fromUs`, and at `toUs` last, and feeds everything to the assembler (when given) and `all`.
void run(SuitEmulator& e, std::uint64_t fromUs, std::uint64_t toUs, FrameAssembler* a, std::vector<Report>* all = nullptr) {
    std::vector<Report> out;
    for (std::uint64_t t = fromUs;; t = std::min(t + kPollUs, toUs)) {
        out.clear();
        if (!e.poll(t, out)) return;
        for (const Report& r : out) {
            if (a) a->pushReport(r.data(), r.size());
            if (all) all->push_back(r);
        }
        if (t == toUs) return;
    }
}

std::vector<FrameChunk> chunksOf(const std::vector<Report>& reports) {
    std::vector<FrameChunk> chunks;
    for (const Report& r : reports) {
        FrameChunk c;
        if (r[0] == 0x01 && decodeChunk(r.data(), r.size(), c) == DecodeError::None) chunks.push_back(c);
    }
    return chunks;
}

struct Frames {
    std::vector<SuitFrame> list;
    FrameAssembler assembler{[this](const SuitFrame& f) { list.push_back(f); }};
};

TEST(SuitEmulator, AnswersEveryFeatureReportAndStallsOnUnknownOnes) {
    EmulatorOptions o;
    o.serial = "KEMU-TEST";
    o.firstTimestampUs = 5000;
    SuitEmulator e(swingTrack(), o);
    Report r{};
    ASSERT_EQ(e.getFeature(0x10, r), 64);
    DeviceInfo info;
    ASSERT_EQ(decodeDeviceInfo(r.data(), r.size(), info), DecodeError::None);
    EXPECT_EQ(info.serial, "KEMU-TEST");
    EXPECT_EQ(info.sensorCount, 17);
    EXPECT_EQ(info.maxRateHz, kEmulatorMaxRateHz);
    EXPECT_EQ(info.sensorToSegment, identitySensorMap());

    std::vector<Report> out;
    ASSERT_TRUE(e.poll(3 * kSecond + 250, out));
    ASSERT_EQ(e.getFeature(0x14, r), 64);
    TimeSync sync;
    ASSERT_EQ(decodeTimeSync(r.data(), r.size(), sync), DecodeError::None);
    EXPECT_EQ(sync.deviceTimeUs, 5000 + 3 * kSecond + 250);

    ASSERT_EQ(e.getFeature(0x12, r), 64);
    DeviceStatus ds;
    ASSERT_EQ(decodeDeviceStatus(r.data(), r.size(), ds), DecodeError::None);
    EXPECT_TRUE(ds.streaming);
    EXPECT_EQ(ds.rateHz, 120);
    EXPECT_EQ(ds.framesSent, e.framesSent());
    EXPECT_EQ(ds.nextSequence, e.framesSent());
    EXPECT_EQ(ds.status.sequence, 4);  // status reports at 0, 1, 2, 3 s went out
    EXPECT_EQ(ds.status.sensorPresentMask, kAllSensorsMask);

    SensorMap map{identitySensorMap()};
    map.sensorToSegment[2] = kUnassignedSegment;
    Report m = encodeSensorMap(map);
    EXPECT_EQ(e.setFeature(m.data(), m.size()), 64);
    ASSERT_EQ(e.getFeature(0x13, r), 64);
    SensorMap back;
    ASSERT_EQ(decodeSensorMap(r.data(), r.size(), back), DecodeError::None);
    EXPECT_EQ(back.sensorToSegment, map.sensorToSegment);
    ASSERT_EQ(e.getFeature(0x10, r), 64);
    ASSERT_EQ(decodeDeviceInfo(r.data(), r.size(), info), DecodeError::None);
    EXPECT_EQ(info.sensorToSegment[2], kUnassignedSegment);

    Report c = encodeCommand(DeviceCommand{DeviceCommand::IdentifySensor, 9});
    EXPECT_EQ(e.setFeature(c.data(), c.size()), 64);
    EXPECT_EQ(e.identifiedSensor(), 9);
    c = encodeCommand(DeviceCommand{DeviceCommand::GyroBiasCalibration, DeviceCommand::kAllSensors});
    EXPECT_EQ(e.setFeature(c.data(), c.size()), 64);
    EXPECT_EQ(e.gyroBiasCalibrations(), 1);

    // Stalls: unknown IDs, the set-only command, input reports, get-only features set, a bad CRC.
    EXPECT_EQ(e.getFeature(0x42, r), -1);
    EXPECT_EQ(e.getFeature(0x15, r), -1);
    EXPECT_EQ(e.getFeature(0x01, r), -1);
    Report unknown = encodeTimeSync(TimeSync{});
    unknown[0] = 0x42;
    sealReport(unknown);
    EXPECT_EQ(e.setFeature(unknown.data(), unknown.size()), -1);
    const Report infoReport = encodeDeviceInfo(info);
    EXPECT_EQ(e.setFeature(infoReport.data(), infoReport.size()), -1);
    const Report sync2 = encodeTimeSync(TimeSync{1});
    EXPECT_EQ(e.setFeature(sync2.data(), sync2.size()), -1);
    c[62] ^= 1;
    EXPECT_EQ(e.setFeature(c.data(), c.size()), -1);
    EXPECT_EQ(e.gyroBiasCalibrations(), 1);
    const Report tooFast = encodeStreamControl(StreamControl{StreamCommand::Start, kEmulatorMaxRateHz + 1, false});
    EXPECT_EQ(e.setFeature(tooFast.data(), tooFast.size()), -1);
    EXPECT_EQ(e.setFeature(c.data(), 63), -1);
    EXPECT_EQ(e.rateHz(), 120);
}

TEST(SuitEmulator, StartStopAndRestart) {
    EmulatorOptions o;
    o.startStreaming = false;
    SuitEmulator e(swingTrack(), o);
    std::vector<Report> all;
    run(e, 0, kSecond / 2, nullptr, &all);
    EXPECT_EQ(all.size(), 1u);  // the status report at 0 only
    EXPECT_EQ(all[0][0], 0x02);
    Report r{};
    ASSERT_EQ(e.getFeature(0x11, r), 64);
    StreamControl sc;
    ASSERT_EQ(decodeStreamControl(r.data(), r.size(), sc), DecodeError::None);
    EXPECT_EQ(sc.command, StreamCommand::Stop);

    const Report start = encodeStreamControl(StreamControl{StreamCommand::Start, 0, false});
    ASSERT_EQ(e.setFeature(start.data(), start.size()), 64);
    EXPECT_TRUE(e.isStreaming());
    all.clear();
    run(e, kSecond / 2, kSecond / 2 + kSecond / 12 - 1, nullptr, &all);  // 10 frames of 120 Hz
    std::vector<FrameChunk> chunks = chunksOf(all);
    ASSERT_EQ(chunks.size(), 30u);
    EXPECT_LT(angleDeg(chunks[0].samples[0].orientation, truth(0, 0)), 0.01);  // the track from its start
    EXPECT_LT(angleDeg(chunks[29].samples[0].orientation, truth(9, 12)), 0.01);

    const Report stop = encodeStreamControl(StreamControl{StreamCommand::Stop, 0, false});
    ASSERT_EQ(e.setFeature(stop.data(), stop.size()), 64);
    all.clear();
    run(e, kSecond / 2 + kSecond / 12, kSecond - 1, nullptr, &all);
    EXPECT_TRUE(chunksOf(all).empty());
    // Start again: the track resumes at frame 10, the sequence goes on.
    ASSERT_EQ(e.setFeature(start.data(), start.size()), 64);
    all.clear();
    run(e, kSecond, kSecond, nullptr, &all);
    chunks = chunksOf(all);
    ASSERT_FALSE(chunks.empty());
    EXPECT_EQ(chunks[0].sequence, 10);
    EXPECT_LT(angleDeg(chunks[0].samples[0].orientation, truth(10, 0)), 0.01);
    // Restart: the track from its start again, the sequence still goes on.
    const Report restart = encodeStreamControl(StreamControl{StreamCommand::Restart, 0, false});
    ASSERT_EQ(e.setFeature(restart.data(), restart.size()), 64);
    all.clear();
    run(e, kSecond + kPollUs, kSecond + kPollUs, nullptr, &all);
    chunks = chunksOf(all);
    ASSERT_FALSE(chunks.empty());
    EXPECT_EQ(chunks[0].sequence, 11);
    EXPECT_LT(angleDeg(chunks[0].samples[1].orientation, truth(0, 1)), 0.01);
}

TEST(SuitEmulator, RateResamplesTheTrackByTime) {
    EmulatorOptions o;
    o.rateHz = 240;
    SuitEmulator e(swingTrack(), o);
    Frames got;
    run(e, 0, kSecond - 1, &got.assembler);
    got.assembler.flush();
    ASSERT_EQ(got.list.size(), 240u);
    for (std::size_t n = 0; n < got.list.size(); ++n) {
        const SuitFrame& f = got.list[n];
        EXPECT_EQ(f.timestampUs, n * kSecond / 240) << n;
        const glm::dquat expected = n % 2 == 0 ? truth(n / 2, 4)
                                               : glm::slerp(truth(n / 2, 4), truth(n / 2 + 1, 4), 0.5);
        EXPECT_LT(angleDeg(f.orientation[4], expected), 0.01) << n;
    }
    // A rate change while streaming: no gap in the sequence, the new spacing from the next frame on.
    const Report faster = encodeStreamControl(StreamControl{StreamCommand::Start, 1000, false});
    ASSERT_EQ(e.setFeature(faster.data(), faster.size()), 64);
    EXPECT_EQ(e.rateHz(), 1000);
    run(e, kSecond, 2 * kSecond - 1, &got.assembler);
    got.assembler.flush();
    EXPECT_EQ(got.list.size(), 240u + 1000u);
    EXPECT_EQ(got.list[240].timestampUs, kSecond);
    EXPECT_EQ(got.list[241].timestampUs, kSecond + 1000);
    EXPECT_EQ(got.assembler.counters().missingFrames, 0u);
    // The track keeps its pace: 1 s at 240 Hz then 0.5 s at 1000 Hz is track time 1.5 s (frame 180).
    EXPECT_LT(angleDeg(got.list[240 + 500].orientation[7], truth(180, 7)), 0.01);
}

TEST(SuitEmulator, StatusOnceASecondAndTheTestPattern) {
    EmulatorOptions o;
    o.impairments.absentSensors = {3};
    SuitEmulator e(swingTrack(), o);
    const Report pattern = encodeStreamControl(StreamControl{StreamCommand::Restart, 100, true});
    ASSERT_EQ(e.setFeature(pattern.data(), pattern.size()), 64);
    EXPECT_TRUE(e.testPattern());
    Frames got;
    run(e, 0, 10 * kSecond + kSecond / 2, &got.assembler);
    got.assembler.flush();
    EXPECT_EQ(got.assembler.counters().statusReports, 11u);
    EXPECT_EQ(e.counters().statusSent, 11u);
    ASSERT_TRUE(got.assembler.lastStatus().has_value());
    EXPECT_EQ(got.assembler.lastStatus()->sequence, 10);
    EXPECT_EQ(got.assembler.lastStatus()->sensorPresentMask, kAllSensorsMask & ~(1u << 3));
    ASSERT_EQ(got.list.size(), 1051u);  // 0 .. 10.5 s at 100 Hz
    const SuitFrame& f = got.list[250];  // 2.5 s
    for (int s = 0; s < kSensorCount; ++s) {
        const auto i = static_cast<std::size_t>(s);
        if (s == 3) {
            EXPECT_EQ(f.status[i], status::kAbsent);
            continue;
        }
        glm::dvec3 axis(0.0);
        axis[s % 3] = 1.0;
        const glm::dquat expected = glm::angleAxis(glm::radians(kTestPatternDegPerSecond * (s + 1) * 2.5), axis);
        EXPECT_LT(angleDeg(f.orientation[i], expected), 0.01) << s;
    }
}

// Streams `seconds` with `imp` through an assembler with a window of 4.
struct Impaired {
    std::uint64_t frames = 0;
    AssemblerCounters host;
    EmulatorCounters device;
    std::vector<Report> reports;
};
Impaired impaired(const Impairments& imp, double seconds = 60.0) {
    EmulatorOptions o;
    o.impairments = imp;
    SuitEmulator e(swingTrack(), o);
    Impaired result;
    FrameAssembler a([&](const SuitFrame&) { ++result.frames; });
    run(e, 0, static_cast<std::uint64_t>(seconds * 1e6), &a, &result.reports);
    a.flush();
    result.host = a.counters();
    result.device = e.counters();
    return result;
}

TEST(SuitEmulator, LostChunksAreExactlyTheIncompleteAndMissingFrames) {
    Impairments imp;
    imp.chunkLoss = 0.1;
    imp.seed = 7;
    const Impaired r = impaired(imp);
    const double chunks = 3.0 * static_cast<double>(r.device.framesSent);
    EXPECT_NEAR(static_cast<double>(r.device.chunksLost) / chunks, 0.1, 0.01);
    EXPECT_EQ(r.device.chunksSent + r.device.chunksLost, 3 * r.device.framesSent);
    EXPECT_EQ(r.host.chunks, r.device.chunksSent);
    EXPECT_EQ(r.host.incompleteFrames, r.device.framesIncomplete);
    EXPECT_EQ(r.host.missingFrames, r.device.framesDropped);  // none of them at the ends with this seed
    EXPECT_GT(r.device.framesDropped, 0u);
    EXPECT_EQ(r.host.frames + r.host.missingFrames, r.device.framesSent);
    EXPECT_EQ(r.host.completeFrames, r.device.framesSent - r.device.framesIncomplete - r.device.framesDropped);
    EXPECT_EQ(r.host.duplicateChunks + r.host.reorderedChunks + r.host.lateChunks + r.host.crcErrors, 0u);
    // Every lost chunk of an emitted frame shows as six stale sensors (five for chunk 2).
    EXPECT_GE(r.host.staleSensorSamples, 5 * (r.device.chunksLost - 3 * r.device.framesDropped));
    EXPECT_LE(r.host.staleSensorSamples, 6 * (r.device.chunksLost - 3 * r.device.framesDropped));
}

TEST(SuitEmulator, DuplicatedReorderedAndCorruptedChunks) {
    Impairments dup;
    dup.chunkDuplicate = 0.05;
    const Impaired d = impaired(dup);
    EXPECT_GT(d.device.chunksDuplicated, 0u);
    EXPECT_EQ(d.host.duplicateChunks, d.device.chunksDuplicated);
    EXPECT_EQ(d.host.completeFrames, d.device.framesSent);

    Impairments reorder;
    reorder.chunkReorder = 0.05;
    const Impaired o = impaired(reorder);
    EXPECT_GT(o.device.chunksReordered, 0u);
    EXPECT_EQ(o.host.reorderedChunks, o.device.chunksReordered);
    EXPECT_EQ(o.host.completeFrames, o.device.framesSent);  // the window of 4 places them all
    EXPECT_EQ(o.host.lateChunks, 0u);

    Impairments crc;
    crc.crcCorruption = 0.02;
    const Impaired c = impaired(crc);
    EXPECT_GT(c.device.crcCorrupted, 0u);
    EXPECT_EQ(c.host.crcErrors, c.device.crcCorrupted);
    EXPECT_EQ(c.host.chunks, c.device.chunksSent - c.device.crcCorrupted);
    EXPECT_EQ(c.host.incompleteFrames, c.device.framesIncomplete);

    // Seeded: the same seed gives the same bytes, another seed others.
    const std::vector<Report> first = impaired(crc, 5.0).reports;
    EXPECT_EQ(impaired(crc, 5.0).reports, first);
    crc.seed = 2;
    EXPECT_NE(impaired(crc, 5.0).reports, first);
}

TEST(SuitEmulator, NoiseAndYawDrift) {
    EmulatorOptions o;
    o.impairments.noiseDeg = 2.0;
    SuitEmulator noisy(swingTrack(), o);
    std::vector<Report> all;
    run(noisy, 0, 10 * kSecond, nullptr, &all);
    double sum2 = 0;
    std::size_t count = 0;
    for (const FrameChunk& c : chunksOf(all)) {
        for (int k = 0; k < kSensorsPerChunk; ++k) {
            const int s = c.chunkIndex * kSensorsPerChunk + k;
            if (s >= kSensorCount) continue;
            const double a = angleDeg(c.samples[static_cast<std::size_t>(k)].orientation, truth(c.sequence % 240, s));
            sum2 += a * a;
            ++count;
        }
    }
    EXPECT_NEAR(std::sqrt(sum2 / static_cast<double>(count)), 2.0, 0.1);  // RMS angle = noiseDeg

    EmulatorOptions d;
    d.impairments.yawDriftDegPerMin = 3.0;
    SuitEmulator drifting(swingTrack(), d);
    all.clear();
    run(drifting, 0, 120 * kSecond, nullptr, &all);
    const std::vector<FrameChunk> chunks = chunksOf(all);
    const FrameChunk& last = chunks.back();  // frame 14400 (2 minutes): 6° about Z
    const glm::dquat yaw = glm::angleAxis(glm::radians(3.0 * last.timestampUs / 60e6), glm::dvec3(0, 0, 1));
    EXPECT_EQ(last.timestampUs, 14400u * kSecond / 120);
    for (int k = 0; k < 5; ++k)
        EXPECT_LT(angleDeg(last.samples[static_cast<std::size_t>(k)].orientation, yaw * truth(14400 % 240, 12 + k)), 0.01);
    EXPECT_GT(angleDeg(last.samples[0].orientation, truth(14400 % 240, 12)), 5.9);
}

TEST(SuitEmulator, StaleAndAbsentSensors) {
    EmulatorOptions o;
    o.impairments.staleSensors = {5, 16};
    o.impairments.absentSensors = {0};
    SensorTrack track = swingTrack();
    track.present[9] = false;
    SuitEmulator e(track, o);
    Frames got;
    run(e, 0, 2 * kSecond, &got.assembler);
    ASSERT_GT(got.list.size(), 200u);
    for (const SuitFrame& f : {got.list[0], got.list[150]}) {
        EXPECT_EQ(f.status[0], status::kAbsent);
        EXPECT_EQ(f.status[9], status::kAbsent);
        EXPECT_EQ(f.status[5], status::kStale | 3);
        EXPECT_LT(angleDeg(f.orientation[5], truth(0, 5)), 0.01);  // frozen at its first value
        EXPECT_LT(angleDeg(f.orientation[16], truth(0, 16)), 0.01);
        EXPECT_EQ(f.status[1], 3);
        EXPECT_TRUE(f.complete);
    }
    EXPECT_LT(angleDeg(got.list[150].orientation[1], truth(150, 1)), 0.01);
    EXPECT_EQ(got.assembler.counters().staleSensorSamples, 2 * got.list.size());
    EXPECT_EQ(got.assembler.lastStatus()->sensorPresentMask, kAllSensorsMask & ~1u & ~(1u << 9));
    Report r{};
    ASSERT_EQ(e.getFeature(0x12, r), 64);
    DeviceStatus ds;
    ASSERT_EQ(decodeDeviceStatus(r.data(), r.size(), ds), DecodeError::None);
    EXPECT_EQ(ds.sensorStaleMask, (1u << 5) | (1u << 16));
}

TEST(SuitEmulator, DisconnectsAfterNSecondsAndReconnects) {
    EmulatorOptions o;
    o.impairments.disconnectAfterSeconds = 2.0;
    o.firstSequence = 40000;
    SuitEmulator e(swingTrack(), o);
    Frames got;
    run(e, 0, 5 * kSecond, &got.assembler);
    EXPECT_FALSE(e.isConnected());
    EXPECT_FALSE(e.isStreaming());
    EXPECT_EQ(e.counters().disconnects, 1u);
    EXPECT_EQ(got.list.size(), e.framesSent());
    EXPECT_EQ(e.framesSent(), 239u);  // frames up to the last poll before 2 s (1.99 s)
    std::vector<Report> out;
    EXPECT_FALSE(e.poll(5 * kSecond, out));
    EXPECT_TRUE(out.empty());
    Report r{};
    EXPECT_EQ(e.getFeature(0x10, r), -1);

    e.reconnect();  // at 2.0 s, the time of the refused poll
    EXPECT_TRUE(e.isConnected());
    EXPECT_TRUE(e.isStreaming());
    got.assembler.reset();
    const std::size_t before = got.list.size();
    run(e, 2 * kSecond, 3 * kSecond, &got.assembler);
    ASSERT_GT(got.list.size(), before);
    EXPECT_EQ(got.list[before].sequence, 40000u);  // a fresh device: the first sequence again
    EXPECT_EQ(got.list[before].timestampUs, 0u);
    EXPECT_LT(angleDeg(got.list[before].orientation[0], truth(239, 0)), 0.01);  // the subject went on
    run(e, 3 * kSecond, 5 * kSecond, &got.assembler);
    EXPECT_EQ(e.counters().disconnects, 2u);  // 2 s after the reconnect again
    EXPECT_EQ(got.assembler.counters().epochs, 2u);
    EXPECT_EQ(got.assembler.counters().lateChunks, 0u);
}

TEST(SuitEmulator, NonLoopingTrackStopsAfterItsLastFrame) {
    SuitEmulator same(swingTrack(false, 10), EmulatorOptions{});
    Frames a;
    run(same, 0, kSecond, &a.assembler);
    a.assembler.flush();
    EXPECT_EQ(a.list.size(), 10u);
    EXPECT_FALSE(same.isStreaming());
    EmulatorOptions twice;
    twice.rateHz = 240;
    SuitEmulator faster(swingTrack(false, 10), twice);
    Frames b;
    run(faster, 0, kSecond, &b.assembler);
    b.assembler.flush();
    EXPECT_EQ(b.list.size(), 19u);  // 0, 1/240, ..., 9/120 s
    EXPECT_LT(angleDeg(b.list.back().orientation[3], truth(9, 3)), 0.01);
}

TEST(SuitEmulator, SequenceAndTimestampWrapThroughTheAssembler) {
    EmulatorOptions o;
    o.firstSequence = 65500;
    o.firstTimestampUs = 0xFFFFFFFFu - 300000;  // wraps 0.3 s in
    SuitEmulator e(swingTrack(), o);
    Frames got;
    run(e, 0, 2 * kSecond, &got.assembler);
    ASSERT_EQ(got.list.size(), e.framesSent());
    for (std::size_t n = 0; n < got.list.size(); ++n) {
        EXPECT_EQ(got.list[n].sequence, 65500 + n);
        EXPECT_EQ(got.list[n].timestampUs, 0xFFFFFFFFull - 300000 + n * kSecond / 120);
    }
    EXPECT_GT(got.list.back().sequence, 65535u);
    EXPECT_GT(got.list.back().timestampUs, 0xFFFFFFFFull);
}

void tenMinutesWithoutLoss(int rateHz) {
    EmulatorOptions o;
    o.rateHz = rateHz;
    o.firstSequence = 65000;
    SuitEmulator e(swingTrack(), o);
    std::uint64_t frames = 0, next = 65000;
    bool consecutive = true, complete = true;
    FrameAssembler a([&](const SuitFrame& f) {
        consecutive = consecutive && f.sequence == next;
        complete = complete && f.complete;
        ++next;
        ++frames;
    });
    run(e, 0, 600 * kSecond - 1, &a);
    a.flush();
    const std::uint64_t expected = 600 * static_cast<std::uint64_t>(rateHz);
    EXPECT_EQ(e.framesSent(), expected);
    EXPECT_EQ(frames, expected);
    EXPECT_TRUE(consecutive);
    EXPECT_TRUE(complete);
    EXPECT_EQ(a.counters().missingFrames + a.counters().incompleteFrames + a.counters().crcErrors +
                  a.counters().badReports + a.counters().lateChunks + a.counters().duplicateChunks,
              0u);
    EXPECT_EQ(a.counters().statusReports, 600u);
}

TEST(SuitEmulator, TenMinutesAt120HzLoseNoFrame) { tenMinutesWithoutLoss(120); }
TEST(SuitEmulator, TenMinutesAt1000HzLoseNoFrame) { tenMinutesWithoutLoss(1000); }

TEST(SuitEmulator, RefusesBadOptions) {
    EmulatorOptions o;
    o.rateHz = 0;
    EXPECT_THROW(SuitEmulator(swingTrack(), o), Error);
    o = {};
    o.serial = "a serial far too long";
    EXPECT_THROW(SuitEmulator(swingTrack(), o), Error);
    o = {};
    o.impairments.chunkLoss = 1.5;
    EXPECT_THROW(SuitEmulator(swingTrack(), o), Error);
    o = {};
    o.impairments.staleSensors = {17};
    EXPECT_THROW(SuitEmulator(swingTrack(), o), Error);
    SensorTrack t = swingTrack();
    t.frameTimeSeconds = 0;
    EXPECT_THROW(SuitEmulator(t, EmulatorOptions{}), Error);
}

}  // namespace
}  // namespace kinema::core::suit
