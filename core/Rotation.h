#pragma once
// Rotation orders and Euler-angle maths. Angles are in degrees unless a name says otherwise.
// Convention (as BVH): intrinsic rotations applied in the listed order, column vectors,
// R = R(axis1, a1) * R(axis2, a2) * R(axis3, a3) maps child coordinates to parent coordinates.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace kinema::core {

/// A principal axis.
enum class Axis : std::uint8_t { X = 0, Y = 1, Z = 2 };

/// The six Tait-Bryan orders, named by the axis sequence of the intrinsic rotations.
enum class RotationOrder : std::uint8_t { XYZ, XZY, YXZ, YZX, ZXY, ZYX };

/// All six orders, for loops in tests and converters.
inline constexpr std::array<RotationOrder, 6> kAllRotationOrders = {
    RotationOrder::XYZ, RotationOrder::XZY, RotationOrder::YXZ,
    RotationOrder::YZX, RotationOrder::ZXY, RotationOrder::ZYX};

/// The three axes of an order, first applied (leftmost factor) first.
std::array<Axis, 3> axesOf(RotationOrder order);
/// "XYZ", "ZXY", ...
std::string_view toString(RotationOrder order);
/// Parses "XYZ" etc. (upper or lower case); nullopt when it is not one of the six.
std::optional<RotationOrder> rotationOrderFromString(std::string_view text);
/// The order whose axes are a, b, c; nullopt when two of them are equal.
std::optional<RotationOrder> rotationOrderFromAxes(Axis a, Axis b, Axis c);

/// Rotation about one axis by angleDeg (right-handed).
glm::dmat3 axisRotation(Axis axis, double angleDeg);

/// R = R(a1, angles[0]) * R(a2, angles[1]) * R(a3, angles[2]) with (a1, a2, a3) = axesOf(order).
/// angles are in degrees, listed in the order's own sequence (not x, y, z).
glm::dmat3 eulerToMatrix(RotationOrder order, const glm::dvec3& anglesDeg);

/// Inverse of eulerToMatrix: angles in the order's sequence, degrees; the middle angle lies in
/// [-90, 90]. Near the singularity (|middle| = 90) the first angle takes the whole twist.
glm::dvec3 matrixToEuler(RotationOrder order, const glm::dmat3& rotation);

/// Like matrixToEuler, but among equivalent solutions picks the one nearest to `previousDeg`
/// (including adding multiples of 360 to each angle), so time series stay continuous.
glm::dvec3 matrixToEulerNear(RotationOrder order, const glm::dmat3& rotation, const glm::dvec3& previousDeg);

}  // namespace kinema::core
