// Curve analysis: extrema and exact excursions outside a band (members of kinema::core::Curve).

#include <algorithm>
#include <cmath>

#include "core/Bezier.h"
#include "core/Curve.h"

namespace kinema::core {

namespace {

struct TimeValue {
    double x;
    double y;
};

// Calls f(time, value) at each critical point (dy/ds = 0) inside a cubic segment (Curve's private Segment).
template <class Segment, class F>
void forEachCriticalPoint(const Segment& s, F f) {
    std::array<double, 2> roots{};
    const std::size_t count = criticalPoints(s.yPower, roots);
    const std::array<double, 4> xPower = bezierToPower(s.xControl);
    for (std::size_t r = 0; r < count; ++r) {
        const double x = s.linearTime ? s.x0 + (s.x3 - s.x0) * roots[r] : evalPower(xPower, roots[r]);
        f(x, evalPower(s.yPower, roots[r]));
    }
}

}  // namespace

std::vector<double> Curve::criticalTimes() const {
    std::vector<double> times;
    for (const Segment& s : m_segments) {
        if (s.interpolation != Interpolation::Cubic) continue;
        forEachCriticalPoint(s, [&](double x, double) {
            times.push_back(periodic() && x >= kCyclePercent ? x - kCyclePercent : x);
        });
    }
    std::sort(times.begin(), times.end());
    return times;
}

std::vector<Extremum> Curve::extrema() const {
    std::vector<TimeValue> points;
    for (std::size_t i = 0; i < m_segments.size(); ++i) {
        const Segment& s = m_segments[i];
        points.push_back({s.x0, m_keys[i].value});
        if (s.interpolation != Interpolation::Cubic) continue;
        forEachCriticalPoint(s, [&](double x, double y) { points.push_back({x, y}); });
    }
    if (!periodic() && !m_keys.empty()) points.push_back({m_keys.back().time, m_keys.back().value});

    std::vector<TimeValue> distinct;
    for (const TimeValue& p : points) {
        if (distinct.empty() || std::abs(p.y - distinct.back().y) > 1e-12 * (1.0 + std::abs(p.y))) {
            distinct.push_back(p);
        }
    }
    const bool wrap = periodic();
    if (wrap && distinct.size() > 1 &&
        std::abs(distinct.back().y - distinct.front().y) <= 1e-12 * (1.0 + std::abs(distinct.front().y))) {
        distinct.pop_back();
    }
    std::vector<Extremum> result;
    const std::size_t m = distinct.size();
    if (m < 2) return result;
    for (std::size_t i = 0; i < m; ++i) {
        if (!wrap && (i == 0 || i + 1 == m)) continue;
        const double y = distinct[i].y;
        const double yp = distinct[(i + m - 1) % m].y;
        const double yn = distinct[(i + 1) % m].y;
        double x = distinct[i].x;
        if (wrap && x >= kCyclePercent) x -= kCyclePercent;
        if (y > yp && y > yn) result.push_back({x, y, true});
        if (y < yp && y < yn) result.push_back({x, y, false});
    }
    std::sort(result.begin(), result.end(),
              [](const Extremum& a, const Extremum& b) { return a.time < b.time; });
    return result;
}

std::vector<Excursion> Curve::excursions(double lo, double hi) const {
    const auto [d0, d1] = domain();
    if (!(d1 > d0)) return {};
    const bool wrap = periodic();
    auto mapTime = [&](double x) { return wrap && x >= kCyclePercent ? x - kCyclePercent : x; };

    std::vector<double> cuts{d0, d1};
    for (const Key& k : m_keys) cuts.push_back(k.time);
    for (const Segment& s : m_segments) {
        if (s.interpolation == Interpolation::Constant) continue;
        std::array<double, 2> roots{};
        const std::size_t count = criticalPoints(s.yPower, roots);
        std::vector<double> breaks{0.0};
        breaks.insert(breaks.end(), roots.begin(), roots.begin() + static_cast<std::ptrdiff_t>(count));
        breaks.push_back(1.0);
        const std::array<double, 4> xPower = bezierToPower(s.xControl);
        for (double limit : {lo, hi}) {
            std::array<double, 4> f = s.yPower;
            f[0] -= limit;
            for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
                const double fa = evalPower(f, breaks[b]);
                const double fb = evalPower(f, breaks[b + 1]);
                if (!(fa * fb < 0.0)) continue;
                const double t = solveBracketedRoot(f, breaks[b], breaks[b + 1]);
                cuts.push_back(mapTime(s.linearTime ? s.x0 + (s.x3 - s.x0) * t : evalPower(xPower, t)));
            }
        }
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());

    struct Span {
        int state;
        double a;
        double b;
    };
    std::vector<Span> spans;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const double a = cuts[i];
        const double b = cuts[i + 1];
        if (a < d0 || b > d1 || !(b > a)) continue;
        const double y = evaluate(0.5 * (a + b));
        const int state = y > hi ? 1 : (y < lo ? -1 : 0);
        if (!spans.empty() && spans.back().state == state) {
            spans.back().b = b;
        } else {
            spans.push_back({state, a, b});
        }
    }
    if (wrap && spans.size() > 1 && spans.front().state == spans.back().state) {
        spans.back().b = spans.front().b + kCyclePercent;
        spans.erase(spans.begin());
    }

    std::vector<double> peakCandidates = criticalTimes();
    for (const Key& k : m_keys) peakCandidates.push_back(k.time);
    std::vector<Excursion> result;
    for (const Span& span : spans) {
        if (span.state == 0) continue;
        Excursion e;
        e.above = span.state > 0;
        e.entryTime = span.a;
        e.exitTime = span.b;
        e.duration = span.b - span.a;
        const double limit = e.above ? hi : lo;
        auto consider = [&](double x) {
            const double excess = evaluate(x) - limit;
            if (e.above ? excess > e.peakExcess : excess < e.peakExcess) {
                e.peakExcess = excess;
                e.peakTime = mapTime(x);
            }
        };
        e.peakTime = mapTime(span.a);
        consider(span.a);
        for (double c : peakCandidates) {
            for (double shifted : {c, c + kCyclePercent}) {
                if (shifted > span.a && shifted < span.b) consider(shifted);
                if (!wrap) break;
            }
        }
        consider(span.b);
        result.push_back(e);
    }
    std::sort(result.begin(), result.end(),
              [](const Excursion& a, const Excursion& b) { return a.entryTime < b.entryTime; });
    return result;
}

}  // namespace kinema::core
