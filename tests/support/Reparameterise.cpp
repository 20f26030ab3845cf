#include "support/Reparameterise.h"

#include <cctype>
#include <cmath>
#include <random>
#include <string>

#include "core/Error.h"
#include "core/ForwardKinematics.h"
#include "core/Rotation.h"

namespace kinema::test {
namespace {

const glm::dquat kIdentity(1.0, 0.0, 0.0, 0.0);

bool isExactIdentity(const glm::dquat& q) {
    return (q.w == 1.0 || q.w == -1.0) && q.x == 0.0 && q.y == 0.0 && q.z == 0.0;
}

bool hasPartialPositions(const core::Joint& joint) {
    int n = 0;
    for (int c : joint.positionColumn) n += c >= 0 ? 1 : 0;
    return n != 0 && n != 3;
}

bool startsWith(std::string_view s, std::string_view prefix) {
    return s.substr(0, prefix.size()) == prefix;
}
bool endsWith(std::string_view s, std::string_view suffix) {
    return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

// Minimal rotation taking unit vector `from` to unit vector `to`; both at most 90 degrees apart, so the
// half-way construction is well conditioned.
glm::dquat minimalRotation(const glm::dvec3& from, const glm::dvec3& to) {
    return glm::normalize(glm::dquat(1.0 + glm::dot(from, to), glm::cross(from, to)));
}

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

double nearestEquivalentDeg(double angle, double reference) {
    return angle + 360.0 * std::round((reference - angle) / 360.0);
}

// core::matrixToEulerNear, polished so that the angles give back `m` to about an ulp also near the
// singularity (|middle| = 90 degrees). There matrixToEuler loses digits: its middle angle comes from an asin
// (up to about 1e-8 rad off), and its first and third angles are each taken from entries of size
// cos(middle), so each is off by about 1e-16 / cos(middle) on its own (4e-9 file units seen in a Rokoko
// capture). Kept from matrixToEulerNear: the solution (which of the two, which multiples of 360) and the
// first angle. The middle angle is recomputed with atan2; the third from what is left of `m` once the first
// two are removed, so it absorbs the first angle's error.
glm::dvec3 eulerNear(core::RotationOrder order, const glm::dmat3& m, const glm::dvec3& previousDeg) {
    glm::dvec3 e = core::matrixToEulerNear(order, m, previousDeg);
    const auto axes = core::axesOf(order);
    const int i = static_cast<int>(axes[0]), j = static_cast<int>(axes[1]), k = static_cast<int>(axes[2]);
    const double parity = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
    auto at = [](const glm::dmat3& r, int row, int col) { return r[col][row]; };  // glm: r[column][row]
    const double b = std::atan2(parity * at(m, i, k), std::hypot(at(m, i, i), at(m, i, j))) * kRadToDeg;
    const double first = nearestEquivalentDeg(b, e[1]), second = nearestEquivalentDeg(180.0 - b, e[1]);
    e[1] = std::abs(first - e[1]) <= std::abs(second - e[1]) ? first : second;
    // What is left is a rotation about axis k: angle from its 2x2 block in the plane (p, q), p -> q positive.
    const glm::dmat3 rest =
        glm::transpose(core::axisRotation(axes[0], e[0]) * core::axisRotation(axes[1], e[1])) * m;
    const int p = (k + 1) % 3, q = (k + 2) % 3;
    const double c = std::atan2(at(rest, q, p) - at(rest, p, q), at(rest, p, p) + at(rest, q, q)) * kRadToDeg;
    e[2] = nearestEquivalentDeg(c, e[2]);
    return e;
}

}  // namespace

bool acceptsRestRotation(const core::Skeleton& skeleton, int joint) {
    const core::Joint& j = skeleton.joint(joint);
    if (j.isEndSite || !j.rotationOrder) return false;
    for (int c : skeleton.children(joint)) {
        const core::Joint& child = skeleton.joint(c);
        if (child.isEndSite) continue;
        if (!child.rotationOrder || hasPartialPositions(child)) return false;
    }
    return true;
}

Reexpressed withRestRotations(const core::Skeleton& skeleton, const core::Motion& motion,
                              const std::vector<glm::dquat>& restRotation) {
    const int n = skeleton.jointCount();
    if (restRotation.size() != static_cast<std::size_t>(n))
        throw Error("withRestRotations: " + std::to_string(restRotation.size()) + " rest rotations for " +
                    std::to_string(n) + " joints");
    if (motion.channelCount() != static_cast<std::size_t>(skeleton.channelCount()))
        throw Error("withRestRotations: the motion does not fit the skeleton");
    std::vector<glm::dquat> rest(restRotation.size(), kIdentity);
    std::vector<bool> identity(restRotation.size(), true);
    for (int j = 0; j < n; ++j) {
        const auto i = static_cast<std::size_t>(j);
        if (isExactIdentity(restRotation[i])) continue;
        if (!acceptsRestRotation(skeleton, j))
            throw Error("withRestRotations: joint " + skeleton.joint(j).name +
                        " cannot take a rest rotation (End Site, fewer than three rotation axes, or a child "
                        "with too few rotation channels or a partial set of position channels)");
        rest[i] = glm::normalize(restRotation[i]);
        identity[i] = false;
    }

    Reexpressed out;
    std::vector<core::Joint> joints = skeleton.joints();
    for (core::Joint& j : joints)
        if (j.parent >= 0) j.offset = glm::conjugate(rest[static_cast<std::size_t>(j.parent)]) * j.offset;
    out.skeleton = core::Skeleton(std::move(joints));
    out.motion = motion;

    std::vector<glm::dvec3> previous(static_cast<std::size_t>(n), glm::dvec3(0.0));
    for (std::size_t f = 0; f < motion.frameCount(); ++f) {
        const double* row = motion.frame(f);
        double* newRow = out.motion.frame(f);
        for (int ji = 0; ji < n; ++ji) {
            const core::Joint& j = skeleton.joint(ji);
            const auto i = static_cast<std::size_t>(ji);
            const bool parentTurned = j.parent >= 0 && !identity[static_cast<std::size_t>(j.parent)];
            const glm::dquat parentRest = parentTurned ? rest[static_cast<std::size_t>(j.parent)] : kIdentity;
            // Position channels: all three or none when the parent is turned (acceptsRestRotation); a root's
            // and those under an unturned parent stay as they are (already copied).
            if (parentTurned && j.positionColumn[0] >= 0) {
                const glm::dvec3 t(row[j.positionColumn[0]], row[j.positionColumn[1]],
                                   row[j.positionColumn[2]]);
                const glm::dvec3 turned = glm::conjugate(parentRest) * t;
                for (int a = 0; a < 3; ++a) newRow[j.positionColumn[static_cast<std::size_t>(a)]] = turned[a];
            }
            if (j.isEndSite || (identity[i] && !parentTurned)) continue;  // rotation values kept
            const glm::dquat local = glm::conjugate(parentRest) * core::localRotation(j, row) * rest[i];
            const glm::dvec3 e = eulerNear(*j.rotationOrder, glm::mat3_cast(local), previous[i]);
            previous[i] = e;
            for (int k = 0; k < 3; ++k) newRow[j.rotationColumn[static_cast<std::size_t>(k)]] = e[k];
        }
    }
    return out;
}

std::vector<glm::dquat> randomRestRotations(const core::Skeleton& skeleton, std::uint32_t seed) {
    // Shoemake's uniform rotation from three uniforms in (0, 1); mt19937's raw numbers are the same on every
    // standard library (std::normal_distribution's are not).
    std::mt19937 rng(seed);
    auto uniform = [&rng] { return (static_cast<double>(rng()) + 0.5) / 4294967296.0; };
    constexpr double kTwoPi = 6.28318530717958647692;
    std::vector<glm::dquat> rest(static_cast<std::size_t>(skeleton.jointCount()), kIdentity);
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        if (!acceptsRestRotation(skeleton, j)) continue;
        const double u1 = uniform(), u2 = uniform(), u3 = uniform();
        const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
        rest[static_cast<std::size_t>(j)] =
            glm::normalize(glm::dquat(a * std::sin(kTwoPi * u2), a * std::cos(kTwoPi * u2),
                                      b * std::sin(kTwoPi * u3), b * std::cos(kTwoPi * u3)));
    }
    return rest;
}

bool isRightSide(std::string_view name) {
    if (name.find("Right") != std::string_view::npos || name.find("right") != std::string_view::npos)
        return true;
    if (startsWith(name, "R_") || startsWith(name, "r_")) return true;
    if (name.size() >= 3 && name[0] == 'R' && std::isupper(static_cast<unsigned char>(name[1])) &&
        std::islower(static_cast<unsigned char>(name[2])))
        return true;
    for (std::string_view suffix : {"_R", "_r", ".R", ".r"})
        if (endsWith(name, suffix)) return true;
    return name.find("_R_") != std::string_view::npos || name.find("_r_") != std::string_view::npos;
}

std::vector<bool> rightSideJoints(const core::Skeleton& skeleton) {
    std::vector<bool> right(static_cast<std::size_t>(skeleton.jointCount()), false);
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const core::Joint& joint = skeleton.joint(j);
        right[static_cast<std::size_t>(j)] =
            isRightSide(joint.name) || (joint.parent >= 0 && right[static_cast<std::size_t>(joint.parent)]);
    }
    return right;
}

