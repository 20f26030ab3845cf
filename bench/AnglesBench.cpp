// Clinical angles (10 joint-sides x 3 DOF) for 100,000 frames plus the full deviation analysis.
// Run: kinema_bench_AnglesBench (figures in docs/performance.md, "Clinical angles").

#include <benchmark/benchmark.h>

#include <cmath>

#include "core/ClinicalAngles.h"
#include "core/DeviationAnalysis.h"
#include "io/Bvh.h"
#include "io/NormSetFile.h"

using namespace kinema;

namespace {

constexpr std::size_t kFrames = 100000;

struct Fixture {
    io::BvhDocument doc;
    core::Motion motion;
    core::SegmentCalibration cal;
    core::PoseCache cache;
    core::NormSet norms;
    Fixture() {
        doc = io::readBvhFile(std::string(KINEMA_SHARED_DATA_DIR) + "/bvh/pymo_AV_8Walk_Meredith_xyz.bvh");
        const std::size_t n = doc.motion.frameCount(), ch = doc.motion.channelCount();
        motion = core::Motion(kFrames, ch, doc.motion.frameTimeSeconds());
        for (std::size_t f = 0; f < kFrames; ++f)
            std::copy(doc.motion.frame(f % n), doc.motion.frame(f % n) + ch, motion.frame(f));
        cal = core::calibrateSegments(doc.skeleton, core::findJointRoles(doc.skeleton));
        cache = core::PoseCache(doc.skeleton, motion);
        norms = io::loadNormSet("aaos");
    }
};

Fixture& fixture() {
    static Fixture f;
    return f;
}

void BM_ClinicalAnglesFromPoseCache(benchmark::State& state) {
    Fixture& f = fixture();
    for (auto _ : state) {
        core::ClinicalAngleSeries s =
            core::computeClinicalAngleSeries(f.cal, f.cache, f.motion.frameTimeSeconds());
        benchmark::DoNotOptimize(s.frame(kFrames - 1));
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kFrames));
}

void BM_ClinicalAnglesPlusDeviation(benchmark::State& state) {
    Fixture& f = fixture();
    for (auto _ : state) {
        core::ClinicalAngleSeries s =
            core::computeClinicalAngleSeries(f.cal, f.cache, f.motion.frameTimeSeconds());
        core::DeviationReport r = core::analyzeDeviations(s, f.norms);
        benchmark::DoNotOptimize(r.rows.data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kFrames));
}

void BM_PoseCachePlusAnglesPlusDeviation(benchmark::State& state) {
    Fixture& f = fixture();
    for (auto _ : state) {
        core::PoseCache cache(f.doc.skeleton, f.motion);
        core::ClinicalAngleSeries s =
            core::computeClinicalAngleSeries(f.cal, cache, f.motion.frameTimeSeconds());
        core::DeviationReport r = core::analyzeDeviations(s, f.norms);
        benchmark::DoNotOptimize(r.rows.data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kFrames));
}

void BM_InverseOneFrame(benchmark::State& state) {
    Fixture& f = fixture();
    std::vector<double> row(f.motion.frame(500), f.motion.frame(500) + f.motion.channelCount());
    double k = 0;
    for (auto _ : state) {
        core::setClinicalAngles(f.doc.skeleton, f.cal, row.data(), core::ClinicalJoint::Knee,
                                core::Side::Left, {k, 1.0, 2.0});
        k = std::fmod(k + 0.1, 90.0);
        benchmark::DoNotOptimize(row.data());
    }
}

}  // namespace

BENCHMARK(BM_ClinicalAnglesFromPoseCache)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClinicalAnglesPlusDeviation)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PoseCachePlusAnglesPlusDeviation)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InverseOneFrame);
BENCHMARK_MAIN();
