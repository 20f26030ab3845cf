// Rendering and loading figures of the desktop program (docs/performance.md, "Rendering and loading").
// Run under Xvfb with Mesa llvmpipe:
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/bench/kinema_bench_RenderBench
// - BM_FrameUpdateAndRender: one playback step (Scene::showFrame + render + glFinish) of a 60-joint capture
//   (rokoko_jesse_dance_100fps.bvh) at 1280x800, multisampling off; budget 8 ms.
// - BM_OpenLargeFileToFirstFrame: read + forward kinematics of a ~100 MB BVH in the worker, then install
//   it and render the first frame; budget 1.5 s. (The analysis follows in the background:
//   BM_AnalyseLargeFile.) The file is the demo gait baked for 2,530 s at 120 fps (303,600 frames,
//   26 joints), or the file named by KINEMA_BENCH_BIG_BVH (e.g. tools/make-big-bvh.py's output).
// - BM_LongestUiStallWhileOpening: the desktop program opening that file (the real flow: load in the worker,
//   install, first frame, analysis in the background, table filled), with a 1 ms timer on the UI thread;
//   the longest gap between its ticks is the longest the UI was blocked; budget 50 ms.
// - BM_InstallLoadedDocument: the part of opening that runs on the UI thread, replacing a document as big;
//   budget 50 ms.
// - BM_DragStepInWindow: one step of a key drag in the chart of the desktop program's window at 1920x1080
//   (the left knee's keys fitted over a 10,032-frame clip, the current frame under the key): the mouse move,
//   the re-bake of the frames it changes, the 3D view posed and rendered, the chart repainted, the analysis
//   of the changed joint installed and the table updated; wall time, llvmpipe's threads included. Budget
//   16 ms (a 60 Hz mouse).

#include <atomic>
#include <cstdlib>
#include <filesystem>

#include <benchmark/benchmark.h>

#include "QtBenchmarkMain.h"

#include "io/Bvh.h"
#include "io/DemoGaits.h"
#include <QApplication>
#include <QElapsedTimer>
#include <QSurfaceFormat>
#include <QTimer>

#include <QDockWidget>
#include <QMouseEvent>
#include <QThread>

#include "ui/chart/ChartView.h"
#include "ui/document/ViewState.h"
#include "ui/scene/SceneView.h"
#include "ui/panels/DeviationPanel.h"
#include "ui/panels/DeviationTableModel.h"
#include "ui/document/Document.h"
#include "ui/document/FileLoader.h"
#include "ui/app/MainWindow.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/NormLibrary.h"
#include "ui/scene/Scene.h"

using namespace kinema;

namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 800;

const ui::DocumentContent& sixtyJointCapture() {
    static const std::unique_ptr<ui::DocumentContent> content = [] {
        std::atomic<bool> cancel{false};
        const std::string path = std::string(KINEMA_SHARED_DATA_DIR) + "/bvh/rokoko_jesse_dance_100fps.bvh";
        auto content = ui::FileLoader::loadNow(QString::fromStdString(path), cancel).content;
        content->analysis = ui::MotionAnalysis::create(content->bvh.skeleton, *content->effective, *content->poses,
                                                       ui::defaultNormSet())
                                .analysis;
        return content;
    }();
    return *content;
}

// A ~100 MB BVH file: the demo gait baked for many cycles at 120 fps, written once to the temp folder.
QString largeFile() {
    static const QString path = [] {
        if (const char* chosen = std::getenv("KINEMA_BENCH_BIG_BVH")) return QString::fromLocal8Bit(chosen);
        const auto file = std::filesystem::temp_directory_path() / "kinema-bench-100mb.bvh";
        if (!std::filesystem::exists(file) || std::filesystem::file_size(file) < 95'000'000) {
            const io::BvhDocument doc = io::bakeDemoGait("normal", 2300, 120.0);
            io::writeBvhFile(file, doc.skeleton, doc.motion);
        }
        return QString::fromStdString(file.string());
    }();
    return path;
}

