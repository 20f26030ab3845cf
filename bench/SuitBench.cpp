// The suit's hot path and its software suit: decoding one frame-chunk report (length, ID, CRC, version,
// layout, Q14), decoding + assembling per report as the acquisition thread does (budget 2 µs per report),
// and the emulator's throughput (frames of 17 sensors encoded per second of wall time, resampled from a
// 120 Hz track to 1000 Hz). Run: kinema_bench_SuitBench

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/SuitEmulator.h"
#include "core/SuitFrames.h"

namespace {

using namespace kinema::core::suit;

constexpr std::uint64_t kSecondUs = 1000000;

// Two seconds of 120 Hz motion, every sensor swinging about its own axis.
SensorTrack swingTrack() {
    std::vector<std::array<glm::dquat, kSensorCount>> frames(240);
    for (std::size_t n = 0; n < frames.size(); ++n)
        for (int s = 0; s < kSensorCount; ++s)
            frames[n][static_cast<std::size_t>(s)] = glm::angleAxis(
                glm::radians(40.0 * std::sin(0.04 * static_cast<double>(n)) + 7.0 * s),
                glm::normalize(glm::dvec3(1.0 + s % 3, 0.5 * s - 3.0, 2.0)));
    return fullSuitTrack(1.0 / 120.0, std::move(frames));
}

// The reports of `seconds` at 1000 Hz (chunks and status), as the device sends them.
std::vector<Report> streamOf(double seconds) {
    EmulatorOptions o;
    o.rateHz = 1000;
    SuitEmulator e(swingTrack(), o);
    std::vector<Report> out;
    e.poll(static_cast<std::uint64_t>(seconds * 1e6), out);
    return out;
}

void BM_DecodeChunk(benchmark::State& state) {
    const std::vector<Report> reports = streamOf(1.0);
    FrameChunk chunk;
    std::size_t i = 0;
    for (auto _ : state) {
        const Report& r = reports[i];
        benchmark::DoNotOptimize(decodeChunk(r.data(), r.size(), chunk));
        benchmark::DoNotOptimize(chunk);
        i = i + 1 == reports.size() ? 0 : i + 1;
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_DecodeChunk);

void BM_DecodeAndAssemblePerReport(benchmark::State& state) {
    const std::vector<Report> reports = streamOf(10.0);
    std::uint64_t frames = 0;
    FrameAssembler assembler([&](const SuitFrame& f) { frames += f.complete ? 1 : 0; });
    for (auto _ : state) {
        for (const Report& r : reports) assembler.pushReport(r.data(), r.size());
        assembler.reset();  // the next pass starts again at sequence 0
    }
    benchmark::DoNotOptimize(frames);
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * reports.size()));
    // Seconds of wall time per report (printed with an SI prefix: "250n" is 250 ns).
    state.counters["s_per_report"] = benchmark::Counter(static_cast<double>(state.iterations() * reports.size()),
                                                        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_DecodeAndAssemblePerReport)->Unit(benchmark::kMillisecond);

void BM_EmulatorThroughput(benchmark::State& state) {
    EmulatorOptions o;
    o.rateHz = static_cast<int>(state.range(0));
    SuitEmulator e(swingTrack(), o);
    std::vector<Report> out;
    out.reserve(3 * static_cast<std::size_t>(o.rateHz) + 4);
    std::uint64_t now = 0;
    for (auto _ : state) {  // one simulated second per iteration
        out.clear();
        now += kSecondUs;
        e.poll(now, out);
        benchmark::DoNotOptimize(out.data());
    }
    state.counters["frames_per_s"] =
        benchmark::Counter(static_cast<double>(e.framesSent()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EmulatorThroughput)->Arg(120)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
