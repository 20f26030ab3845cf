// The frame assembler: frames in sequence order across the u16 sequence and u32 timestamp wraps, lost
// chunks (stale sensors held), whole frames missing, duplicates, reordering within the window, late
// chunks, refused reports, flush and a new epoch.

#include <gtest/gtest.h>

#include <vector>

#include "core/Error.h"
#include "core/SuitFrames.h"

namespace kinema::core::suit {
namespace {

constexpr std::uint32_t kStepUs = 8333;  // 120 Hz

// A recognisable orientation: sensor s of frame n turned about Z by n + s / 100 degrees.
glm::dquat marker(std::uint64_t frame, int sensor) {
    return glm::angleAxis(glm::radians(static_cast<double>(frame % 360) + sensor / 100.0), glm::dvec3(0, 0, 1));
}

FrameChunk chunkOf(std::uint64_t frame, int index, std::uint64_t firstSequence = 0, std::uint64_t firstTime = 0) {
    FrameChunk c;
    c.chunkIndex = index;
    c.sequence = static_cast<std::uint16_t>((firstSequence + frame) & 0xFFFFu);
    c.timestampUs = static_cast<std::uint32_t>((firstTime + frame * kStepUs) & 0xFFFFFFFFu);
    for (int k = 0; k < kSensorsPerChunk; ++k) {
        const int sensor = index * kSensorsPerChunk + k;
        c.samples[static_cast<std::size_t>(k)].orientation = marker(frame, sensor);
        c.samples[static_cast<std::size_t>(k)].status = 3;
    }
    return c;
}

struct Collector {
    std::vector<SuitFrame> frames;
    FrameAssembler::Sink sink() {
        return [this](const SuitFrame& f) { frames.push_back(f); };
    }
};

void pushFrame(FrameAssembler& a, std::uint64_t frame, std::uint64_t firstSequence = 0, std::uint64_t firstTime = 0) {
    for (int c = 0; c < kChunksPerFrame; ++c) a.push(chunkOf(frame, c, firstSequence, firstTime));
}

TEST(SuitAssembler, CompleteFramesGoOutAtOnceInOrder) {
    Collector got;
    FrameAssembler a(got.sink());
    for (std::uint64_t n = 0; n < 10; ++n) {
        a.push(chunkOf(n, 0));
        a.push(chunkOf(n, 1));
        EXPECT_EQ(got.frames.size(), n);  // not before its last chunk
        a.push(chunkOf(n, 2));
        ASSERT_EQ(got.frames.size(), n + 1);
        const SuitFrame& f = got.frames.back();
        EXPECT_EQ(f.sequence, n);
        EXPECT_EQ(f.timestampUs, n * kStepUs);
        EXPECT_TRUE(f.complete);
        for (int s = 0; s < kSensorCount; ++s) {
            EXPECT_EQ(f.orientation[static_cast<std::size_t>(s)], marker(n, s));
            EXPECT_EQ(f.status[static_cast<std::size_t>(s)], 3);
        }
    }
    const AssemblerCounters& k = a.counters();
    EXPECT_EQ(k.chunks, 30u);
    EXPECT_EQ(k.frames, 10u);
    EXPECT_EQ(k.completeFrames, 10u);
    EXPECT_EQ(k.incompleteFrames + k.missingFrames + k.duplicateChunks + k.reorderedChunks + k.lateChunks +
                  k.staleSensorSamples, 0u);
}

TEST(SuitAssembler, SequenceWrapsFrom65535To0) {
    Collector got;
    FrameAssembler a(got.sink());
    const std::uint64_t first = 65530;
    for (std::uint64_t n = 0; n < 12; ++n) pushFrame(a, n, first);
    ASSERT_EQ(got.frames.size(), 12u);
    for (std::uint64_t n = 0; n < 12; ++n) EXPECT_EQ(got.frames[n].sequence, first + n);  // 65530 .. 65541
    EXPECT_EQ(a.counters().missingFrames, 0u);
    EXPECT_EQ(a.counters().lateChunks, 0u);
    // Many wraps: 200,000 frames (three wraps) stay consecutive.
    std::uint64_t count = 0, next = first;
    bool consecutive = true;
    FrameAssembler b([&](const SuitFrame& f) {
        consecutive = consecutive && f.sequence == next;
        ++next;
        ++count;
    });
    for (std::uint64_t n = 0; n < 200000; ++n) pushFrame(b, n, first);
    EXPECT_EQ(count, 200000u);
    EXPECT_TRUE(consecutive);
    EXPECT_EQ(next, first + 200000);
    EXPECT_EQ(b.counters().missingFrames, 0u);
}

TEST(SuitAssembler, TimestampWrapsPastU32) {
    Collector got;
    FrameAssembler a(got.sink());
    const std::uint64_t firstTime = 0xFFFFFFFFull - 3 * kStepUs;  // wraps after the 4th frame
    for (std::uint64_t n = 0; n < 8; ++n) pushFrame(a, n, 100, firstTime);
    ASSERT_EQ(got.frames.size(), 8u);
    for (std::uint64_t n = 0; n < 8; ++n) EXPECT_EQ(got.frames[n].timestampUs, firstTime + n * kStepUs) << n;
    EXPECT_GT(got.frames.back().timestampUs, 0xFFFFFFFFull);
}

TEST(SuitAssembler, LostChunkGoesOutStaleOnceTheWindowHasPassed) {
    Collector got;
    FrameAssembler a(got.sink(), 4);
    for (std::uint64_t n = 0; n < 5; ++n) pushFrame(a, n);
    a.push(chunkOf(5, 0));
    a.push(chunkOf(5, 2));  // chunk 1 of frame 5 never comes
    for (std::uint64_t n = 6; n < 9; ++n) pushFrame(a, n);
    EXPECT_EQ(got.frames.size(), 5u);  // frames 6..8 are complete but wait for frame 5
    a.push(chunkOf(9, 0));             // frame 9 is 4 newer: frame 5 is final
    ASSERT_EQ(got.frames.size(), 9u);
    const SuitFrame& f = got.frames[5];
    EXPECT_EQ(f.sequence, 5u);
    EXPECT_FALSE(f.complete);
    for (int s = 0; s < kSensorCount; ++s) {
        const bool lost = s >= 6 && s < 12;
        const auto i = static_cast<std::size_t>(s);
        EXPECT_EQ((f.status[i] & status::kStale) != 0, lost) << s;
        EXPECT_EQ(f.status[i] & status::kAccuracyMask, 3) << s;
        EXPECT_EQ(f.orientation[i], lost ? marker(4, s) : marker(5, s)) << s;  // held from frame 4
    }
    for (std::uint64_t n = 6; n < 9; ++n) EXPECT_TRUE(got.frames[n].complete);
    EXPECT_EQ(a.counters().incompleteFrames, 1u);
    EXPECT_EQ(a.counters().staleSensorSamples, 6u);
    a.push(chunkOf(5, 1));  // too late now
    EXPECT_EQ(a.counters().lateChunks, 1u);
}

TEST(SuitAssembler, WindowOfOneFinalisesOnTheNextFrame) {
    Collector got;
    FrameAssembler a(got.sink(), 1);
    a.push(chunkOf(0, 0));
    a.push(chunkOf(0, 1));
    EXPECT_TRUE(got.frames.empty());
    a.push(chunkOf(1, 0));
    ASSERT_EQ(got.frames.size(), 1u);
    EXPECT_FALSE(got.frames[0].complete);
    EXPECT_EQ(got.frames[0].status[12] & status::kStale, status::kStale);
    EXPECT_EQ(got.frames[0].orientation[12], glm::dquat(1, 0, 0, 0));  // nothing to hold yet: identity
}

TEST(SuitAssembler, DuplicatesAreDroppedAndCounted) {
    Collector got;
    FrameAssembler a(got.sink());
    a.push(chunkOf(0, 0));
    a.push(chunkOf(0, 0));  // while pending
    a.push(chunkOf(0, 1));
    a.push(chunkOf(0, 2));
    a.push(chunkOf(0, 2));  // after its frame went out
    pushFrame(a, 1);
    a.push(chunkOf(1, 1));
    EXPECT_EQ(a.counters().duplicateChunks, 3u);
    EXPECT_EQ(a.counters().lateChunks, 0u);
    EXPECT_EQ(a.counters().chunks, 9u);
    ASSERT_EQ(got.frames.size(), 2u);
    EXPECT_TRUE(got.frames[0].complete && got.frames[1].complete);
}

TEST(SuitAssembler, ReorderedChunksWithinTheWindowArePlaced) {
    Collector got;
    FrameAssembler a(got.sink(), 2);
    a.push(chunkOf(0, 0));
    a.push(chunkOf(0, 2));
    a.push(chunkOf(0, 1));  // 1 after 2
    a.push(chunkOf(1, 0));
    a.push(chunkOf(1, 1));
    a.push(chunkOf(2, 0));  // frame 2 before frame 1 is complete
    a.push(chunkOf(1, 2));
    a.push(chunkOf(2, 1));
    a.push(chunkOf(2, 2));
    ASSERT_EQ(got.frames.size(), 3u);
    for (std::uint64_t n = 0; n < 3; ++n) {
        EXPECT_EQ(got.frames[n].sequence, n);
        EXPECT_TRUE(got.frames[n].complete);
        EXPECT_EQ(got.frames[n].orientation[16], marker(n, 16));
    }
    EXPECT_EQ(a.counters().reorderedChunks, 2u);
    EXPECT_EQ(a.counters().incompleteFrames, 0u);
    // Behind the window: frame 3's last chunk after frame 5 began is late (window 2).
    a.push(chunkOf(3, 0));
    a.push(chunkOf(3, 1));
    pushFrame(a, 4);
    a.push(chunkOf(5, 0));
    a.push(chunkOf(3, 2));
    EXPECT_EQ(a.counters().lateChunks, 1u);
    EXPECT_FALSE(got.frames[3].complete);
}

TEST(SuitAssembler, FramesWithNoChunkAreCountedMissing) {
    Collector got;
    FrameAssembler a(got.sink());
    for (std::uint64_t n = 0; n < 3; ++n) pushFrame(a, n);
    for (std::uint64_t n = 6; n < 12; ++n) pushFrame(a, n);  // 3, 4, 5 lost entirely
    ASSERT_EQ(got.frames.size(), 9u);
    EXPECT_EQ(got.frames[3].sequence, 6u);
    EXPECT_EQ(a.counters().missingFrames, 3u);
    EXPECT_EQ(a.counters().incompleteFrames, 0u);
    // A long gap (most of a sequence wrap) is skipped at once.
    for (std::uint64_t n = 30000; n < 30010; ++n) pushFrame(a, n);
    EXPECT_EQ(got.frames.back().sequence, 30009u);
    EXPECT_EQ(a.counters().missingFrames, 3u + (30000 - 12));
}

TEST(SuitAssembler, ReportsAreDecodedAndRefusalsCounted) {
    Collector got;
    FrameAssembler a(got.sink());
    for (int c = 0; c < kChunksPerFrame; ++c) {
        const Report r = encodeChunk(chunkOf(0, c, 0x1234, 1000000));
        a.pushReport(r.data(), r.size());
    }
    ASSERT_EQ(got.frames.size(), 1u);
    EXPECT_EQ(got.frames[0].sequence, 0x1234u);
    Report corrupt = encodeChunk(chunkOf(1, 0, 0x1234, 1000000));
    corrupt[30] ^= 0x10;
    a.pushReport(corrupt.data(), corrupt.size());
    const Report feature = encodeTimeSync(TimeSync{1});
    a.pushReport(feature.data(), feature.size());
    a.pushReport(corrupt.data(), 10);
    a.pushReport(nullptr, 0);
    StatusReport status;
    status.batteryPercent = 42;
    status.sequence = 3;
    const Report s = encodeStatus(status);
    EXPECT_FALSE(a.lastStatus().has_value());
    a.pushReport(s.data(), s.size());
    ASSERT_TRUE(a.lastStatus().has_value());
    EXPECT_EQ(a.lastStatus()->batteryPercent, 42);
    const AssemblerCounters& k = a.counters();
    EXPECT_EQ(k.reports, 8u);
    EXPECT_EQ(k.chunks, 3u);
    EXPECT_EQ(k.crcErrors, 1u);
    EXPECT_EQ(k.badReports, 3u);
    EXPECT_EQ(k.statusReports, 1u);
}

TEST(SuitAssembler, FlushEmitsWhatIsPending) {
    Collector got;
    FrameAssembler a(got.sink());
    pushFrame(a, 0);
    a.push(chunkOf(1, 0));
    a.push(chunkOf(2, 2));
    EXPECT_EQ(got.frames.size(), 1u);
    a.flush();
    ASSERT_EQ(got.frames.size(), 3u);
    EXPECT_FALSE(got.frames[1].complete);
    EXPECT_FALSE(got.frames[2].complete);
    EXPECT_EQ(got.frames[2].orientation[0], marker(1, 0));  // chunk 0 of frame 2 lost: held from frame 1
    EXPECT_EQ(got.frames[2].orientation[6], marker(0, 6));  // chunk 1 lost twice: held from frame 0
    EXPECT_EQ(a.counters().staleSensorSamples, 11u + 12u);
    a.flush();  // nothing more
    EXPECT_EQ(got.frames.size(), 3u);
}

TEST(SuitAssembler, ResetStartsANewEpoch) {
    Collector got;
    FrameAssembler a(got.sink());
    for (std::uint64_t n = 0; n < 5; ++n) pushFrame(a, n, 500);
    a.push(chunkOf(5, 0, 500));
    // A re-plugged suit starts again at sequence 0: without a reset its chunks are 500 frames late.
    pushFrame(a, 0, 0);
    EXPECT_EQ(a.counters().lateChunks, 3u);
    a.reset();  // frame 505 (one chunk) goes out first
    ASSERT_EQ(got.frames.size(), 6u);
    EXPECT_EQ(got.frames[5].sequence, 505u);
    for (std::uint64_t n = 0; n < 4; ++n) pushFrame(a, n, 0, 7000000);
    ASSERT_EQ(got.frames.size(), 10u);
    EXPECT_EQ(got.frames[6].sequence, 0u);
    EXPECT_EQ(got.frames[6].timestampUs, 7000000u);
    EXPECT_EQ(got.frames[6].orientation[0], marker(0, 0));
    EXPECT_EQ(a.counters().epochs, 2u);
    EXPECT_EQ(a.counters().frames, 10u);  // counters go on
    EXPECT_EQ(a.counters().missingFrames, 0u);
}

TEST(SuitAssembler, RefusesAWindowOutOfRange) {
    EXPECT_THROW(FrameAssembler([](const SuitFrame&) {}, 0), Error);
    EXPECT_THROW(FrameAssembler([](const SuitFrame&) {}, 5000), Error);
    EXPECT_NO_THROW(FrameAssembler([](const SuitFrame&) {}, 1024));
}

}  // namespace
}  // namespace kinema::core::suit
