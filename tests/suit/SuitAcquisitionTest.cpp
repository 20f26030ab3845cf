// The acquisition thread: every frame through the ring, the counters, a stalled feature, a full ring, and a
// reconnection by serial number after a simulated unplug. Time is simulated (emulated suits read as fast as
// they are asked), so the tests take a fraction of a second; they run under ThreadSanitizer too.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "core/SuitEmulator.h"
#include "io/SuitAcquisition.h"

namespace {

namespace cs = kinema::core::suit;
namespace is = kinema::io::suit;

constexpr auto kGuard = std::chrono::seconds(60);  // only so that a broken build cannot hang CI

cs::SensorTrack track(std::size_t frames, bool loop = true) {
    std::vector<std::array<glm::dquat, cs::kSensorCount>> f(frames);
    for (std::size_t i = 0; i < frames; ++i)
        for (int s = 0; s < cs::kSensorCount; ++s)
            f[i][static_cast<std::size_t>(s)] = glm::angleAxis(0.02 * static_cast<double>(i) + 0.1 * s, glm::dvec3(1, 0, 0));
    return cs::fullSuitTrack(1.0 / 120.0, std::move(f), loop);
}

std::unique_ptr<is::SuitTransport> suit(const std::string& serial, cs::Impairments impairments = {},
                                        std::uint16_t firstSequence = 0, bool loop = true, std::size_t frames = 240) {
    cs::EmulatorOptions o;
    o.serial = serial;
    o.impairments = impairments;
    o.firstSequence = firstSequence;
    return is::openEmulatedSuit(cs::SuitEmulator(track(frames, loop), o), false);
}

// Takes frames (as a consumer thread would) until `done` says so.
template <class Done>
std::vector<is::AcquiredFrame> take(is::SuitAcquisition& a, Done done) {
    std::vector<is::AcquiredFrame> frames;
    is::AcquiredFrame f;
    const auto until = std::chrono::steady_clock::now() + kGuard;
    while (!done(frames) && std::chrono::steady_clock::now() < until) {
        if (a.popFrame(f))
            frames.push_back(f);
        else
            std::this_thread::yield();
    }
    return frames;
}

TEST(SuitAcquisition, EveryFrameReachesTheConsumerInOrder) {
    // A track of 5 s played once: streaming ends by itself after its last frame.
    is::SuitAcquisition a([] { return suit("KEMU-0100", {}, 65530, false, 600); });
    a.start();
    const auto frames = take(a, [](const auto& f) { return f.size() >= 600; });
    a.stop();
    ASSERT_EQ(frames.size(), 600u);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        EXPECT_EQ(frames[i].frame.sequence, 65530u + i) << "unwrapped across 65535";
        EXPECT_TRUE(frames[i].frame.complete);
        EXPECT_EQ(frames[i].epoch, 1u);
    }
    const is::AcquisitionCounters c = a.counters();
    EXPECT_EQ(c.frames, 600u);
    EXPECT_EQ(c.completeFrames, 600u);
    EXPECT_EQ(c.lostFrames, 0u);
    EXPECT_EQ(c.crcErrors, 0u);
    EXPECT_EQ(c.ringOverflows, 0u);
    EXPECT_EQ(c.reconnects, 0u);
    EXPECT_EQ(c.epoch, 1u);
    EXPECT_NEAR(c.rateHz, 120.0, 0.5) << "frames per second of device time";
    EXPECT_EQ(c.state, is::AcquisitionState::Stopped);
    EXPECT_EQ(a.serial(), "KEMU-0100");
    // The raw ring: the DEVICE_INFO answer first, then what was read.
    is::RawReport r;
    ASSERT_TRUE(a.popRawReport(r));
    EXPECT_EQ(r.bytes[0], 0x10);
    std::uint64_t raw = 1, chunks = 0;
    while (a.popRawReport(r)) {
        ++raw;
        chunks += r.bytes[0] == 0x01;
    }
    EXPECT_EQ(chunks, 1800u);
    EXPECT_EQ(raw, c.reports + 1);
}

TEST(SuitAcquisition, CountsWhatTheWayLost) {
    cs::Impairments bad;
    bad.chunkLoss = 0.05;
    bad.crcCorruption = 0.03;
    bad.seed = 9;
    is::SuitAcquisition a([bad] { return suit("KEMU-0101", bad, 0, false, 1200); });
    a.start();
    const auto frames = take(a, [&a](const auto& f) {
        const is::AcquisitionCounters c = a.counters();
        return c.frames > 0 && f.size() == c.frames && c.reports >= 3400;
    });
    a.stop();
    is::AcquiredFrame rest;
    std::size_t taken = frames.size();
    while (a.popFrame(rest)) ++taken;
    const is::AcquisitionCounters c = a.counters();
    EXPECT_GT(c.crcErrors, 0u);
    EXPECT_GT(c.staleSensors, 0u);
    EXPECT_LT(c.completeFrames, c.frames);
    EXPECT_EQ(taken, c.frames);
    // Every sequence is either a frame or a counted gap.
    ASSERT_FALSE(frames.empty());
    std::uint64_t last = 0;
    for (const auto& f : frames) last = std::max(last, f.frame.sequence);
    EXPECT_GE(c.frames + c.lostFrames, last - frames.front().frame.sequence + 1);
}

