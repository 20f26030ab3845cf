#include "core/CurveFit.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/Error.h"

namespace kinema::core {

namespace {

struct Sample {
    double x;
    double y;
};

struct FitKey {
    double x = 0.0;
    double value = 0.0;
    double slope = 0.0;
    bool fixed = false;     ///< value and slope fixed (turning point)
    bool required = false;  ///< never removed
    bool tried = false;     ///< removal already refused
};

/// Hermite basis at s: h00, h10, h01, h11.
inline void hermiteBasis(double s, double h[4]) {
    const double s2 = s * s;
    const double s3 = s2 * s;
    h[0] = 2.0 * s3 - 3.0 * s2 + 1.0;
    h[1] = s3 - 2.0 * s2 + s;
    h[2] = -2.0 * s3 + 3.0 * s2;
    h[3] = s3 - s2;
}

inline double hermite(const FitKey& a, const FitKey& b, double xa, double xb, double x) {
    const double delta = xb - xa;
    double h[4];
    hermiteBasis((x - xa) / delta, h);
    return h[0] * a.value + h[1] * delta * a.slope + h[2] * b.value + h[3] * delta * b.slope;
}

class FitProblem {
public:
    FitProblem(std::vector<Sample> samples, bool periodic)
        : m_samples(std::move(samples)), m_periodic(periodic) {}

    const std::vector<Sample>& samples() const { return m_samples; }
    std::size_t segmentCount(const std::vector<FitKey>& keys) const {
        return m_periodic ? keys.size() : keys.size() - 1;
    }
    double segmentEnd(const std::vector<FitKey>& keys, std::size_t j) const {
        return j + 1 < keys.size() ? keys[j + 1].x : keys[0].x + kCyclePercent;
    }

    /// Calls f(sampleIndex, segment) for each sample in order.
    template <typename F>
    void forEachSample(const std::vector<FitKey>& keys, F&& f) const {
        std::size_t j = 0;
        const std::size_t segments = segmentCount(keys);
        for (std::size_t i = 0; i < m_samples.size(); ++i) {
            while (j + 1 < segments && m_samples[i].x >= keys[j + 1].x) ++j;
            f(i, j);
        }
    }

    /// Least squares for the free keys' values and slopes. Returns false if the system stays singular.
    bool solve(std::vector<FitKey>& keys) const {
        std::vector<int> column(keys.size(), -1);
        int m = 0;
        for (std::size_t k = 0; k < keys.size(); ++k) {
            if (!keys[k].fixed) {
                column[k] = m;
                m += 2;
            }
        }
        if (m == 0) return true;
        const std::size_t n = static_cast<std::size_t>(m);
        std::vector<double> normal(n * n, 0.0);
        std::vector<double> rhs(n, 0.0);
        forEachSample(keys, [&](std::size_t i, std::size_t j) {
            const std::size_t jb = (j + 1) % keys.size();
            const double xa = keys[j].x;
            const double delta = segmentEnd(keys, j) - xa;
            double h[4];
            hermiteBasis((m_samples[i].x - xa) / delta, h);
            const double coef[4] = {h[0], h[1] * delta, h[2], h[3] * delta};
            const FitKey* ends[2] = {&keys[j], &keys[jb]};
            int idx[4];
            double known = 0.0;
            for (int e = 0; e < 2; ++e) {
                const int col = column[e == 0 ? j : jb];
                idx[2 * e] = col < 0 ? -1 : col;
                idx[2 * e + 1] = col < 0 ? -1 : col + 1;
                if (col < 0) known += coef[2 * e] * ends[e]->value + coef[2 * e + 1] * ends[e]->slope;
            }
            const double r = m_samples[i].y - known;
            for (int a = 0; a < 4; ++a) {
                if (idx[a] < 0) continue;
                rhs[static_cast<std::size_t>(idx[a])] += coef[a] * r;
                for (int b = 0; b < 4; ++b) {
                    if (idx[b] >= 0) {
                        normal[static_cast<std::size_t>(idx[a]) * n + static_cast<std::size_t>(idx[b])] +=
                            coef[a] * coef[b];
                    }
                }
            }
        });
        std::vector<double> prior(n, 0.0);
        for (std::size_t k = 0; k < keys.size(); ++k) {
            if (column[k] < 0) continue;
            prior[static_cast<std::size_t>(column[k])] = keys[k].value;
            prior[static_cast<std::size_t>(column[k]) + 1] = keys[k].slope;
        }
        std::vector<double> x;
        for (double ridge = 1e-10; ridge < 1.0; ridge *= 1000.0) {
            if (choleskySolve(normal, rhs, prior, n, ridge, x)) {
                for (std::size_t k = 0; k < keys.size(); ++k) {
                    if (column[k] < 0) continue;
                    keys[k].value = x[static_cast<std::size_t>(column[k])];
                    keys[k].slope = x[static_cast<std::size_t>(column[k]) + 1];
                }
                return true;
            }
        }
        return false;
    }

