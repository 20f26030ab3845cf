// The joint-angle chart (ui/chart/ChartView): a repaint of the five lanes (ten curves: both sides) of a long
// capture at 1920x1080, and one step of a key drag on a 10,000-frame clip (the key moved, the frames it
// changes solved to channels and posed, the chart repainted, the analysis of those frames installed).
// Runs on Qt's offscreen platform (no OpenGL: the chart is QPainter only).
//
//   bash tools/build.sh default kinema_bench_ChartBench
//   build/default/bench/kinema_bench_ChartBench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include "QtBenchmarkMain.h"

#include <atomic>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include <QApplication>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QMouseEvent>
#include <QThread>

#include "io/Bvh.h"
#include "io/DemoGaits.h"
#include "ui/chart/ChartView.h"
#include "ui/document/AnalysisUpdater.h"
#include "ui/document/Document.h"
#include "ui/document/FileLoader.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/NormLibrary.h"
#include "ui/document/ViewState.h"

using namespace kinema;

namespace {

/// The normal demo baked for `cycles` gait cycles at 120 fps (written once to the temp folder), loaded and
/// analysed.
std::unique_ptr<ui::DocumentContent> bakedContent(int cycles) {
    const auto file = std::filesystem::temp_directory_path() / ("kinema-bench-chart-" + std::to_string(cycles) + ".bvh");
    if (!std::filesystem::exists(file)) {
        const io::BvhDocument doc = io::bakeDemoGait("normal", cycles, 120.0);
        io::writeBvhFile(file, doc.skeleton, doc.motion);
    }
    std::atomic<bool> cancel{false};
    auto content = ui::FileLoader::loadNow(QString::fromStdString(file.string()), cancel).content;
    content->analysis =
        ui::MotionAnalysis::create(content->bvh.skeleton, *content->effective, *content->poses, ui::defaultNormSet()).analysis;
    return content;
}

void waitUntil(const std::function<bool()>& done) {
    while (!done()) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        QThread::usleep(50);
    }
}

void BM_ChartRepaint(benchmark::State& state) {
    ui::Document doc;
    ui::ViewState view(&doc);
    doc.setContent(bakedContent(static_cast<int>(state.range(0))));
    ui::ChartView chart(&doc, &view);
    chart.resize(1920, 1080);
    view.setFrame(doc.frameCount() / 2);
    QImage image(1920, 1080, QImage::Format_ARGB32_Premultiplied);
    for (auto _ : state) {
        chart.render(&image);
        benchmark::DoNotOptimize(image.bits());
    }
    state.counters["frames"] = doc.frameCount();
    state.counters["curves"] = static_cast<double>(2 * chart.lanes().size());
}
// 758 cycles of 132 frames: 100 056 frames.
BENCHMARK(BM_ChartRepaint)->Arg(758)->Unit(benchmark::kMillisecond);

// The same while panning: every repaint shows another span, so every curve's pixel columns are computed
// again from the frames (one pass over them for all ten curves).
void BM_ChartRepaintWhilePanning(benchmark::State& state) {
    ui::Document doc;
    ui::ViewState view(&doc);
    doc.setContent(bakedContent(static_cast<int>(state.range(0))));
    ui::ChartView chart(&doc, &view);
    chart.resize(1920, 1080);
    const double clip = (doc.frameCount() - 1) * doc.frameTimeSeconds();
    QImage image(1920, 1080, QImage::Format_ARGB32_Premultiplied);
    int step = 0;
    for (auto _ : state) {
        const double shift = (++step % 2) * 0.01 * clip;
        chart.setTimeView(shift, 0.98 * clip + shift);
        chart.render(&image);
        benchmark::DoNotOptimize(image.bits());
    }
}
BENCHMARK(BM_ChartRepaintWhilePanning)->Arg(758)->Unit(benchmark::kMillisecond);

void BM_ChartDragStep(benchmark::State& state) {
    ui::Document doc;
    ui::ViewState view(&doc);
    ui::AnalysisUpdater updater(&doc);
    updater.setNormSet(ui::defaultNormSet());
    view.setNormSet(ui::defaultNormSet());
    doc.setContent(bakedContent(static_cast<int>(state.range(0))));
    ui::ChartView chart(&doc, &view);
    chart.resize(1920, 1080);
    chart.show();
    view.selectDof({core::ClinicalJoint::Knee, core::Side::Left, 0});
    if (!chart.startEditing()) {
        state.SkipWithError(chart.lastMessage().toStdString().c_str());
        return;
    }
    // A key in the middle of the clip, pressed; each step moves it 1 px up or down.
    const auto& keys = chart.editedCurve()->keys();
    const core::Key key = keys[keys.size() / 2];
    const QPointF at = chart.toPixel(0, key.time, key.value);
    auto send = [&](QEvent::Type type, QPointF p, Qt::MouseButton b, Qt::MouseButtons bs) {
        QMouseEvent e(type, p, chart.mapToGlobal(p.toPoint()), b, bs, Qt::NoModifier);
        QApplication::sendEvent(&chart, &e);
    };
    send(QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
    QImage image(1920, 1080, QImage::Format_ARGB32_Premultiplied);
    int step = 0;
    for (auto _ : state) {
        ++step;
        send(QEvent::MouseMove, QPointF(at.x(), at.y() + (step % 2 ? 1.0 : -1.0) * (1 + step % 7)), Qt::NoButton,
             Qt::LeftButton);
        chart.render(&image);
        waitUntil([&] { return doc.analysisIsCurrent() && !updater.isBusy(); });
    }
    send(QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
    state.counters["frames"] = doc.frameCount();
}
// 76 cycles of 132 frames: 10 032 frames.
BENCHMARK(BM_ChartDragStep)->Arg(76)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    return kinema::bench::runWithQt(argc, argv);
}
