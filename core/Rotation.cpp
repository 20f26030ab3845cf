#include "core/Rotation.h"

#include <algorithm>
#include <cmath>

namespace kinema::core {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;

constexpr std::array<std::array<Axis, 3>, 6> kOrderAxes = {{
    {Axis::X, Axis::Y, Axis::Z},
    {Axis::X, Axis::Z, Axis::Y},
    {Axis::Y, Axis::X, Axis::Z},
    {Axis::Y, Axis::Z, Axis::X},
    {Axis::Z, Axis::X, Axis::Y},
    {Axis::Z, Axis::Y, Axis::X},
}};
constexpr std::array<std::string_view, 6> kOrderNames = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};

int index(Axis a) { return static_cast<int>(a); }

// Nearest value to `reference` among angle + k*360.
double nearestEquivalent(double angle, double reference) {
    return angle + 360.0 * std::round((reference - angle) / 360.0);
}

}  // namespace

std::array<Axis, 3> axesOf(RotationOrder order) { return kOrderAxes[static_cast<std::size_t>(order)]; }

std::string_view toString(RotationOrder order) { return kOrderNames[static_cast<std::size_t>(order)]; }

std::optional<RotationOrder> rotationOrderFromString(std::string_view text) {
    if (text.size() != 3) return std::nullopt;
    Axis axes[3];
    for (int i = 0; i < 3; ++i) {
        char c = text[static_cast<std::size_t>(i)];
        if (c == 'x' || c == 'X') axes[i] = Axis::X;
        else if (c == 'y' || c == 'Y') axes[i] = Axis::Y;
        else if (c == 'z' || c == 'Z') axes[i] = Axis::Z;
        else return std::nullopt;
    }
    return rotationOrderFromAxes(axes[0], axes[1], axes[2]);
}

std::optional<RotationOrder> rotationOrderFromAxes(Axis a, Axis b, Axis c) {
    for (std::size_t i = 0; i < kOrderAxes.size(); ++i)
        if (kOrderAxes[i][0] == a && kOrderAxes[i][1] == b && kOrderAxes[i][2] == c)
            return static_cast<RotationOrder>(i);
    return std::nullopt;
}

glm::dmat3 axisRotation(Axis axis, double angleDeg) {
    const double r = angleDeg * kDegToRad;
    const double c = std::cos(r), s = std::sin(r);
    glm::dmat3 m(1.0);  // glm is column-major: m[col][row]
    switch (axis) {
        case Axis::X:
            m[1][1] = c; m[2][1] = -s;
            m[1][2] = s; m[2][2] = c;
            break;
        case Axis::Y:
            m[0][0] = c; m[2][0] = s;
            m[0][2] = -s; m[2][2] = c;
            break;
        case Axis::Z:
            m[0][0] = c; m[1][0] = -s;
            m[0][1] = s; m[1][1] = c;
            break;
    }
    return m;
}

glm::dmat3 eulerToMatrix(RotationOrder order, const glm::dvec3& anglesDeg) {
    const auto axes = axesOf(order);
    return axisRotation(axes[0], anglesDeg[0]) * axisRotation(axes[1], anglesDeg[1]) *
           axisRotation(axes[2], anglesDeg[2]);
}

glm::dvec3 matrixToEuler(RotationOrder order, const glm::dmat3& m) {
    // For R = R_i(a) R_j(b) R_k(c) with (i, j, k) a permutation of (0, 1, 2) and parity e = +1 for a cyclic
    // (even) permutation, -1 otherwise: R[i][k] (row i, col k) = e * sin(b).
    const auto axes = axesOf(order);
    const int i = index(axes[0]), j = index(axes[1]), k = index(axes[2]);
    const double e = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
    auto at = [&m](int row, int col) { return m[col][row]; };
    const double sb = std::clamp(e * at(i, k), -1.0, 1.0);
    double a, b, c;
    b = std::asin(sb);
    const double cb = std::sqrt(at(i, i) * at(i, i) + at(i, j) * at(i, j));
    if (cb > 1e-12) {
        a = std::atan2(-e * at(j, k), at(k, k));
        c = std::atan2(-e * at(i, j), at(i, i));
    } else {
        // Gimbal lock: only a +/- c is defined; put it all in a.
        c = 0.0;
        a = std::atan2(e * at(k, j), at(j, j));
    }
    return glm::dvec3(a, b, c) * kRadToDeg;
}

glm::dvec3 matrixToEulerNear(RotationOrder order, const glm::dmat3& rotation, const glm::dvec3& previousDeg) {
    const glm::dvec3 first = matrixToEuler(order, rotation);
    // The other solution of a Tait-Bryan decomposition: (a + 180, 180 - b, c + 180).
    const glm::dvec3 second(first[0] + 180.0, 180.0 - first[1], first[2] + 180.0);
    auto fit = [&previousDeg](glm::dvec3 v) {
        for (int n = 0; n < 3; ++n) v[n] = nearestEquivalent(v[n], previousDeg[n]);
        return v;
    };
    const glm::dvec3 a = fit(first), b = fit(second);
    const glm::dvec3 da = a - previousDeg, db = b - previousDeg;
    return glm::dot(da, da) <= glm::dot(db, db) ? a : b;
}

}  // namespace kinema::core