    /// Largest |model − sample| and its sample index; also the sum of squares.
    double maxError(const std::vector<FitKey>& keys, std::size_t* worst, double* sumSquares = nullptr) const {
        double maxErr = -1.0;
        double sum = 0.0;
        forEachSample(keys, [&](std::size_t i, std::size_t j) {
            const double err = std::abs(hermite(keys[j], keys[(j + 1) % keys.size()], keys[j].x,
                                                segmentEnd(keys, j), m_samples[i].x) -
                                        m_samples[i].y);
            sum += err * err;
            if (err > maxErr) {
                maxErr = err;
                if (worst) *worst = i;
            }
        });
        if (sumSquares) *sumSquares = sum;
        return maxErr;
    }

    /// Max error over the samples between key k's neighbours if k were removed (neighbours unchanged).
    double removalCost(const std::vector<FitKey>& keys, std::size_t k) const {
        const std::size_t p = k - 1;
        const std::size_t q = (k + 1) % keys.size();
        const double xa = keys[p].x;
        const double xb = k + 1 < keys.size() ? keys[q].x : keys[q].x + kCyclePercent;
        auto first = std::lower_bound(m_samples.begin(), m_samples.end(), xa,
                                      [](const Sample& s, double v) { return s.x < v; });
        double cost = 0.0;
        for (auto it = first; it != m_samples.end() && it->x <= xb; ++it) {
            cost = std::max(cost, std::abs(hermite(keys[p], keys[q], xa, xb, it->x) - it->y));
        }
        return cost;
    }

private:
    /// Solves (N + ridge·D) x = rhs + ridge·D·prior with Jacobi scaling D = diag(N), by Cholesky.
    static bool choleskySolve(const std::vector<double>& normal, const std::vector<double>& rhs,
                              const std::vector<double>& prior, std::size_t n, double ridge,
                              std::vector<double>& x) {
        std::vector<double> scale(n);
        for (std::size_t i = 0; i < n; ++i) {
            const double d = normal[i * n + i];
            scale[i] = d > 0.0 ? 1.0 / std::sqrt(d) : 1.0;
        }
        std::vector<double> a(n * n);
        std::vector<double> b(n);
        for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t j = 0; j < n; ++j) a[i * n + j] = normal[i * n + j] * scale[i] * scale[j];
            a[i * n + i] += ridge;
            b[i] = rhs[i] * scale[i] + ridge * prior[i] / scale[i];
        }
        for (std::size_t j = 0; j < n; ++j) {
            double d = a[j * n + j];
            for (std::size_t k = 0; k < j; ++k) d -= a[j * n + k] * a[j * n + k];
            if (!(d > 1e-300)) return false;
            d = std::sqrt(d);
            a[j * n + j] = d;
            for (std::size_t i = j + 1; i < n; ++i) {
                double s = a[i * n + j];
                for (std::size_t k = 0; k < j; ++k) s -= a[i * n + k] * a[j * n + k];
                a[i * n + j] = s / d;
            }
        }
        for (std::size_t i = 0; i < n; ++i) {
            double s = b[i];
            for (std::size_t k = 0; k < i; ++k) s -= a[i * n + k] * b[k];
            b[i] = s / a[i * n + i];
        }
        for (std::size_t i = n; i-- > 0;) {
            double s = b[i];
            for (std::size_t k = i + 1; k < n; ++k) s -= a[k * n + i] * b[k];
            b[i] = s / a[i * n + i];
        }
        x.resize(n);
        for (std::size_t i = 0; i < n; ++i) x[i] = b[i] * scale[i];
        return true;
    }

    std::vector<Sample> m_samples;
    bool m_periodic;
};

constexpr double kKeyGap = 1e-6;

void addKey(std::vector<FitKey>& keys, FitKey key) {
    for (FitKey& k : keys) {
        if (std::abs(k.x - key.x) < kKeyGap) {
            if (key.fixed && !k.fixed) {
                k.value = key.value;
                k.slope = key.slope;
                k.fixed = true;
            }
            k.required = k.required || key.required;
            return;
        }
    }
    keys.push_back(key);
    std::sort(keys.begin(), keys.end(), [](const FitKey& a, const FitKey& b) { return a.x < b.x; });
}

