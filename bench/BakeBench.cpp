// Curves -> motion and motion -> curves: incremental re-bake during a key drag, full bakes, the demo bake at
// start-up, and fitting a real walking capture (docs/performance.md, "Curves: baking and fitting").

#include <benchmark/benchmark.h>

#include "core/ClinicalAngles.h"
#include "core/CurveBake.h"
#include "core/DefaultSkeleton.h"
#include "core/MotionFit.h"
#include "io/Bvh.h"
#include "io/DemoGaits.h"

namespace {

using namespace kinema;

struct Scene {
    core::Skeleton skeleton = core::makeDefaultSkeleton();
    core::SegmentCalibration calibration = core::calibrateSegments(skeleton, core::findJointRoles(skeleton));
    core::Motion base;
    core::CurveSet set;
    std::vector<core::Key> kneeKeys;

    explicit Scene(std::size_t frames) {
        // Ten curves: flexion of the five joints, left and right (right = left + 50 %), explicit entries.
        const core::CurveSet demo = io::loadDemoCurveSet("normal").expandBothSides(50.0);
        for (const core::CurveEntry& e : demo.curves())
            if (e.dof == "flexion" || e.dof == "dorsiflexion") set.set(e);
        kneeKeys = set.find("knee", "left", "flexion")->curve.keys();
        base = core::Motion(frames, static_cast<std::size_t>(skeleton.channelCount()), 1.0 / 60.0);
        const std::vector<double> rest = core::restPoseRow(skeleton);
        for (std::size_t f = 0; f < frames; ++f) std::copy(rest.begin(), rest.end(), base.frame(f));
    }
    core::CurveSet withKneeKey(double value) {
        std::vector<core::Key> keys = kneeKeys;
        keys[2].value = value;
        core::CurveSet s = set;
        core::CurveEntry e = *set.find("knee", "left", "flexion");
        e.curve = core::Curve(core::TimeBase::GaitCyclePercent, keys);
        s.set(e);
        return s;
    }
};

void BM_RebakeAfterOneKeyMoves(benchmark::State& state) {
    Scene scene(10000);
    core::CurveBaker baker(scene.skeleton, scene.calibration, scene.set, {}, &scene.base);
    const core::CurveSet a = scene.withKneeKey(10.0), b = scene.withKneeKey(12.0);
    bool flip = false;
    for (auto _ : state) {
        flip = !flip;
        const core::BakeChange change = baker.update(flip ? a : b);  // as on each mouse move of a drag
        benchmark::DoNotOptimize(change.joints.data());
    }
    state.counters["curves"] = static_cast<double>(scene.set.curves().size());
}
BENCHMARK(BM_RebakeAfterOneKeyMoves)->Unit(benchmark::kMillisecond);

void BM_FullBake10Curves10kFrames(benchmark::State& state) {
    Scene scene(10000);
    for (auto _ : state) {
        const core::CurveBaker baker(scene.skeleton, scene.calibration, scene.set, {}, &scene.base);
        benchmark::DoNotOptimize(baker.motion().values().data());
    }
}
BENCHMARK(BM_FullBake10Curves10kFrames)->Unit(benchmark::kMillisecond);

void BM_BakeDemoNormalAtStartup(benchmark::State& state) {
    for (auto _ : state) {
        const io::BvhDocument doc = io::bakeDemoGait("normal", 4, 60.0);
        benchmark::DoNotOptimize(doc.motion.values().data());
    }
}
BENCHMARK(BM_BakeDemoNormalAtStartup)->Unit(benchmark::kMillisecond);

void BM_FitRealWalkingCapture30Curves(benchmark::State& state) {
    const io::BvhDocument doc =
        io::readBvhFile(std::string(KINEMA_SHARED_DATA_DIR) + "/bvh/cmu_cgspeed_131_01_startwalkstop.bvh");
    const core::SegmentCalibration cal =
        core::calibrateSegments(doc.skeleton, core::findJointRoles(doc.skeleton));
    const core::ClinicalAngleSeries series = core::computeClinicalAngleSeries(
        cal, core::PoseCache(doc.skeleton, doc.motion), doc.motion.frameTimeSeconds());
    for (auto _ : state) {
        const core::CurveSet set = core::fitClinicalAngles(series);
        benchmark::DoNotOptimize(set.curves().data());
    }
    state.counters["frames"] = static_cast<double>(series.frameCount());
}
BENCHMARK(BM_FitRealWalkingCapture30Curves)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
