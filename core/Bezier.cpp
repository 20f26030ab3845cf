#include "core/Bezier.h"

#include <algorithm>
#include <cmath>

namespace kinema::core {

std::array<std::array<double, 4>, 4> bezierBasisMatrix() {
    return {{{-1.0, 3.0, -3.0, 1.0}, {3.0, -6.0, 3.0, 0.0}, {-3.0, 3.0, 0.0, 0.0}, {1.0, 0.0, 0.0, 0.0}}};
}

std::array<double, 4> bezierToPower(const std::array<double, 4>& p) {
    const auto m = bezierBasisMatrix();
    std::array<double, 4> c{};
    for (int row = 0; row < 4; ++row) {
        double sum = 0.0;
        for (int col = 0; col < 4; ++col) sum += m[row][col] * p[col];
        c[3 - row] = sum;  // row 0 multiplies t³
    }
    return c;
}

std::size_t criticalPoints(const std::array<double, 4>& c, std::array<double, 2>& roots) {
    // y'(t) = c1 + 2 c2 t + 3 c3 t²
    const double qa = 3.0 * c[3];
    const double qb = 2.0 * c[2];
    const double qc = c[1];
    const double scale = std::max({std::abs(qa), std::abs(qb), std::abs(qc)});
    std::size_t count = 0;
    auto accept = [&](double t) {
        if (t > 0.0 && t < 1.0 && std::isfinite(t)) roots[count++] = t;
    };
    if (scale == 0.0) return 0;
    if (std::abs(qa) <= 1e-14 * scale) {
        if (std::abs(qb) > 1e-14 * scale) accept(-qc / qb);
    } else {
        const double disc = qb * qb - 4.0 * qa * qc;
        if (disc < 0.0) return 0;
        const double sq = std::sqrt(disc);
        const double q = -0.5 * (qb + (qb >= 0.0 ? sq : -sq));
        double r1 = q / qa;
        double r2 = q != 0.0 ? qc / q : r1;
        if (r1 > r2) std::swap(r1, r2);
        accept(r1);
        if (r2 != r1) accept(r2);
    }
    return count;
}

bool isMonotonicTime(double a, double b) {
    if (!(a >= 0.0) || !(b <= 1.0)) return false;
    if (b >= a) return true;
    const double d = b - a;
    return d * d <= a * (1.0 - b);
}

double monotonicRepairFactor(double a, double c) {
    if (isMonotonicTime(a, 1.0 - c)) return 1.0;
    const double f = 1.0 / (a + c - std::sqrt(a * c));
    return std::min(1.0, f) * (1.0 - 1e-9);
}

BezierSolve solveBezierParameter(const std::array<double, 4>& xc, double x) {
    BezierSolve result;
    if (!std::isfinite(x) || !std::isfinite(xc[0]) || !std::isfinite(xc[3]) || !(xc[3] > xc[0])) {
        return result;
    }
    if (x <= xc[0]) return {0.0, 0, true};
    if (x >= xc[3]) return {1.0, 0, true};
    const std::array<double, 4> c = bezierToPower(xc);
    const double tolX = 1e-14 * (xc[3] - xc[0]);
    double lo = 0.0;
    double hi = 1.0;
    double t = (x - xc[0]) / (xc[3] - xc[0]);
    for (int iter = 1; iter <= 200; ++iter) {
        const double f = evalPower(c, t) - x;
        if (std::abs(f) <= tolX) return {t, iter, true};
        if (f < 0.0) {
            lo = t;
        } else {
            hi = t;
        }
        if (hi - lo <= 1e-15) return {0.5 * (lo + hi), iter, true};
        const double d = evalPowerDerivative(c, t);
        double next = d > 0.0 ? t - f / d : lo - 1.0;
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        t = next;
    }
    result.t = t;
    result.iterations = 200;
    return result;
}

double solveBracketedRoot(const std::array<double, 4>& f, double ta, double tb) {
    double fa = evalPower(f, ta);
    const bool increasing = fa < 0.0;
    double lo = ta;
    double hi = tb;
    double t = 0.5 * (ta + tb);
    for (int iter = 0; iter < 200; ++iter) {
        const double v = evalPower(f, t);
        if (v == 0.0) return t;
        if ((v < 0.0) == increasing) {
            lo = t;
        } else {
            hi = t;
        }
        if (hi - lo <= 1e-16) break;
        const double d = evalPowerDerivative(f, t);
        double next = d != 0.0 ? t - v / d : lo - 1.0;
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (std::abs(next - t) <= 1e-15) return next;
        t = next;
    }
    return 0.5 * (lo + hi);
}

}  // namespace kinema::core