int mayaStyleAimChild(const core::Skeleton& skeleton, int joint) {
    int endSite = -1;
    for (int c : skeleton.children(joint)) {
        const core::Joint& child = skeleton.joint(c);
        if (glm::length(child.offset) <= 1e-9) continue;
        if (!child.isEndSite) return c;
        if (endSite < 0) endSite = c;
    }
    return endSite;
}

std::vector<glm::dquat> mayaStyleRestRotations(const core::Skeleton& skeleton) {
    const std::vector<bool> right = rightSideJoints(skeleton);
    std::vector<glm::dquat> rest(static_cast<std::size_t>(skeleton.jointCount()), kIdentity);
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        if (!acceptsRestRotation(skeleton, j)) continue;
        const int aim = mayaStyleAimChild(skeleton, j);
        if (aim < 0) continue;
        // C maps the new local axis (+-X) to the bone direction in the file's joint frame.
        const glm::dvec3 bone = glm::normalize(skeleton.joint(aim).offset);
        glm::dvec3 axis(right[static_cast<std::size_t>(j)] ? -1.0 : 1.0, 0.0, 0.0);
        glm::dquat halfTurn = kIdentity;
        if (glm::dot(axis, bone) < 0.0) {
            halfTurn = glm::dquat(0.0, 0.0, 1.0, 0.0);  // half turn about Y: +-X to -+X
            axis = -axis;
        }
        rest[static_cast<std::size_t>(j)] = glm::normalize(minimalRotation(axis, bone) * halfTurn);
    }
    return rest;
}

