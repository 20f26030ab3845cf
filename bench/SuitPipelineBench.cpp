// The suit pipeline through its real threads (io/SuitSession.h): acquisition thread -> SPSC ring -> consumer
// (calibration, solver, BVH recorder + raw log). Two measurements:
//  - BM_Pipeline10SimulatedMinutes: 17 sensors at 120 Hz for 10 minutes of device time (72 000 frames),
//    read as fast as the consumer takes them: frames lost by the host (ring overflows) and throughput.
//  - BM_PipelineRealTime: the emulator in real time for ~10 s (no waiting when a ring is full, as with a
//    real suit): ring overflows and the read -> pose latency (p50, p99, max; budget p99 <= 5 ms).
//  - BM_PipelineRealTime1000Hz: the same at 1000 Hz (the stress run).
// Run: build/pipe/bench/kinema_bench_SuitPipelineBench (figures in docs/performance.md, "Suit pipeline").

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "core/SuitEmulator.h"
#include "io/SuitDemoTrack.h"
#include "io/SuitSession.h"

namespace {

namespace cs = kinema::core::suit;
namespace is = kinema::io::suit;

constexpr int kRateHz = 120;
constexpr double kCalibrationSeconds = 1.0;

std::filesystem::path scratch(const char* name) {
    const auto dir = std::filesystem::temp_directory_path() / "kinema_suit_bench";
    std::filesystem::create_directories(dir);
    return dir / name;
}

const cs::SensorTrack& track() {
    static const cs::SensorTrack t = [] {
        cs::MountingOptions m;
        m.calibrationSeconds = kCalibrationSeconds + 1.0;
        return is::demoSensorTrack(m);
    }();
    return t;
}

void runSession(benchmark::State& state, bool realTime, double seconds, int rateHz = kRateHz) {
    const auto frames = static_cast<std::uint64_t>(seconds * rateHz);
    for (auto _ : state) {
        is::SessionOptions o;
        o.deviceKind = "emulator";
        o.acquisition.waitWhenFull = !realTime;
        o.acquisition.rateHz = rateHz;
        cs::EmulatorOptions emulator;
        emulator.rateHz = rateHz;
        is::SuitSession session(
            [realTime, emulator] { return is::openEmulatedSuit(cs::SuitEmulator(track(), emulator), realTime); }, o);
        session.calibrate({cs::CalibrationPose::NPose, kCalibrationSeconds, 0.0, 3.0});
        session.startRecording({scratch(realTime ? "realtime.bvh" : "simulated.bvh"), frames});
        const auto start = std::chrono::steady_clock::now();
        session.start();
        while (session.status().recordingsFinished == 0 && session.status().error.empty())
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        session.stop();
        const is::AcquisitionCounters c = session.counters();
        const is::LatencyStats l = session.latency();
        const is::SessionStatus st = session.status();
        if (!st.error.empty()) state.SkipWithError(st.error.c_str());
        state.counters["recorded_frames"] = static_cast<double>(st.recordedFrames);
        state.counters["frames"] = static_cast<double>(c.frames);
        state.counters["host_lost_frames"] = static_cast<double>(c.ringOverflows);
        state.counters["device_lost_frames"] = static_cast<double>(c.lostFrames);
        state.counters["wall_s"] = wall;
        state.counters["x_real_time"] = static_cast<double>(c.frames) / rateHz / wall;
        state.counters["latency_p50_us"] = l.p50Us;
        state.counters["latency_p99_us"] = l.p99Us;
        state.counters["latency_max_us"] = l.maxUs;
    }
}

void BM_Pipeline10SimulatedMinutes(benchmark::State& state) { runSession(state, false, 600.0); }
void BM_PipelineRealTime(benchmark::State& state) { runSession(state, true, 10.0); }
// The stress run: 1000 Hz in real time (beyond what a full-speed HID endpoint carries), no waiting.
void BM_PipelineRealTime1000Hz(benchmark::State& state) { runSession(state, true, 10.0, 1000); }

BENCHMARK(BM_Pipeline10SimulatedMinutes)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_PipelineRealTime)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_PipelineRealTime1000Hz)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
