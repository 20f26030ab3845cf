// Gait events, cycles and spatio-temporal parameters, and the whole gait analysis with scores, of a
// 10-minute 240 Hz capture (the normal demo gait
// synthesized at 240 Hz for 545 cycles of 1.1 s). The budget for events, cycles, parameters and
// scores together is 200 ms. Run: kinema_bench_GaitBench (figures in docs/performance.md, "Gait").

#include <benchmark/benchmark.h>

#include "core/ClinicalAnalysis.h"
#include "core/GaitAnalysis.h"
#include "core/GaitCycles.h"
#include "core/GaitEvents.h"
#include "core/GaitSynthesis.h"
#include "io/DemoGaits.h"
#include "io/GaitBandFile.h"

using namespace kinema;

namespace {

struct Fixture {
    core::SynthesizedGait gait;
    core::PoseCache poses;
    core::SegmentCalibration cal;
    core::ClinicalAnalysis clinical;  ///< the table's analysis, which the gait analysis starts from
    core::GaitBandSet bands = io::loadGaitBandSet();
    Fixture() {
        gait = core::synthesizeGait(io::loadDemoCurveSet("normal"), 545, 240.0, 1.1);
        poses = core::PoseCache(gait.skeleton, gait.motion);
        const core::JointRoleSearch roles = core::findRoles(gait.skeleton, poses);
        cal = core::calibrate(gait.skeleton, gait.motion, poses, roles.roles);
        clinical = core::analyseClinically(gait.skeleton, gait.motion, poses, roles, nullptr);
    }
};

Fixture& fixture() {
    static Fixture f;
    return f;
}

void BM_GaitEventsCyclesParameters10Min240Hz(benchmark::State& state) {
    Fixture& f = fixture();
    core::GaitEventOptions o;
    o.frameTimeSeconds = f.gait.motion.frameTimeSeconds();
    std::size_t cycles = 0;
    for (auto _ : state) {
        const core::GaitEventDetection d = core::detectGaitEvents(f.gait.skeleton, f.poses, f.cal, o);
        const std::vector<core::GaitCycle> c = core::cyclesFromEvents(d.events, d.excluded);
        const auto p = core::spatioTemporalParameters(f.gait.skeleton, f.poses, f.cal, c, o.frameTimeSeconds, 0.01);
        benchmark::DoNotOptimize(p.data());
        cycles = c.size();
    }
    state.counters["frames"] = static_cast<double>(f.poses.frameCount());
    state.counters["cycles"] = static_cast<double>(cycles);
}
BENCHMARK(BM_GaitEventsCyclesParameters10Min240Hz)->Unit(benchmark::kMillisecond);

// The whole gait analysis the program and `kinema gait` run after the clinical angles: events, cycles, the
// gait variables of every frame, each normalised per cycle with mean and SD, parameters, band choice, scores.
void BM_AnalyseGait10Min240Hz(benchmark::State& state) {
    Fixture& f = fixture();
    std::size_t cycles = 0;
    for (auto _ : state) {
        const core::GaitAnalysis g = core::analyseGait(f.gait.skeleton, f.gait.motion, f.poses, f.clinical, &f.bands);
        benchmark::DoNotOptimize(g.scores.overallGps);
        cycles = g.cycles.size();
    }
    state.counters["frames"] = static_cast<double>(f.poses.frameCount());
    state.counters["cycles"] = static_cast<double>(cycles);
}
BENCHMARK(BM_AnalyseGait10Min240Hz)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
