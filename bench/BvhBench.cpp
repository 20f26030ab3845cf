// BVH parsing throughput: the MOTION section of a real capture repeated to ~32 MB, parsed from memory
// (readBvhText) and from a file (readBvhFile, mmap). Run: kinema_bench_BvhBench [--benchmark_filter=...]
// Whole-process figures on a 100 MB file (tools/make-big-bvh.py) are in docs/performance.md.

#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include "io/Bvh.h"

namespace {

const char* kSource = KINEMA_SHARED_DATA_DIR "/bvh/neuron_xyz_milad_125fps_blankline.bvh";

// The hierarchy of `path` followed by its frame rows repeated until the text reaches `bytes`.
std::string repeatedCapture(const std::string& path, std::size_t bytes) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    const std::size_t timeLine = text.find("Frame Time:");
    const std::size_t rowsStart = text.find('\n', timeLine) + 1;
    const std::string header = text.substr(0, rowsStart), rows = text.substr(rowsStart);
    std::string out = header;
    std::size_t copies = 0;
    while (out.size() < bytes) {
        out += rows;
        ++copies;
    }
    const kinema::io::BvhDocument doc = kinema::io::readBvhText(text);
    const std::string framesLine = "Frames: " + std::to_string(doc.motion.frameCount() * copies);
    const std::size_t f = out.find("Frames:");
    out.replace(f, out.find_first_of("\r\n", f) - f, framesLine);
    return out;
}

const std::string& bigText() {
    static const std::string text = repeatedCapture(kSource, 32u << 20);
    return text;
}

void BM_ParseMotionText(benchmark::State& state) {
    const std::string& text = bigText();
    for (auto _ : state) {
        kinema::io::BvhDocument doc = kinema::io::readBvhText(text);
        benchmark::DoNotOptimize(doc.motion.values().data());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ParseMotionText)->Unit(benchmark::kMillisecond);

void BM_ReadBvhFile(benchmark::State& state) {
    const std::string path = "/tmp/kinema-bench-big.bvh";
    { std::ofstream(path, std::ios::binary) << bigText(); }
    for (auto _ : state) {
        kinema::io::BvhDocument doc = kinema::io::readBvhFile(path);
        benchmark::DoNotOptimize(doc.motion.values().data());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bigText().size()));
    std::remove(path.c_str());
}
BENCHMARK(BM_ReadBvhFile)->Unit(benchmark::kMillisecond);

void BM_HierarchyOnly(benchmark::State& state) {
    const std::string& text = bigText();
    kinema::io::BvhReadOptions options;
    options.hierarchyOnly = true;
    for (auto _ : state) {
        kinema::io::BvhDocument doc = kinema::io::readBvhText(text, "big.bvh", options);
        benchmark::DoNotOptimize(doc.motion.frameCount());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_HierarchyOnly)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
