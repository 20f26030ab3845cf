// Edits over ranges (docs/performance.md, "Edits"): a curve of one DOF over 10,000 frames of a real capture
// (cmu_cgspeed_131_01, 38 joints, repeated to the motion's length), pushed as an undo command, until the
// document's poses and analysis are updated, against the cost of computing those frames once.
// Run: build/edits/bench/kinema_bench_EditBench
// - BM_FkAndAnglesOfTheFrames: forward kinematics (PoseCache::update) and clinical angles of those frames
//   alone: the floor.
// - BM_SpanEditToAnalysis: the update machinery: an edit of the knee's three rotation channels over those
//   frames (solved beforehand) pushed, then AnalysisUpdater's job done and its result installed (edit layer,
//   effective motion, poses, one copy of the analysis, the frames' angles, the report).
// - BM_CurveEditToAnalysis: the same with the curve solved to channels by the command (what the chart does).
// - BM_SolveCurve: that solve alone (Document::dofCurveEdit).
// - BM_RangeUpdateOnOneThread: the update without the worker: the command's redo and withFrames.
// - BM_ReportOfTheMotion, BM_CopyOfTheAnalysis: two parts of the update that grow with the whole motion.
// Arguments: frames edited, frames in the motion. The edit benchmarks time the floor too, side by side in
// every iteration (counters floor_ms, beyond_floor_ms).

#include <algorithm>
#include <chrono>
#include <cmath>

#include <benchmark/benchmark.h>

#include "QtBenchmarkMain.h"

#include <QCoreApplication>

#include "core/ClinicalAngles.h"
#include "io/Bvh.h"
#include "ui/document/AnalysisUpdater.h"
#include "ui/document/Document.h"
#include "ui/document/EditCommand.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/NormLibrary.h"
#include "ui/document/SetDofCurveCommand.h"

using namespace kinema;

namespace {

const core::DofId kKneeFlexion{core::ClinicalJoint::Knee, core::Side::Left, 0};

// The capture's frames repeated to `frames`, as a loaded document's content with its analysis.
std::unique_ptr<ui::DocumentContent> repeatedCapture(std::size_t frames) {
    io::BvhDocument doc =
        io::readBvhFile(std::string(KINEMA_SHARED_DATA_DIR) + "/bvh/cmu_cgspeed_131_01_startwalkstop.bvh");
    const std::size_t n = doc.motion.frameCount(), ch = doc.motion.channelCount();
    core::Motion motion(frames, ch, doc.motion.frameTimeSeconds());
    for (std::size_t f = 0; f < frames; ++f) std::copy_n(doc.motion.frame(f % n), ch, motion.frame(f));
    auto content = std::make_unique<ui::DocumentContent>();
    content->bvh = std::move(doc);
    content->bvh.motion = motion;
    *content->effective = motion;
    *content->poses = core::PoseCache(content->bvh.skeleton, motion);
    content->analysis =
        ui::MotionAnalysis::create(content->bvh.skeleton, motion, *content->poses, ui::defaultNormSet())
            .analysis;
    return content;
}

// A document with an updater on that content, and a curve for the left knee's flexion over the frames edited
// (its angles plus a bump of 10 degrees), in the middle of the motion.
struct Fixture {
    ui::Document doc;
    std::unique_ptr<ui::AnalysisUpdater> updater = std::make_unique<ui::AnalysisUpdater>(&doc);
    std::size_t first = 0, count = 0;
    std::vector<double> curve;

