#pragma once
// Cubic Bézier primitives used by the curve engine: the basis matrix, evaluation, the monotonicity
// condition of a segment's time polynomial, and a safeguarded Newton-bisection solver for t(x).

#include <array>
#include <cstddef>

namespace kinema::core {

/// The cubic Bézier basis matrix M in B(t) = [t³ t² t 1] · M · [P0 P1 P2 P3]ᵀ.
/// Rows: (−1, 3, −3, 1), (3, −6, 3, 0), (−3, 3, 0, 0), (1, 0, 0, 0). Zhao et al. (2012) misprint the
/// third row as (−3, −6, 3, 0); the correct row is (−3, 3, 0, 0), so rows 1-3 each sum to 0.
std::array<std::array<double, 4>, 4> bezierBasisMatrix();

/// Power-basis coefficients c with B(t) = c[0] + c[1]·t + c[2]·t² + c[3]·t³ for control values p.
std::array<double, 4> bezierToPower(const std::array<double, 4>& p);

/// Evaluates a cubic in power form c[0] + c[1]·t + c[2]·t² + c[3]·t³ (Horner).
inline double evalPower(const std::array<double, 4>& c, double t) {
    return c[0] + t * (c[1] + t * (c[2] + t * c[3]));
}

/// Derivative d/dt of a cubic in power form.
inline double evalPowerDerivative(const std::array<double, 4>& c, double t) {
    return c[1] + t * (2.0 * c[2] + t * 3.0 * c[3]);
}

/// Roots of the derivative of the power-form cubic c that lie strictly inside (0, 1), sorted. At most 2.
std::size_t criticalPoints(const std::array<double, 4>& c, std::array<double, 2>& roots);

/// True when the segment's time X(t) with control times 0, a, b, 1 (a = (x1−x0)/Δ, b = (x2−x0)/Δ)
/// is monotonic non-decreasing: a ≥ 0, b ≤ 1 and, when b < a, (b − a)² ≤ a(1 − b).
bool isMonotonicTime(double a, double b);

/// Factor f ∈ (0, 1] by which both handles (lengths a and c = 1 − b, in units of Δ, both ≥ 0) must be
/// scaled so that the segment becomes monotonic; 1 when it already is. Closed form
/// f = 1 / (a + c − √(ac)), reduced by a relative 1e-9 margin.
double monotonicRepairFactor(double a, double c);

/// Result of solving X(t) = x on one segment.
struct BezierSolve {
    double t = 0.0;          ///< curve parameter in [0, 1]
    int iterations = 0;      ///< Newton or bisection steps taken
    bool converged = false;  ///< false only for non-finite input or a non-monotonic X; never silently wrong
};

/// Solves X(t) = x for t ∈ [0, 1], where X is the Bézier with control times x0 ≤ … ≤ x3 (monotonic,
/// see isMonotonicTime). Safeguarded Newton-bisection in double precision: a Newton step is taken only
/// when it stays inside the current bracket, otherwise the bracket is bisected; stops when
/// |X(t) − x| ≤ 1e-14·(x3 − x0) or the bracket is narrower than 1e-15; at most 200 steps.
/// x outside [x0, x3] clamps to t = 0 or 1.
BezierSolve solveBezierParameter(const std::array<double, 4>& xControl, double x);

/// Finds the root of a monotonic power-form cubic f on [ta, tb] where f(ta) and f(tb) have opposite
/// signs (safeguarded Newton-bisection). Returns the parameter of the root.
double solveBracketedRoot(const std::array<double, 4>& f, double ta, double tb);

}  // namespace kinema::core
