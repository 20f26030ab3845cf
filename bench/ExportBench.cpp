// Image exports (ui/report/ImageExport.h; docs/performance.md, "Image export"), under Xvfb with Mesa
// llvmpipe:
//   bash tools/build.sh default kinema_bench_ExportBench
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/default/bench/kinema_bench_ExportBench
//     (with --benchmark_repetitions=3 --benchmark_report_aggregates_only=true for the medians)
// - BM_SnapshotPng/W: what `kinema snapshot demo:normal --size WxH -o x.png` does once the motion is loaded:
//   a new offscreen scene, the frame drawn at W x W*9/16 (surfaces; beyond 1920x1080 in tiles), read back,
//   the legend painted, PNG encoded with the metadata and written atomically (fsync); budget at 3840x2160: 1
//   s. Counters: the render and the write. BM_SnapshotPngWarm: a second 3840x2160 image from the same scene.
// - BM_Gif100Frames/W: a 100-frame animated GIF of the demo walking (50 fps over frames 0-119), W x W*9/16
//   (surfaces), rendered and encoded by OpenImageIO's GIF writer, written atomically; budget 5 s. Counter
//   `render_ms`: the same frames drawn without the encoder (the rest of the time is the encoder's).

#include <atomic>
#include <filesystem>
#include <memory>

#include <benchmark/benchmark.h>

#include "QtBenchmarkMain.h"

#include <QElapsedTimer>

#include "ui/document/Document.h"
#include "ui/document/FileLoader.h"
#include "ui/document/GaitModel.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/NormLibrary.h"
#include "ui/report/ImageExport.h"
#include "ui/scene/SceneView.h"

using namespace kinema;

namespace {

/// The normal demo loaded and analysed as `kinema snapshot demo:normal` loads it (with its gait analysis:
/// contact marks).
struct Demo {
    ui::Document document;
    ui::GaitModel gait{&document};
    Demo() {
        std::atomic<bool> cancel{false};
        auto content = ui::FileLoader::loadNow(QStringLiteral("demo:normal"), cancel).content;
        auto analysis = ui::MotionAnalysis::create(content->bvh.skeleton, *content->effective,
                                                   *content->poses, ui::defaultNormSet())
                            .analysis;
        document.setContent(std::move(content));
        document.setAnalysis(std::move(analysis));
        gait.waitForIdle();
    }
};

Demo& demo() {
    static Demo d;
    return d;
}

QString outputPath(const char* name) {
    return QString::fromStdString((std::filesystem::temp_directory_path() / name).string());
}

void BM_SnapshotPng(benchmark::State& state) {
    Demo& d = demo();
    const QSize size(static_cast<int>(state.range(0)), static_cast<int>(state.range(0)) * 9 / 16);
    const ui::FigureOptions options;
    const QString path = outputPath("kinema-bench-snapshot.png");
    double renderMs = 0.0, writeMs = 0.0;
    for (auto _ : state) {
        QElapsedTimer clock;
        clock.start();
        ui::FigureRenderer renderer(d.document, &d.gait, options);
        const QImage image = renderer.render(30, size);
        renderMs += static_cast<double>(clock.nsecsElapsed()) / 1e6;
        clock.restart();
        ui::writeImage(path, image, ui::figureDescription(d.document, 30, options));
        writeMs += static_cast<double>(clock.nsecsElapsed()) / 1e6;
    }
    state.counters["render_ms"] = benchmark::Counter(renderMs, benchmark::Counter::kAvgIterations);
    state.counters["write_ms"] = benchmark::Counter(writeMs, benchmark::Counter::kAvgIterations);
    state.counters["MB"] = static_cast<double>(std::filesystem::file_size(path.toStdString())) / 1e6;
}
BENCHMARK(BM_SnapshotPng)->Arg(640)->Arg(1920)->Arg(3840)->Unit(benchmark::kMillisecond)->Iterations(5);

// The same with the scene kept (a second image from the program's export: its window and shaders exist).
void BM_SnapshotPngWarm(benchmark::State& state) {
    Demo& d = demo();
    const QSize size(3840, 2160);
    const ui::FigureOptions options;
    const QString path = outputPath("kinema-bench-snapshot.png");
    ui::FigureRenderer renderer(d.document, &d.gait, options);
    renderer.render(30, size);
    double renderMs = 0.0;
    for (auto _ : state) {
        QElapsedTimer clock;
        clock.start();
        const QImage image = renderer.render(30, size);
        renderMs += static_cast<double>(clock.nsecsElapsed()) / 1e6;
        ui::writeImage(path, image, ui::figureDescription(d.document, 30, options));
    }
    state.counters["render_ms"] = benchmark::Counter(renderMs, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_SnapshotPngWarm)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_Gif100Frames(benchmark::State& state) {
    Demo& d = demo();
    ui::AnimationRequest request;
    request.path = outputPath("kinema-bench-walk.gif");
    request.size = QSize(static_cast<int>(state.range(0)), static_cast<int>(state.range(0)) * 9 / 16);
    request.range = {0, 119};
    request.fps = 50.0;
    const auto plan = ui::planAnimation(d.document, request);
    double renderMs = 0.0;
    for (auto _ : state) {
        ui::exportAnimation(d.document, &d.gait, request);
        state.PauseTiming();
        // The drawing alone, for the counter: the same frames rendered without the encoder.
        QElapsedTimer clock;
        clock.start();
        ui::FigureRenderer renderer(d.document, &d.gait, request.figure);
        for (int f : plan.frames) benchmark::DoNotOptimize(renderer.render(f, request.size).constBits());
        renderMs += static_cast<double>(clock.nsecsElapsed()) / 1e6;
        state.ResumeTiming();
    }
    state.counters["frames"] = static_cast<double>(plan.frames.size());
    state.counters["render_ms"] = benchmark::Counter(renderMs, benchmark::Counter::kAvgIterations);
    state.counters["MB"] = static_cast<double>(std::filesystem::file_size(request.path.toStdString())) / 1e6;
}
BENCHMARK(BM_Gif100Frames)
    ->Arg(320)
    ->Arg(480)
    ->Arg(640)
    ->Arg(960)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

}  // namespace

int main(int argc, char** argv) {
    kinema::ui::useSceneSurfaceFormat();
    return kinema::bench::runWithQt(argc, argv);
}