    Fixture(std::size_t edited, std::size_t frames) {
        updater->setNormSet(ui::defaultNormSet());
        doc.setContent(repeatedCapture(frames));
        updater->waitForIdle();
        if (!doc.analysis()) throw std::runtime_error("no analysis: " + doc.analysisError().toStdString());
        count = edited;
        first = (frames - edited) / 2;
        curve.resize(count);
        for (std::size_t i = 0; i < count; ++i) {
            const double s =
                std::sin(3.14159265358979 * static_cast<double>(i) / static_cast<double>(count - 1));
            curve[i] = doc.analysis()->angles().value(first + i, kKneeFlexion) + 10.0 * s;
        }
    }
    // Undoes the last command and waits for its analysis (not timed).
    void undo() {
        doc.undoStack()->undo();
        if (updater) updater->waitForIdle();
    }
};

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

void setCounters(benchmark::State& state, const Fixture& f) {
    state.counters["frames_edited"] = static_cast<double>(f.count);
    state.counters["frames"] = f.doc.frameCount();
    state.counters["joints"] = f.doc.skeleton().jointCount();
}

// The floor: forward kinematics and clinical angles of the edited frames, once, on a pose cache of its own.
struct Floor {
    const Fixture& f;
    core::PoseCache poses;
    std::vector<double> angles;
    explicit Floor(const Fixture& fixture)
        : f(fixture),
          poses(fixture.doc.skeleton(), fixture.doc.motion()),
          angles(fixture.count * core::kAngleColumnCount) {}
    double run() {
        const auto start = Clock::now();
        poses.update(f.doc.skeleton(), f.doc.motion(), f.first, f.first + f.count);
        const auto analysis = f.doc.analysis();
        for (std::size_t i = 0; i < f.count; ++i)
            core::computeClinicalAngles(analysis->calibration(), poses.rotations(f.first + i),
                                        i ? &angles[(i - 1) * core::kAngleColumnCount] : nullptr,
                                        &angles[i * core::kAngleColumnCount]);
        benchmark::DoNotOptimize(angles.data());
        return seconds(start);
    }
};

// Times `edit` (manual time), and the floor just before it in every iteration (counters floor_ms and
// beyond_floor_ms, means over the iterations: the two measured side by side, as the machine's speed drifts).
template <typename Edit>
void timeAgainstTheFloor(benchmark::State& state, Fixture& f, Edit edit) {
    Floor floor(f);
    double floorSum = 0.0, beyondSum = 0.0;
    for (auto _ : state) {
        const double floorSeconds = floor.run();
        const auto start = Clock::now();
        edit();
        const double editSeconds = seconds(start);
        state.SetIterationTime(editSeconds);
        floorSum += floorSeconds;
        beyondSum += editSeconds - floorSeconds;
        f.undo();
    }
    state.counters["floor_ms"] = benchmark::Counter(floorSum * 1e3, benchmark::Counter::kAvgIterations);
    state.counters["beyond_floor_ms"] =
        benchmark::Counter(beyondSum * 1e3, benchmark::Counter::kAvgIterations);
    setCounters(state, f);
}

void BM_FkAndAnglesOfTheFrames(benchmark::State& state) {
    Fixture f(static_cast<std::size_t>(state.range(0)), static_cast<std::size_t>(state.range(1)));
    Floor floor(f);
    for (auto _ : state) benchmark::DoNotOptimize(floor.run());
    setCounters(state, f);
}

void BM_SpanEditToAnalysis(benchmark::State& state) {
    Fixture f(static_cast<std::size_t>(state.range(0)), static_cast<std::size_t>(state.range(1)));
    const core::EditRegion region = f.doc.dofCurveEdit(kKneeFlexion, static_cast<int>(f.first), f.curve);
    timeAgainstTheFloor(state, f, [&] {
        f.doc.undoStack()->push(new ui::EditCommand(&f.doc, region, QStringLiteral("span"), 0));
        f.updater->waitForIdle();
    });
}

void BM_CurveEditToAnalysis(benchmark::State& state) {
    Fixture f(static_cast<std::size_t>(state.range(0)), static_cast<std::size_t>(state.range(1)));
    timeAgainstTheFloor(state, f, [&] {
        f.doc.undoStack()->push(new ui::SetDofCurveCommand(&f.doc, kKneeFlexion, static_cast<int>(f.first),
                                                           f.curve, QStringLiteral("curve")));
        f.updater->waitForIdle();
    });
}

void BM_SolveCurve(benchmark::State& state) {
    Fixture f(static_cast<std::size_t>(state.range(0)), static_cast<std::size_t>(state.range(1)));
    for (auto _ : state) {
        core::EditRegion region = f.doc.dofCurveEdit(kKneeFlexion, static_cast<int>(f.first), f.curve);
        benchmark::DoNotOptimize(region.spans.data());
    }
    setCounters(state, f);
}

void BM_RangeUpdateOnOneThread(benchmark::State& state) {
    Fixture f(static_cast<std::size_t>(state.range(0)), static_cast<std::size_t>(state.range(1)));
    const core::EditRegion after = f.doc.dofCurveEdit(kKneeFlexion, static_cast<int>(f.first), f.curve);
    const auto analysis = f.doc.analysis();
    f.updater.reset();  // no job in the background: the update below is all there is
    core::FrameRanges frames;
    frames.add(after.first, after.last);
    std::shared_ptr<const ui::MotionAnalysis> updated = std::make_shared<ui::MotionAnalysis>(*analysis);
    timeAgainstTheFloor(state, f, [&] {
        f.doc.undoStack()->push(new ui::EditCommand(&f.doc, after, QStringLiteral("span"), 0));
        // Into the previous result, as AnalysisUpdater copies into the analysis an update replaced.
        updated = analysis->withFrames(
            frames, [&f](std::size_t frame) { return f.doc.poses().rotations(frame); }, nullptr,
            std::const_pointer_cast<ui::MotionAnalysis>(std::move(updated)));
    });
}

// The deviation report over the whole motion, which an edit redoes once.
void BM_ReportOfTheMotion(benchmark::State& state) {
    Fixture f(static_cast<std::size_t>(state.range(0)), static_cast<std::size_t>(state.range(1)));
    const auto analysis = f.doc.analysis();
    for (auto _ : state) {
        core::DeviationReport r = core::redoDeviations(analysis->clinical(), analysis->norms());
        benchmark::DoNotOptimize(r.rows.data());
    }
    setCounters(state, f);
}

// One copy of the analysis (what an update starts from: the views share the one installed).
void BM_CopyOfTheAnalysis(benchmark::State& state) {
    Fixture f(static_cast<std::size_t>(state.range(0)), static_cast<std::size_t>(state.range(1)));
    const auto analysis = f.doc.analysis();
    for (auto _ : state) {
        auto copy = std::make_shared<ui::MotionAnalysis>(*analysis);
        benchmark::DoNotOptimize(copy.get());
    }
    setCounters(state, f);
}

// A "min" statistic beside mean and median (--benchmark_repetitions=N): on a machine shared with other work
// the least time is the steadiest figure.
double minimum(const std::vector<double>& v) {
    return *std::min_element(v.begin(), v.end());
}

}  // namespace