void BM_FrameUpdateAndRender(benchmark::State& state) {
    const ui::DocumentContent& c = sixtyJointCapture();
    ui::Scene scene;
    scene.setSkeleton(c.bvh.skeleton, *c.poses);
    scene.setBodyModel(static_cast<ui::BodyModel>(state.range(0)));
    scene.setSelectedJoint(c.bvh.skeleton.find("mixamorig:LeftLeg"));
    scene.setCaption("caption\nline 2");
    scene.renderOffscreen(kWidth, kHeight);  // creates the offscreen window
    int frame = 0;
    const int frames = static_cast<int>(c.poses->frameCount());
    for (auto _ : state) {
        frame = (frame + 1) % frames;
        scene.showFrame(frame);
        if (c.analysis) scene.setJointStates(c.analysis->jointStates(frame));
        scene.render();
        scene.finish();
    }
    state.counters["joints"] = c.bvh.skeleton.realJointCount();
    state.SetLabel(state.range(0) == 0 ? "lines" : state.range(0) == 1 ? "surfaces" : "mesh");
}
BENCHMARK(BM_FrameUpdateAndRender)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_OpenLargeFileToFirstFrame(benchmark::State& state) {
    const QString path = largeFile();
    for (auto _ : state) {
        std::atomic<bool> cancel{false};
        ui::LoadOutcome outcome = ui::FileLoader::loadNow(path, cancel);
        ui::Document doc;
        doc.setContent(std::move(outcome.content));
        ui::Scene scene;
        scene.setSkeleton(doc.skeleton(), doc.poses());
        scene.renderOffscreen(640, 400);
        state.counters["frames"] = doc.frameCount();
    }
    state.counters["MB"] = static_cast<double>(std::filesystem::file_size(path.toStdString())) / 1e6;
}
BENCHMARK(BM_OpenLargeFileToFirstFrame)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_InstallLoadedDocument(benchmark::State& state) {
    const QString path = largeFile();
    for (auto _ : state) {
        state.PauseTiming();
        std::atomic<bool> cancel{false};
        ui::Document doc;
        ui::Scene scene;
        doc.setContent(ui::FileLoader::loadNow(path, cancel).content);  // the document open before
        scene.setSkeleton(doc.skeleton(), doc.poses());
        scene.renderOffscreen(640, 400);
        ui::LoadOutcome outcome = ui::FileLoader::loadNow(path, cancel);
        state.ResumeTiming();
        // Replacing it: the previous content is released too (the worst case: one big file after another).
        doc.setContent(std::move(outcome.content));
        scene.setSkeleton(doc.skeleton(), doc.poses());
        scene.render();
        scene.finish();
        state.PauseTiming();
        doc.setContent(nullptr);
        state.ResumeTiming();
    }
}
BENCHMARK(BM_InstallLoadedDocument)->Unit(benchmark::kMillisecond)->Iterations(2);

// The analysis AnalysisUpdater computes in its worker once the first frame is shown.
void BM_AnalyseLargeFile(benchmark::State& state) {
    std::atomic<bool> cancel{false};
    const ui::LoadOutcome outcome = ui::FileLoader::loadNow(largeFile(), cancel);
    const ui::DocumentContent& c = *outcome.content;
    for (auto _ : state) {
        auto result = ui::MotionAnalysis::create(c.bvh.skeleton, *c.effective, *c.poses, ui::defaultNormSet());
        benchmark::DoNotOptimize(result.analysis.get());
    }
}
BENCHMARK(BM_AnalyseLargeFile)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_LongestUiStallWhileOpening(benchmark::State& state) {
    const QString path = largeFile();
    for (auto _ : state) {
        ui::MainWindow window;
        window.resize(1280, 860);
        window.show();
        // As the program starts: on the demo, drawn once (shaders compiled), then the user opens the file.
        window.openDemo();
        QElapsedTimer settle;
        settle.start();
        while (window.isBusy() || settle.elapsed() < 500) QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QElapsedTimer clock;
        qint64 last = 0, longest = 0, shown = -1;
        QTimer tick;
        tick.setTimerType(Qt::PreciseTimer);
        tick.setInterval(1);
        QObject::connect(&tick, &QTimer::timeout, [&] {
            const qint64 now = clock.elapsed();
            longest = std::max(longest, now - last);
            last = now;
        });
        QObject::connect(&window.loader(), &ui::FileLoader::loaded, [&] { shown = clock.elapsed(); });
        clock.start();
        tick.start();
        window.openFile(path);
        while (window.isBusy()) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
        const qint64 analysed = clock.elapsed();
        tick.stop();
        state.SetIterationTime(static_cast<double>(longest) / 1000.0);
        state.counters["longest_stall_ms"] = static_cast<double>(longest);
        state.counters["loaded_ms"] = static_cast<double>(shown);
        state.counters["table_filled_ms"] = static_cast<double>(analysed);
        state.counters["table_rows"] = window.deviationPanel().model().rowCount();
    }
}
BENCHMARK(BM_LongestUiStallWhileOpening)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

