// Euler angles <-> matrices for all six intrinsic orders, gimbal lock and continuity.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/Rotation.h"

namespace kinema::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Closed-form single-axis rotations (column vectors, right-handed), independent of Rotation.cpp.
glm::dmat3 rx(double deg) {
    const double c = std::cos(deg * kPi / 180), s = std::sin(deg * kPi / 180);
    return glm::transpose(glm::dmat3(1, 0, 0, 0, c, -s, 0, s, c));  // rows written out, glm is column-major
}
glm::dmat3 ry(double deg) {
    const double c = std::cos(deg * kPi / 180), s = std::sin(deg * kPi / 180);
    return glm::transpose(glm::dmat3(c, 0, s, 0, 1, 0, -s, 0, c));
}
glm::dmat3 rz(double deg) {
    const double c = std::cos(deg * kPi / 180), s = std::sin(deg * kPi / 180);
    return glm::transpose(glm::dmat3(c, -s, 0, s, c, 0, 0, 0, 1));
}
glm::dmat3 r(Axis a, double deg) {
    return a == Axis::X ? rx(deg) : a == Axis::Y ? ry(deg) : rz(deg);
}

double maxDifference(const glm::dmat3& a, const glm::dmat3& b) {
    double d = 0;
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(a[c][k] - b[c][k]));
    return d;
}

TEST(Rotation, AxisRotationsAreRightHanded) {
    const glm::dvec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    EXPECT_LT(glm::length(axisRotation(Axis::Z, 90) * x - y), 1e-15);
    EXPECT_LT(glm::length(axisRotation(Axis::X, 90) * y - z), 1e-15);
    EXPECT_LT(glm::length(axisRotation(Axis::Y, 90) * z - x), 1e-15);
    for (Axis a : {Axis::X, Axis::Y, Axis::Z})
        EXPECT_LT(maxDifference(axisRotation(a, 37.5), r(a, 37.5)), 1e-15);
}

TEST(Rotation, OrdersNamesAndAxes) {
    for (RotationOrder o : kAllRotationOrders) {
        EXPECT_EQ(rotationOrderFromString(toString(o)), o);
        const auto axes = axesOf(o);
        EXPECT_EQ(rotationOrderFromAxes(axes[0], axes[1], axes[2]), o);
    }
    EXPECT_EQ(rotationOrderFromString("zxy"), RotationOrder::ZXY);
    EXPECT_FALSE(rotationOrderFromString("XXY").has_value());
    EXPECT_FALSE(rotationOrderFromString("XY").has_value());
    EXPECT_FALSE(rotationOrderFromAxes(Axis::X, Axis::Y, Axis::X).has_value());
}

TEST(Rotation, EulerToMatrixIsTheIntrinsicProductInListedOrder) {
    const glm::dvec3 angles(30, -45, 60);
    for (RotationOrder o : kAllRotationOrders) {
        const auto a = axesOf(o);
        const glm::dmat3 expected = r(a[0], angles[0]) * r(a[1], angles[1]) * r(a[2], angles[2]);
        EXPECT_LT(maxDifference(eulerToMatrix(o, angles), expected), 1e-14) << toString(o);
    }
    // ZXY with Z=90 then X=90: the x axis goes to y, the y axis goes to z.
    const glm::dmat3 m = eulerToMatrix(RotationOrder::ZXY, glm::dvec3(90, 90, 0));
    EXPECT_LT(glm::length(m * glm::dvec3(0, 1, 0) - glm::dvec3(0, 0, 1)), 1e-15);
    EXPECT_LT(glm::length(m * glm::dvec3(1, 0, 0) - glm::dvec3(0, 1, 0)), 1e-15);
}

TEST(Rotation, MatrixToEulerRoundTripsAllOrders) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> outer(-179.9, 179.9), middle(-89.9, 89.9);
    for (RotationOrder o : kAllRotationOrders) {
        for (int i = 0; i < 2000; ++i) {
            const glm::dvec3 angles(outer(rng), middle(rng), outer(rng));
            const glm::dvec3 back = matrixToEuler(o, eulerToMatrix(o, angles));
            EXPECT_LT(glm::length(back - angles), 1e-8)
                << toString(o) << " " << angles.x << " " << angles.y << " " << angles.z;
        }
    }
}

TEST(Rotation, GimbalLockPutsTheTwistInTheFirstAngle) {
    for (RotationOrder o : kAllRotationOrders) {
        for (double b : {90.0, -90.0}) {
            const glm::dmat3 m = eulerToMatrix(o, glm::dvec3(20, b, 35));
            const glm::dvec3 e = matrixToEuler(o, m);
            EXPECT_NEAR(e[1], b, 1e-6) << toString(o);
            EXPECT_EQ(e[2], 0.0) << toString(o);
            EXPECT_LT(maxDifference(eulerToMatrix(o, e), m), 1e-9) << toString(o);
        }
        // Near (not at) the singularity the decomposition still reproduces the matrix.
        const glm::dmat3 near = eulerToMatrix(o, glm::dvec3(-50, 89.9999999, 10));
        EXPECT_LT(maxDifference(eulerToMatrix(o, matrixToEuler(o, near)), near), 1e-7) << toString(o);
    }
}

TEST(Rotation, MatrixToEulerNearIsContinuous) {
    for (RotationOrder o : kAllRotationOrders) {
        // The first angle sweeps past +180: the near solution keeps climbing instead of jumping to -180.
        glm::dvec3 previous(170, 10, -20);
        for (double a = 170; a <= 400; a += 1.0) {
            const glm::dvec3 e = matrixToEulerNear(o, eulerToMatrix(o, glm::dvec3(a, 10, -20)), previous);
            EXPECT_NEAR(e[0], a, 1e-7) << toString(o);
            EXPECT_NEAR(e[1], 10, 1e-7);
            EXPECT_NEAR(e[2], -20, 1e-7);
            previous = e;
        }
        // The middle angle passes through 90: the other branch (a+180, 180-b, c+180) keeps it smooth.
        previous = glm::dvec3(30, 80, 40);
        for (double b = 80; b <= 100.5; b += 0.5) {
            const glm::dmat3 m = eulerToMatrix(o, glm::dvec3(30, b, 40));
            const glm::dvec3 e = matrixToEulerNear(o, m, previous);
            EXPECT_LT(maxDifference(eulerToMatrix(o, e), m), 1e-7) << toString(o) << " b=" << b;
            if (std::abs(b - 90) > 1) {
                EXPECT_LT(glm::length(e - previous), 5.0) << toString(o) << " b=" << b;
            }
            previous = e;
        }
        EXPECT_NEAR(previous[1], 100.5, 1e-6) << toString(o);
    }
}

}  // namespace
}  // namespace kinema::core