// A transport that stalls every feature request, as a device that knows none of them would.
class Stubborn final : public is::SuitTransport {
public:
    explicit Stubborn(std::unique_ptr<is::SuitTransport> inner) : m_inner(std::move(inner)) {}
    int read(std::uint8_t* b, std::size_t s, int t) override { return m_inner->read(b, s, t); }
    int getFeature(std::uint8_t, std::uint8_t*, std::size_t) override { return -1; }
    int sendFeature(const std::uint8_t*, std::size_t) override { return -1; }
    int write(const std::uint8_t*, std::size_t) override { return -1; }
    std::string lastError() const override { return "Broken pipe"; }
    is::SuitDeviceInfo info() const override { return m_inner->info(); }

private:
    std::unique_ptr<is::SuitTransport> m_inner;
};

TEST(SuitAcquisition, AStalledFeatureDoesNotStopIt) {
    is::SuitAcquisition a([] { return std::make_unique<Stubborn>(suit("KEMU-0102")); });
    a.start();
    const auto frames = take(a, [](const auto& f) { return f.size() >= 50; });
    EXPECT_EQ(a.state(), is::AcquisitionState::Streaming);
    a.stop();
    EXPECT_EQ(frames.size(), 50u);
    const std::string m = a.message();
    EXPECT_NE(m.find("did not answer DEVICE_INFO (Broken pipe); carrying on"), std::string::npos) << m;
    EXPECT_NE(m.find("refused STREAM_CONTROL"), std::string::npos) << m;
    EXPECT_EQ(a.serial(), "KEMU-0102") << "from the transport when the device does not say";
}

TEST(SuitAcquisition, AFullRingDropsAndCountsWithoutBlocking) {
    is::AcquisitionOptions o;
    o.frameRingCapacity = 8;
    is::SuitAcquisition a([] { return suit("KEMU-0103", {}, 0, false, 300); }, o);
    a.start();
    const auto until = std::chrono::steady_clock::now() + kGuard;
    while (a.counters().frames < 300 && std::chrono::steady_clock::now() < until) std::this_thread::yield();
    a.stop();
    std::size_t taken = 0;
    is::AcquiredFrame f;
    while (a.popFrame(f)) ++taken;
    const is::AcquisitionCounters c = a.counters();
    EXPECT_EQ(c.frames, 300u);
    EXPECT_EQ(taken, 8u);
    EXPECT_EQ(c.ringOverflows, 300u - 8u);
}

TEST(SuitAcquisition, ReconnectsBySerialAfterAnUnplugInANewEpoch) {
    std::atomic<int> opens{0};
    is::AcquisitionOptions o;
    o.reconnectEveryMs = 1;
    is::SuitAcquisition a(
        [&opens]() -> std::unique_ptr<is::SuitTransport> {
            const int n = ++opens;
            cs::Impairments unplug;
            unplug.disconnectAfterSeconds = 1.0;
            if (n == 1) return suit("KEMU-0104", unplug);
            if (n == 2) return nullptr;  // not back yet
            return suit("KEMU-0104", {}, 500);
        },
        o);
    a.start();
    const auto frames = take(a, [](const auto& f) { return !f.empty() && f.back().epoch == 2 && f.back().frame.sequence >= 560; });
    a.stop();
    ASSERT_FALSE(frames.empty());
    std::size_t first = 0, second = 0;
    for (const auto& f : frames) (f.epoch == 1 ? first : second) += 1;
    EXPECT_GE(first, 118u) << "a second at 120 Hz before the unplug";
    EXPECT_LE(first, 121u);
    EXPECT_GE(second, 61u);
    EXPECT_EQ(frames[first].frame.sequence, 500u) << "the new epoch's sequence starts again";
    const is::AcquisitionCounters c = a.counters();
    EXPECT_EQ(c.reconnects, 1u);
    EXPECT_EQ(c.epoch, 2u);
    EXPECT_EQ(c.lostFrames, 0u) << "a new epoch is not a gap";
    EXPECT_EQ(opens.load(), 3);
    EXPECT_EQ(a.serial(), "KEMU-0104");
    EXPECT_NE(a.message().find("reconnected: epoch 2"), std::string::npos) << a.message();
}

TEST(SuitAcquisition, AnOpenerThatThrowsIsRetriedAndSaid) {
    std::atomic<int> opens{0};
    is::AcquisitionOptions o;
    o.reconnectEveryMs = 1;
    is::SuitAcquisition a(
        [&opens]() -> std::unique_ptr<is::SuitTransport> {
            if (++opens < 3) throw std::runtime_error("no such device");
            return suit("KEMU-0105");
        },
        o);
    a.start();
    const auto frames = take(a, [](const auto& f) { return f.size() >= 10; });
    a.stop();
    EXPECT_EQ(frames.size(), 10u);
    EXPECT_EQ(opens.load(), 3);
}

}  // namespace
