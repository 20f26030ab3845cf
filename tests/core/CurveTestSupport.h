#pragma once
// Helpers shared by the curve tests: random curves and a synthetic knee-flexion series.

#include <cmath>
#include <random>
#include <vector>

#include "core/Curve.h"

namespace kinema::test {

/// Knee flexion over a gait cycle (degrees, 4-62°), a sum of five harmonics; p in %.
inline double kneeFlexion(double p) {
    static const double a[5] = {-7.549, -11.687, -1.084, 0.139, 0.035};
    static const double b[5] = {-20.756, 10.115, 2.544, 0.802, -0.28};
    const double t = 2.0 * M_PI * p / 100.0;
    double y = 24.435;
    for (int k = 0; k < 5; ++k) y += a[k] * std::cos((k + 1) * t) + b[k] * std::sin((k + 1) * t);
    return y;
}

/// Strictly increasing random times: in [0, 100) when periodic, else from a random start.
inline std::vector<double> randomTimes(std::mt19937& rng, std::size_t n, bool periodic) {
    std::uniform_real_distribution<double> gap(0.5, 10.0);
    std::vector<double> times(n);
    double t = periodic ? std::uniform_real_distribution<double>(0.0, 5.0)(rng) : -3.0;
    for (std::size_t i = 0; i < n; ++i) {
        times[i] = t;
        t += gap(rng);
    }
    if (periodic && times.back() >= 100.0) {
        const double scale = 95.0 / times.back();
        for (double& x : times) x *= scale;
    }
    return times;
}

/// A random curve with the given handle type on every key (random handles for Aligned/Free).
inline core::Curve randomCurve(std::mt19937& rng, std::size_t n, core::TimeBase base, core::HandleType type,
                               core::HandleMode mode = core::HandleMode::Hermite) {
    std::uniform_real_distribution<double> value(-40.0, 80.0);
    std::uniform_real_distribution<double> slope(-6.0, 6.0);
    std::uniform_real_distribution<double> len(0.05, 0.45);
    const bool periodic = base == core::TimeBase::GaitCyclePercent;
    const std::vector<double> times = randomTimes(rng, n, periodic);
    std::vector<core::Key> keys(n);
    for (std::size_t i = 0; i < n; ++i) {
        keys[i].time = times[i];
        keys[i].value = value(rng);
        keys[i].handleType = type;
        const double dIn =
            i > 0 ? times[i] - times[i - 1] : (periodic ? times[i] + 100.0 - times[n - 1] : 1.0);
        const double dOut =
            i + 1 < n ? times[i + 1] - times[i] : (periodic ? times[0] + 100.0 - times[i] : 1.0);
        const double sIn = slope(rng);
        const double sOut = type == core::HandleType::Free ? slope(rng) : sIn;
        const double lIn = mode == core::HandleMode::Weighted ? len(rng) * dIn : dIn / 3.0;
        const double lOut = mode == core::HandleMode::Weighted ? len(rng) * dOut : dOut / 3.0;
        keys[i].in = {-lIn, -sIn * lIn};
        keys[i].out = {lOut, sOut * lOut};
    }
    return core::Curve(base, keys, mode);
}

}  // namespace kinema::test