// The normal demo baked for 76 cycles at 120 fps: 10,032 frames, written once to the temp folder.
QString dragClip() {
    const auto file = std::filesystem::temp_directory_path() / "kinema-bench-drag-76.bvh";
    if (!std::filesystem::exists(file)) {
        const io::BvhDocument doc = io::bakeDemoGait("normal", 76, 120.0);
        io::writeBvhFile(file, doc.skeleton, doc.motion);
    }
    return QString::fromStdString(file.string());
}

void BM_DragStepInWindow(benchmark::State& state) {
    ui::MainWindow window;
    window.resize(1920, 1080);
    window.show();
    window.openFile(dragClip());
    while (window.isBusy() || !window.document().hasContent())
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    ui::ChartView& chart = window.chartView();
    if (auto* dock = qobject_cast<QDockWidget*>(chart.parentWidget())) dock->raise();  // the Chart tab in front
    window.viewState().selectDof({core::ClinicalJoint::Knee, core::Side::Left, 0});
    if (!chart.startEditing()) {
        state.SkipWithError(chart.lastMessage().toStdString().c_str());
        return;
    }
    int lane = -1;
    const auto lanes = chart.lanes();
    for (std::size_t i = 0; i < lanes.size(); ++i)
        if (lanes[i].joint == core::ClinicalJoint::Knee && lanes[i].slot == 0) lane = static_cast<int>(i);
    // A key in the middle of the clip, with the current frame on it, so that every step poses the body.
    const auto& keys = chart.editedCurve()->keys();
    const core::Key key = keys[keys.size() / 2];
    window.viewState().setFrame(static_cast<int>(key.time / window.document().frameTimeSeconds()));
    // Until the step's analysis is installed and drawn; the gait analysis waits for the drag to pause
    // (GaitModel::kEditPauseMs) and is not part of a step.
    auto settle = [&] {
        while (!window.document().analysisIsCurrent()) {
            QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
            QThread::usleep(50);
        }
        QCoreApplication::processEvents();  // the chart's and the table's pending paints
        window.sceneView().scene().finish();
    };
    while (window.isBusy()) QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    settle();
    const QPointF at = chart.toPixel(std::max(lane, 0), key.time, key.value);
    auto send = [&](QEvent::Type type, QPointF p, Qt::MouseButton b, Qt::MouseButtons bs) {
        QMouseEvent e(type, p, chart.mapToGlobal(p.toPoint()), b, bs, Qt::NoModifier);
        QApplication::sendEvent(&chart, &e);
    };
    send(QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
    int step = 0;
    double moveMs = 0, analysedMs = 0;
    QElapsedTimer clock;
    for (auto _ : state) {
        ++step;
        clock.start();
        send(QEvent::MouseMove, QPointF(at.x(), at.y() + (step % 2 ? 1.0 : -1.0) * (1 + step % 7)), Qt::NoButton,
             Qt::LeftButton);
        moveMs += clock.nsecsElapsed() / 1e6;
        settle();
        analysedMs += clock.nsecsElapsed() / 1e6;
    }
    state.counters["move_ms"] = moveMs / step;
    state.counters["analysed_ms"] = analysedMs / step;
    send(QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
    state.counters["frames"] = window.document().frameCount();
}
BENCHMARK(BM_DragStepInWindow)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

// A QApplication for the desktop program's benchmark; the others need none.
int main(int argc, char** argv) {
    kinema::ui::useSceneSurfaceFormat();
    return kinema::bench::runWithQt(argc, argv);
}
