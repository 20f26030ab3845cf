// Curve engine benchmarks: evaluating a 20-key curve at 100,000 times (target ≤ 2 ms) and fitting one
// curve to 10,000 samples (target ≤ 50 ms).

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/Curve.h"
#include "core/CurveFit.h"

namespace {

using namespace kinema::core;

double knee(double p) {
    const double a[5] = {-7.549, -11.687, -1.084, 0.139, 0.035};
    const double b[5] = {-20.756, 10.115, 2.544, 0.802, -0.28};
    const double t = 2.0 * M_PI * p / 100.0;
    double y = 24.435;
    for (int k = 0; k < 5; ++k) y += a[k] * std::cos((k + 1) * t) + b[k] * std::sin((k + 1) * t);
    return y;
}

Curve twentyKeyCurve(HandleMode mode) {
    std::vector<Key> keys(20);
    for (int i = 0; i < 20; ++i) {
        keys[static_cast<std::size_t>(i)].time = i * 5.0;
        keys[static_cast<std::size_t>(i)].value = knee(i * 5.0);
        keys[static_cast<std::size_t>(i)].handleType = i % 3 ? HandleType::AutoClamped : HandleType::Free;
        keys[static_cast<std::size_t>(i)].in = {-1.2, 0.5};
        keys[static_cast<std::size_t>(i)].out = {1.4, 0.9};
    }
    return Curve(TimeBase::GaitCyclePercent, keys, mode);
}

void evaluate100k(benchmark::State& state, HandleMode mode, bool sorted) {
    const Curve curve = twentyKeyCurve(mode);
    std::vector<double> xs(100000);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0.0, 100.0);
    for (std::size_t i = 0; i < xs.size(); ++i)
        xs[i] = sorted ? 100.0 * static_cast<double>(i) / 1e5 : u(rng);
    for (auto _ : state) {
        double sum = 0.0;
        for (double x : xs) sum += curve.evaluate(x);
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(xs.size()));
}

void BM_Evaluate20Keys100kSortedHermite(benchmark::State& s) {
    evaluate100k(s, HandleMode::Hermite, true);
}
void BM_Evaluate20Keys100kRandomHermite(benchmark::State& s) {
    evaluate100k(s, HandleMode::Hermite, false);
}
void BM_Evaluate20Keys100kRandomWeighted(benchmark::State& s) {
    evaluate100k(s, HandleMode::Weighted, false);
}

void BM_Fit10kSamples(benchmark::State& state) {
    std::vector<double> xs(10000), ys(10000);
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> noise(-0.1, 0.1);
    for (std::size_t i = 0; i < xs.size(); ++i) {
        xs[i] = 100.0 * static_cast<double>(i) / 9999.0;
        ys[i] = knee(xs[i]) + noise(rng);
    }
    std::size_t keys = 0;
    for (auto _ : state) {
        const FitResult fit = fitCurve(xs, ys, TimeBase::GaitCyclePercent);
        keys = fit.curve.size();
        benchmark::DoNotOptimize(keys);
    }
    state.counters["keys"] = static_cast<double>(keys);
}

BENCHMARK(BM_Evaluate20Keys100kSortedHermite)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Evaluate20Keys100kRandomHermite)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Evaluate20Keys100kRandomWeighted)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fit10kSamples)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