Reexpressed mirrored(const core::Skeleton& skeleton, const core::Motion& motion, int axis) {
    if (axis < 0 || axis > 2) throw Error("mirrored: axis " + std::to_string(axis) + " is not 0, 1 or 2");
    if (motion.channelCount() != static_cast<std::size_t>(skeleton.channelCount()))
        throw Error("mirrored: the motion does not fit the skeleton");
    Reexpressed out;
    std::vector<core::Joint> joints = skeleton.joints();
    for (core::Joint& j : joints) j.offset[axis] = -j.offset[axis];
    out.skeleton = core::Skeleton(std::move(joints));
    out.motion = motion;
    // M R_b(angle) M = R_b(angle) for b == axis, R_b(-angle) otherwise; positions: component `axis` negated.
    std::vector<std::size_t> negated;
    for (const core::Joint& j : skeleton.joints())
        for (std::size_t k = 0; k < j.channels.size(); ++k) {
            const core::Channel c = j.channels[k];
            const bool onAxis = static_cast<int>(core::axisOf(c)) == axis;
            if (core::isRotation(c) != onAxis)
                negated.push_back(static_cast<std::size_t>(j.firstChannel) + k);
        }
    for (std::size_t f = 0; f < out.motion.frameCount(); ++f) {
        double* row = out.motion.frame(f);
        for (std::size_t column : negated) row[column] = -row[column];
    }
    return out;
}

}  // namespace kinema::test
