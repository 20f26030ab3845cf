#pragma once
// The main() of a benchmark that needs Qt: a QApplication (widgets, the scene) or a QCoreApplication (an event
// loop only), made after whatever must come before it (a surface format, a platform), then Google Benchmark
// runs as usual.

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QCoreApplication>

namespace kinema::bench {

template <typename Application = QApplication>
int runWithQt(int argc, char** argv) {
    Application app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("KinemaBench"));
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

}  // namespace kinema::bench
