// Clinical angles (10 joint-sides x 3 DOF) for 100,000 frames plus the full deviation analysis.
// Run: kinema_bench_AnglesBench (figures in docs/performance.md, "Clinical angles").

#include <benchmark/benchmark.h>

#include <cmath>

#include "core/ClinicalAnalysis.h"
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
        cache = core::PoseCache(doc.skeleton, motion);
        cal = core::calibrate(doc.skeleton, motion, cache, core::findRoles(doc.skeleton, cache).roles);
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

// What the functional calibration adds to opening a file: roles (names, then the shape of the middle
// frame) and the neutral from the motion (at most 4096 frames examined), on `frames` frames of the real
// capture repeated (303,600 frames is the 100 MB demo-baked file's length).
void BM_RolesAndNeutralFromTheMotion(benchmark::State& state) {
    Fixture& f = fixture();
    const auto frames = static_cast<std::size_t>(state.range(0));
    const std::size_t n = f.doc.motion.frameCount(), ch = f.doc.motion.channelCount();
    core::Motion motion(frames, ch, f.doc.motion.frameTimeSeconds());
    for (std::size_t i = 0; i < frames; ++i)
        std::copy(f.doc.motion.frame(i % n), f.doc.motion.frame(i % n) + ch, motion.frame(i));
    const core::PoseCache cache(f.doc.skeleton, motion);
    for (auto _ : state) {
        const core::JointRoleSearch roles = core::findRoles(f.doc.skeleton, cache);
        const core::SegmentCalibration cal = core::calibrate(f.doc.skeleton, motion, cache, roles.roles);
        benchmark::DoNotOptimize(cal.segments.data());
    }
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
BENCHMARK(BM_RolesAndNeutralFromTheMotion)->Arg(100000)->Arg(303600)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InverseOneFrame);
BENCHMARK_MAIN();
