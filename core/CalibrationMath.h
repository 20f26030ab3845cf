#pragma once
// The small geometry of core/MotionCalibration.cpp: frames from two directions, means of rotations and of
// directions, the file axis nearest a direction, sides swapped. Internal to the calibration, not an interface.

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/JointRoles.h"
#include "core/SegmentFrames.h"

namespace kinema::core::calibration {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;
// Fewer bent or flat frames than this and the axis falls back to its neighbour's.
constexpr std::size_t kMinFrames = 5;

inline Segment sided(Segment left, Side side) {
    return static_cast<Segment>(static_cast<int>(left) + static_cast<int>(side));
}

inline double angleDeg(const glm::dvec3& a, const glm::dvec3& b) {
    const double la = glm::length(a), lb = glm::length(b);
    if (la < 1e-12 || lb < 1e-12) return 0.0;
    return std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0)) * kRadToDeg;
}

// Right-handed frame (X = Y x Z) with one axis (`exactAxis` 1 = Y or 2 = Z) along `exact` and the other of
// Y, Z as near `hint` as orthogonality allows; nullopt when they are (nearly) parallel.
inline std::optional<glm::dquat> frameFrom(int exactAxis, const glm::dvec3& exact, const glm::dvec3& hint) {
    const double le = glm::length(exact);
    if (le < 1e-12) return std::nullopt;
    const glm::dvec3 e = exact / le;
    glm::dvec3 h = hint - glm::dot(hint, e) * e;
    const double lh = glm::length(h);
    if (lh < 1e-9 * std::max(1.0, glm::length(hint))) return std::nullopt;
    h /= lh;
    const glm::dvec3 y = exactAxis == 1 ? e : h, z = exactAxis == 1 ? h : e;
    return glm::normalize(glm::quat_cast(glm::dmat3(glm::cross(y, z), y, z)));
}
inline std::optional<glm::dquat> frameYZ(const glm::dvec3& y, const glm::dvec3& z) {
    return frameFrom(1, y, z);
}
inline std::optional<glm::dquat> frameZY(const glm::dvec3& z, const glm::dvec3& y) {
    return frameFrom(2, z, y);
}

// `frame` turned by the minimal rotation that lays its Y axis along `y`.
inline glm::dquat swungOnto(const glm::dquat& frame, const glm::dvec3& y) {
    const glm::dvec3 u = frame * glm::dvec3(0.0, 1.0, 0.0);
    const glm::dvec3 v = glm::normalize(y);
    const double d = glm::dot(u, v);
    glm::dquat q;
    if (d < -1.0 + 1e-12) {
        const glm::dvec3 axis = frame * glm::dvec3(1.0, 0.0, 0.0);
        q = glm::dquat(0.0, axis.x, axis.y, axis.z);
    } else {
        const glm::dvec3 c = glm::cross(u, v);
        q = glm::normalize(glm::dquat(1.0 + d, c.x, c.y, c.z));
    }
    return glm::normalize(q * frame);
}

// Mean of unit quaternions, each sign-aligned with the running reference (twice: with the first sample,
// then with that mean). A fixed rotation applied to every sample rotates the mean the same way.
class QuatMean {
public:
    void add(const glm::dquat& q) { m_samples.push_back(q); }
    std::size_t count() const { return m_samples.size(); }
    std::optional<glm::dquat> mean() const {
        if (m_samples.empty()) return std::nullopt;
        glm::dquat ref = m_samples.front();
        for (int pass = 0; pass < 2; ++pass) {
            glm::dquat sum(0.0, 0.0, 0.0, 0.0);
            for (const glm::dquat& q : m_samples) sum += glm::dot(q, ref) < 0.0 ? -q : q;
            if (glm::length(sum) < 1e-12) return std::nullopt;
            ref = glm::normalize(sum);
        }
        return ref;
    }

private:
    std::vector<glm::dquat> m_samples;
};

// Mean of vectors; the result is normalised when asked for.
struct VecMean {
    glm::dvec3 sum{0.0};
    std::size_t n = 0;
    void add(const glm::dvec3& v) {
        const double l = glm::length(v);
        if (l < 1e-12) return;
        sum += v / l;
        ++n;
    }
    std::optional<glm::dvec3> unit() const {
        if (n == 0 || glm::length(sum) < 1e-9 * static_cast<double>(n)) return std::nullopt;
        return glm::normalize(sum);
    }
};

inline std::string sideWord(Side s) {
    return std::string(toString(s));
}

inline JointRoleMap swapSides(const JointRoleMap& in) {
    JointRoleMap out = in;
    for (const RoleKey& k : allRoleKeys()) {
        if (!isSided(k.role)) continue;
        const Side other = k.side == Side::Left ? Side::Right : Side::Left;
        out.set(k, in.joint(k.role, other));
    }
    return out;
}

// The file axis (+-X, +-Y, +-Z) nearest to `v`: every exporter writes one of them as up, and a subject who
// bends, kneels or lies down for part of a capture tilts the mean trunk direction.
inline glm::dvec3 snapToAxis(const glm::dvec3& v) {
    int best = 0;
    for (int k = 1; k < 3; ++k)
        if (std::abs(v[k]) > std::abs(v[best])) best = k;
    glm::dvec3 axis(0.0);
    axis[best] = v[best] > 0.0 ? 1.0 : -1.0;
    return axis;
}

inline std::string axisName(const glm::dvec3& v) {
    for (int k = 0; k < 3; ++k)
        if (std::abs(std::abs(v[k]) - 1.0) < 1e-12) return std::string(v[k] > 0 ? "+" : "-") + "XYZ"[k];
    char buf[64];
    std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.2f)", v.x, v.y, v.z);
    return buf;
}

}  // namespace kinema::core::calibration
