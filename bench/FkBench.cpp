// Forward kinematics throughput: PoseCache (all joints incl. End Sites, all frames) on real captures,
// counted in joint-frames per second of wall time, on one thread (argument 1) and on one per core
// (argument 0, what opening a file uses). Run: kinema_bench_FkBench

#include <benchmark/benchmark.h>

#include <string>

#include "core/ForwardKinematics.h"
#include "io/Bvh.h"

namespace {

// A real capture with its frames repeated `copies` times (so a run lasts long enough to time).
kinema::io::BvhDocument repeated(const std::string& name, int copies) {
    kinema::io::BvhDocument doc = kinema::io::readBvhFile(std::string(KINEMA_SHARED_DATA_DIR "/bvh/") + name);
    std::vector<double> values;
    for (int c = 0; c < copies; ++c)
        values.insert(values.end(), doc.motion.values().begin(), doc.motion.values().end());
    doc.motion =
        kinema::core::Motion(std::move(values), doc.motion.channelCount(), doc.motion.frameTimeSeconds());
    return doc;
}

void runPoseCache(benchmark::State& state, const std::string& name) {
    const kinema::io::BvhDocument doc = repeated(name, 10);
    for (auto _ : state) {
        kinema::core::PoseCache cache(doc.skeleton, doc.motion, {}, static_cast<unsigned>(state.range(0)));
        benchmark::DoNotOptimize(cache.positions(0));
    }
    const double jointFrames =
        static_cast<double>(doc.skeleton.jointCount()) * static_cast<double>(doc.motion.frameCount());
    state.counters["joint_frames_per_s"] = benchmark::Counter(
        jointFrames * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["joints"] = doc.skeleton.jointCount();
    state.counters["frames"] = static_cast<double>(doc.motion.frameCount());
    state.SetLabel(state.range(0) == 1 ? "one thread" : "one thread per core");
}

void BM_PoseCache_Neuron72Joints6Channels(benchmark::State& state) {
    runPoseCache(state, "neuron_xyz_milad_125fps_blankline.bvh");
}
BENCHMARK(BM_PoseCache_Neuron72Joints6Channels)->Arg(1)->Arg(0)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_PoseCache_Cmu38Joints(benchmark::State& state) {
    runPoseCache(state, "cmu_cgspeed_131_01_startwalkstop.bvh");
}
BENCHMARK(BM_PoseCache_Cmu38Joints)->Arg(1)->Arg(0)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_PoseCache_Rokoko73Joints(benchmark::State& state) {
    runPoseCache(state, "rokoko_jesse_dance_100fps.bvh");
}
BENCHMARK(BM_PoseCache_Rokoko73Joints)->Arg(1)->Arg(0)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