BENCHMARK(BM_FkAndAnglesOfTheFrames)
    ->Args({10000, 10000})
    ->Args({10000, 100000})
    ->ComputeStatistics("min", minimum)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SpanEditToAnalysis)
    ->Args({10000, 10000})
    ->Args({10000, 100000})
    ->UseManualTime()
    ->ComputeStatistics("min", minimum)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CurveEditToAnalysis)
    ->Args({10000, 10000})
    ->Args({10000, 100000})
    ->UseManualTime()
    ->ComputeStatistics("min", minimum)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RangeUpdateOnOneThread)
    ->Args({10000, 10000})
    ->Args({10000, 100000})
    ->UseManualTime()
    ->ComputeStatistics("min", minimum)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolveCurve)
    ->Args({10000, 10000})
    ->ComputeStatistics("min", minimum)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReportOfTheMotion)
    ->Args({10000, 10000})
    ->Args({10000, 100000})
    ->ComputeStatistics("min", minimum)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CopyOfTheAnalysis)
    ->Args({10000, 10000})
    ->Args({10000, 100000})
    ->ComputeStatistics("min", minimum)
    ->Unit(benchmark::kMillisecond);

// The document and its updater need a Qt event loop (queued results); no widgets.
int main(int argc, char** argv) { return kinema::bench::runWithQt<QCoreApplication>(argc, argv); }
