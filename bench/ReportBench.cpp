// The PDF report (ui/report/ReportWriter.h) of a 2-minute 120 Hz walk, already loaded and analysed (what the
// user waits for after Save): the file's SHA-256, the 3D figures at the worst frames, every page drawn and
// the PDF made. Needs a display (xvfb-run) for the figures. docs/performance.md, "Reports".

#include <filesystem>

#include <QTemporaryDir>

#include "app/render/RenderSession.h"
#include "bench/QtBenchmarkMain.h"
#include "io/Bvh.h"
#include "io/DemoGaits.h"
#include "ui/document/Document.h"
#include "ui/report/ReportWriter.h"

namespace {

void BM_ReportOfTwoMinuteWalk(benchmark::State& state) {
    QTemporaryDir dir;
    const std::filesystem::path file = dir.filePath(QStringLiteral("walk-2min-120hz.bvh")).toStdString();
    // 110 cycles of 1.1 s: 121 s at 120 Hz.
    const kinema::io::BvhDocument baked = kinema::io::bakeDemoGait("crouch", 110, 120.0);
    kinema::io::writeBvhFile(file, baked.skeleton, baked.motion);
    kinema::cli::LoadedMotion loaded = kinema::cli::loadMotion(file.string(), "", true);
    int pages = 0;
    std::size_t bytes = 0;
    for (auto _ : state) {
        const kinema::ui::Report report(loaded.document.get(), loaded.gait.get(), {});
        const QByteArray pdf = report.pdf();
        pages = report.pageCount();
        bytes = static_cast<std::size_t>(pdf.size());
        benchmark::DoNotOptimize(pdf.data());
    }
    state.counters["frames"] = static_cast<double>(baked.motion.frameCount());
    state.counters["pages"] = pages;
    state.counters["pdf_kB"] = static_cast<double>(bytes) / 1024.0;
}
BENCHMARK(BM_ReportOfTwoMinuteWalk)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

int main(int argc, char** argv) { return kinema::bench::runWithQt(argc, argv); }