double nearestSampleValue(const std::vector<Sample>& samples, double x) {
    auto it = std::lower_bound(samples.begin(), samples.end(), x,
                               [](const Sample& s, double v) { return s.x < v; });
    if (it == samples.end()) return samples.back().y;
    return it->y;
}

Curve buildCurve(const std::vector<FitKey>& fit, TimeBase timeBase) {
    const std::size_t n = fit.size();
    std::vector<Key> keys(n);
    for (std::size_t k = 0; k < n; ++k) {
        keys[k].time = fit[k].x;
        keys[k].value = fit[k].value;
        keys[k].handleType = HandleType::Aligned;
        keys[k].in = {-1.0, -fit[k].slope};
        keys[k].out = {1.0, fit[k].slope};
        if (!fit[k].fixed) continue;
        const bool hasBoth = timeBase == TimeBase::GaitCyclePercent || (k > 0 && k + 1 < n);
        const double vp = fit[(k + n - 1) % n].value;
        const double vn = fit[(k + 1) % n].value;
        const bool clampedGivesZero = !hasBoth || (fit[k].value - vp) * (vn - fit[k].value) <= 0.0;
        keys[k].handleType = clampedGivesZero ? HandleType::AutoClamped : HandleType::Flat;
    }
    return Curve(timeBase, std::move(keys), HandleMode::Hermite);
}

}  // namespace

std::vector<std::size_t> turningPoints(const std::vector<double>& y, double threshold, bool periodic) {
    std::vector<std::size_t> result;
    const std::size_t n = y.size();
    if (n < 3) return result;
    std::size_t start = 0;
    int dir = 0;  // +1 looking for a maximum, −1 for a minimum
    std::size_t cand = 0;
    if (periodic) {
        start = static_cast<std::size_t>(std::max_element(y.begin(), y.end()) - y.begin());
        result.push_back(start);
        dir = -1;
        cand = start;
    }
    std::size_t lo = 0;
    std::size_t hi = 0;
    for (std::size_t step = 1; step < n; ++step) {
        const std::size_t i = periodic ? (start + step) % n : step;
        const double v = y[i];
        if (dir == 0) {
            if (v > y[hi]) hi = i;
            if (v < y[lo]) lo = i;
            if (y[hi] - y[lo] >= threshold) {
                if (lo < hi) {
                    if (lo != 0) result.push_back(lo);
                    dir = 1;
                    cand = hi;
                } else {
                    if (hi != 0) result.push_back(hi);
                    dir = -1;
                    cand = lo;
                }
            }
        } else if (dir < 0) {
            if (v < y[cand]) {
                cand = i;
            } else if (v - y[cand] >= threshold) {
                result.push_back(cand);
                dir = 1;
                cand = i;
            }
        } else {
            if (v > y[cand]) {
                cand = i;
            } else if (y[cand] - v >= threshold) {
                result.push_back(cand);
                dir = -1;
                cand = i;
            }
        }
    }
    if (periodic && dir < 0 && y[start] - y[cand] >= threshold) result.push_back(cand);
    std::sort(result.begin(), result.end());
    result.erase(std::unique(result.begin(), result.end()), result.end());
    return result;
}

FitStatistics measureFit(const Curve& curve, const std::vector<double>& times,
                         const std::vector<double>& values) {
    if (times.size() != values.size()) throw Error("measureFit: times and values differ in size");
    FitStatistics stats;
    stats.keyCount = curve.size();
    stats.sampleCount = times.size();
    double sum = 0.0;
    for (std::size_t i = 0; i < times.size(); ++i) {
        const double err = std::abs(curve.evaluate(times[i]) - values[i]);
        sum += err * err;
        if (err > stats.maxErrorDeg || i == 0) {
            stats.maxErrorDeg = err;
            stats.maxErrorTime = times[i];
        }
    }
    stats.rmsDeg = times.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(times.size()));
    return stats;
}

FitResult fitCurve(const std::vector<double>& times, const std::vector<double>& values, TimeBase timeBase,
                   const FitOptions& options) {
    if (times.size() != values.size()) throw Error("fitCurve: times and values differ in size");
    if (times.size() < 2) throw Error("fitCurve: at least 2 samples are needed");
    const bool periodic = timeBase == TimeBase::GaitCyclePercent;
    std::vector<Sample> samples(times.size());
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (!std::isfinite(times[i]) || !std::isfinite(values[i])) throw Error("fitCurve: non-finite sample");
        double x = times[i];
        if (periodic) {
            x = std::fmod(x, kCyclePercent);
            if (x < 0.0) x += kCyclePercent;
        }
        samples[i] = {x, values[i]};
    }
    std::stable_sort(samples.begin(), samples.end(),
                     [](const Sample& a, const Sample& b) { return a.x < b.x; });
    const FitProblem problem(samples, periodic);

    std::vector<FitKey> keys;
    addKey(keys, {samples.front().x, samples.front().y, 0.0, false, true, false});
    if (!periodic) addKey(keys, {samples.back().x, samples.back().y, 0.0, false, true, false});
    for (double event : options.eventTimes) {
        double x =
            periodic ? std::fmod(std::fmod(event, kCyclePercent) + kCyclePercent, kCyclePercent) : event;
        if (!periodic) x = std::clamp(x, samples.front().x, samples.back().x);
        addKey(keys, {x, nearestSampleValue(samples, x), 0.0, false, true, false});
    }
    if (options.keysAtExtrema) {
        std::vector<double> ys(samples.size());
        std::transform(samples.begin(), samples.end(), ys.begin(), [](const Sample& s) { return s.y; });
        const double threshold =
            options.extremaThresholdDeg >= 0.0 ? options.extremaThresholdDeg : options.toleranceDeg;
        for (std::size_t i : turningPoints(ys, std::max(threshold, 1e-12), periodic)) {
            addKey(keys, {samples[i].x, samples[i].y, 0.0, true, true, false});
        }
    }
    if (periodic && keys.front().x > samples.front().x) {
        addKey(keys, {samples.front().x, samples.front().y, 0.0, false, true, false});
    }

    problem.solve(keys);
    std::size_t worst = 0;
    double err = problem.maxError(keys, &worst);
    while (err > options.toleranceDeg && keys.size() < options.maxKeys) {
        std::size_t pick = samples.size();
        double pickErr = -1.0;
        problem.forEachSample(keys, [&](std::size_t i, std::size_t j) {
            const double e = std::abs(hermite(keys[j], keys[(j + 1) % keys.size()], keys[j].x,
                                              problem.segmentEnd(keys, j), samples[i].x) -
                                      samples[i].y);
            const bool nearKey = std::abs(samples[i].x - keys[j].x) < kKeyGap ||
                                 std::abs(samples[i].x - problem.segmentEnd(keys, j)) < kKeyGap;
            if (!nearKey && e > pickErr) {
                pickErr = e;
                pick = i;
            }
        });
        if (pick == samples.size() || pickErr <= options.toleranceDeg) {
            // The worst sample sits on a key whose value the least squares moved away from it: give the
            // solver a key on the neighbouring sample, so that segment can bend back to the data.
            pick = samples.size();
            for (std::size_t c : {worst + 1, worst - 1}) {
                if (c >= samples.size()) continue;
                const bool onKey = std::any_of(keys.begin(), keys.end(), [&](const FitKey& k) {
                    return std::abs(k.x - samples[c].x) < kKeyGap;
                });
                if (!onKey) {
                    pick = c;
                    break;
                }
            }
            if (pick == samples.size()) break;
        }
        const std::size_t before = keys.size();
        addKey(keys, {samples[pick].x, samples[pick].y, 0.0, false, false, false});
        if (keys.size() == before) break;
        problem.solve(keys);
        err = problem.maxError(keys, &worst);
    }

    if (options.removeKeys && err <= options.toleranceDeg) {
        for (;;) {
            std::size_t best = 0;
            double bestCost = HUGE_VAL;
            for (std::size_t k = 1; k < keys.size(); ++k) {
                if (keys[k].fixed || keys[k].required || keys[k].tried) continue;
                if (!periodic && k + 1 == keys.size()) continue;
                const double cost = problem.removalCost(keys, k);
                if (cost < bestCost) {
                    bestCost = cost;
                    best = k;
                }
            }
            if (best == 0) break;
            std::vector<FitKey> trial = keys;
            trial.erase(trial.begin() + static_cast<std::ptrdiff_t>(best));
            if (bestCost <= 2.0 * options.toleranceDeg && problem.solve(trial) &&
                problem.maxError(trial, nullptr) <= options.toleranceDeg) {
                keys = std::move(trial);
            } else {
                keys[best].tried = true;
            }
        }
    }

    FitResult result{buildCurve(keys, timeBase), {}};
    std::vector<double> xs(samples.size());
    std::vector<double> ys(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
        xs[i] = samples[i].x;
        ys[i] = samples[i].y;
    }
    result.statistics = measureFit(result.curve, xs, ys);
    return result;
}

}  // namespace kinema::core
