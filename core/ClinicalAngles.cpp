#include "core/ClinicalAngles.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Error.h"
#include "core/Translate.h"

namespace kinema::core {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

constexpr std::array<std::array<std::string_view, 3>, kClinicalJointCount> kDofNames = {{
    {"flexion", "abduction", "internal_rotation"},
    {"flexion", "abduction", "internal_rotation"},
    {"dorsiflexion", "inversion", "internal_rotation"},
    {"flexion", "abduction", "internal_rotation"},
    {"flexion", "abduction", "pronation"},
}};

// Signs for the right side; the left side flips slots 1 and 2 (mirror about the sagittal plane).
constexpr std::array<std::array<double, 3>, kClinicalJointCount> kRightSigns = {{
    {1.0, -1.0, 1.0},   // hip: flexion about +Z(right), abduction moves the thigh to the right = -X rotation
    {-1.0, -1.0, 1.0},  // knee: flexion takes the shank backwards
    {1.0, 1.0, 1.0},    // ankle: dorsiflexion lifts the toes, inversion turns the sole to the left (medial)
    {1.0, -1.0, 1.0},   // shoulder: as the hip
    {1.0, -1.0, 1.0},   // elbow: flexion takes the hand forward; pronation = internal rotation of the forearm
}};

inline double nearestEquivalent(double angle, double reference) {
    const double d = reference - angle;
    return (d > -180.0 && d <= 180.0) ? angle : angle + 360.0 * std::round(d / 360.0);
}

constexpr double kCosSingularityMargin = 0.98480775301220802;  // cos(kSingularityMarginDeg)
static_assert(kSingularityMarginDeg == 10.0, "update kCosSingularityMargin");

// Z-X-Y Cardan angles (radians) of a unit quaternion: R = Rz(a) Rx(b) Ry(c).
inline glm::dvec3 cardanZXY(const glm::dquat& q, bool& nearLock) {
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    const double r21 = 2.0 * (y * z + w * x);
    const double r01 = 2.0 * (x * y - w * z), r11 = 1.0 - 2.0 * (x * x + z * z);
    const double r20 = 2.0 * (x * z - w * y), r22 = 1.0 - 2.0 * (x * x + y * y);
    const double sb = std::clamp(r21, -1.0, 1.0);
    const double cb = std::sqrt(r01 * r01 + r11 * r11);
    nearLock = std::abs(sb) > kCosSingularityMargin;
    if (cb > 1e-12) return {std::atan2(-r01, r11), std::asin(sb), std::atan2(-r20, r22)};
    const double r10 = 2.0 * (x * y + w * z), r00 = 1.0 - 2.0 * (y * y + z * z);
    return {std::atan2(r10, r00), std::asin(sb), 0.0};
}

inline glm::dquat axisQuat(int axis, double angleDeg) {
    const double h = 0.5 * angleDeg * kDegToRad;
    glm::dvec3 v(0.0);
    v[axis] = std::sin(h);
    return glm::dquat(std::cos(h), v.x, v.y, v.z);
}

// World rotation of `joint` for one row, walking up the parent chain (no allocation).
glm::dquat worldRotation(const Skeleton& s, const double* row, int joint) {
    glm::dquat q(1.0, 0.0, 0.0, 0.0);
    for (int j = joint; j >= 0; j = s.joint(j).parent) q = localRotation(s.joint(j), row) * q;
    return q;
}

// Proximal and distal segment indices per joint-side (index joint * 2 + side), as
// proximalSegment/distalSegment.
constexpr std::array<std::array<std::uint8_t, 2>, kClinicalJointCount* 2> kSegmentsOf = {
    {{0, 2}, {0, 3}, {2, 4}, {3, 5}, {4, 6}, {5, 7}, {1, 8}, {1, 9}, {8, 10}, {9, 11}}};

std::size_t pairIndex(ClinicalJoint joint, Side side) {
    return static_cast<std::size_t>(joint) * 2 + static_cast<std::size_t>(side);
}

}  // namespace

DofId dofOfColumn(int column) {
    DofId d;
    d.slot = column % 3;
    d.side = static_cast<Side>((column / 3) % 2);
    d.joint = static_cast<ClinicalJoint>(column / 6);
    return d;
}

std::string_view dofName(ClinicalJoint joint, int slot) {
    return kDofNames[static_cast<std::size_t>(joint)][static_cast<std::size_t>(slot)];
}

std::optional<int> dofSlotFromName(ClinicalJoint joint, std::string_view name) {
    for (int k = 0; k < 3; ++k)
        if (dofName(joint, k) == name) return k;
    return std::nullopt;
}

std::string columnName(DofId dof) {
    return std::string(toString(dof.joint)) + "_" + std::string(toString(dof.side)) + "_" +
           std::string(dofName(dof.joint, dof.slot));
}

double clinicalSign(ClinicalJoint joint, Side side, int slot) {
    const double s = kRightSigns[static_cast<std::size_t>(joint)][static_cast<std::size_t>(slot)];
    return (side == Side::Left && slot > 0) ? -s : s;
}

// Of the two equivalent Cardan triples of one orientation, (a, b, c) and (a + 180, 180 - b, c + 180), the
// one nearer the anatomical neutral (smaller |a| + |b| + |c|, each in (-180, 180]): arms hanging read small
// angles, an arm raised sideways past 90 degrees reads abduction > 90 rather than a half-turn of flexion
// and rotation. The branch of the previous frame is kept unless the other is nearer by kBranchHysteresisDeg
// (no flicker near the lock); on the same branch flexion and rotation are unwrapped (+-360) to follow the
// previous frame.
constexpr double kBranchHysteresisDeg = 10.0;

glm::dvec3 chooseCardanTriple(const glm::dvec3& principal, const double* previous, ClinicalJoint joint,
                              Side side) {
    // Fast path (nearly every frame of a walk): with |b| < 45 and |a|, |c| <= 90 the principal triple costs
    // at most 225, the other at least 315 (less the hysteresis, 305): the principal one wins, whatever the
    // previous branch was.
    if (std::abs(principal[1]) < 45.0 && std::abs(principal[0]) <= 90.0 && std::abs(principal[2]) <= 90.0) {
        glm::dvec3 chosen = principal;
        if (previous && std::abs(clinicalSign(joint, side, 1) * previous[1]) <= 90.0)
            for (int k = 0; k < 3; k += 2)
                chosen[k] = nearestEquivalent(chosen[k], clinicalSign(joint, side, k) * previous[k]);
        return chosen;
    }
    auto wrap = [](double v) { return nearestEquivalent(v, 0.0); };
    const glm::dvec3 a(wrap(principal[0]), principal[1], wrap(principal[2]));
    const glm::dvec3 b(wrap(principal[0] + 180.0), wrap(180.0 - principal[1]), wrap(principal[2] + 180.0));
    auto cost = [](const glm::dvec3& v) { return std::abs(v[0]) + std::abs(v[1]) + std::abs(v[2]); };
    double costA = cost(a), costB = cost(b);
    if (!previous) return costA <= costB ? a : b;
    glm::dvec3 prev;
    for (int k = 0; k < 3; ++k) prev[k] = clinicalSign(joint, side, k) * previous[k];
    const bool prevOnB = std::abs(prev[1]) > 90.0;
    (prevOnB ? costB : costA) -= kBranchHysteresisDeg;
    const bool takeB = costB < costA;
    glm::dvec3 chosen = takeB ? b : a;
    if (takeB == prevOnB)
        for (int k = 0; k < 3; k += 2) chosen[k] = nearestEquivalent(chosen[k], prev[k]);
    return chosen;
}

unsigned computeClinicalAngles(const SegmentCalibration& cal, const glm::dquat* world, const double* previous,
                               double* out) {
    unsigned lockMask = 0;
    // World anatomical frame of each segment, once (the thigh is distal at the hip, proximal at the knee).
    std::array<glm::dquat, kSegmentCount> anatomical;
    for (std::size_t k = 0; k < anatomical.size(); ++k) {
        const SegmentFrame& seg = cal.segments[k];
        if (seg.joint >= 0) anatomical[k] = world[seg.joint] * seg.anatomical;
    }
    for (ClinicalJoint joint : kAllClinicalJoints)
        for (Side side : kBothSides) {
            const int col = angleColumn(joint, side, 0);
            if (!cal.isAvailable(joint, side)) {
                out[col] = out[col + 1] = out[col + 2] = kNaN;
                continue;
            }
            const auto& pd = kSegmentsOf[pairIndex(joint, side)];
            const glm::dquat rel = glm::conjugate(anatomical[pd[0]]) * anatomical[pd[1]];
            bool nearLock = false;
            const glm::dvec3 cardan = cardanZXY(rel, nearLock) * kRadToDeg;
            if (nearLock) lockMask |= 1u << pairIndex(joint, side);
            const glm::dvec3 chosen = chooseCardanTriple(
                cardan, previous && !std::isnan(previous[col]) ? &previous[col] : nullptr, joint, side);
            // Rounding noise below 1e-9 degrees reads as an exact 0 (tables print "0.0", not "-0.0").
            for (int k = 0; k < 3; ++k) {
                const double v = clinicalSign(joint, side, k) * chosen[k];
                out[col + k] = std::abs(v) < 1e-9 ? 0.0 : v;
            }
        }
    return lockMask;
}

void ClinicalAngleSeries::addSingularMask(unsigned mask) {
    for (std::size_t i = 0; i < m_singular.size(); ++i)
        if (mask & (1u << i)) ++m_singular[i];
}

ClinicalAngleSeries computeClinicalAngleSeries(const SegmentCalibration& cal, const PoseCache& cache,
                                               double frameTimeSeconds) {
    ClinicalAngleSeries series(cache.frameCount(), frameTimeSeconds);
    for (ClinicalJoint j : kAllClinicalJoints)
        for (Side s : kBothSides) series.setAvailable(j, s, cal.isAvailable(j, s));
    for (std::size_t f = 0; f < cache.frameCount(); ++f) {
        const unsigned mask = computeClinicalAngles(cal, cache.rotations(f),
                                                    f ? series.frame(f - 1) : nullptr, series.frame(f));
        if (mask) series.addSingularMask(mask);
    }
    return series;
}

int channelJoint(const SegmentCalibration& cal, ClinicalJoint joint, Side side) {
    return cal.isAvailable(joint, side) ? cal.segment(distalSegment(joint, side)).joint : -1;
}

std::array<double, 3> solveRotationChannels(const Skeleton& s, const SegmentCalibration& cal,
                                            const double* row, ClinicalJoint joint, Side side,
                                            const glm::dvec3& desiredDeg) {
    if (!cal.isAvailable(joint, side))
        throw Error(core::format(core::translate("kinema::core::ClinicalAngles",
                                                 "no clinical angles for the %1 (its joints were not found)"),
                                 {std::string(toString(side)) + " " + std::string(toString(joint))}));
    const SegmentFrame& p = cal.segment(proximalSegment(joint, side));
    const SegmentFrame& d = cal.segment(distalSegment(joint, side));
    const Joint& dj = s.joint(d.joint);
    if (!dj.rotationOrder)
        throw Error(core::format(
            core::translate("kinema::core::ClinicalAngles",
                            "joint %1 has %2 rotation channels; setting the %3 angles needs three"),
            {dj.name, std::to_string(dj.rotationCount), std::string(toString(joint))}));
    glm::dvec3 cardan;
    for (int k = 0; k < 3; ++k) cardan[k] = clinicalSign(joint, side, k) * desiredDeg[k];
    const glm::dquat rel = axisQuat(2, cardan[0]) * axisQuat(0, cardan[1]) * axisQuat(1, cardan[2]);
    const glm::dquat proxWorld = worldRotation(s, row, p.joint) * p.anatomical;
    const glm::dquat distJointWorld = proxWorld * rel * glm::conjugate(d.anatomical);
    const glm::dquat parentWorld =
        dj.parent >= 0 ? worldRotation(s, row, dj.parent) : glm::dquat(1.0, 0.0, 0.0, 0.0);
    const glm::dquat local = glm::normalize(glm::conjugate(parentWorld) * distJointWorld);
    glm::dvec3 current;
    for (int k = 0; k < 3; ++k) current[k] = row[dj.rotationColumn[static_cast<std::size_t>(k)]];
    const glm::dvec3 e = matrixToEulerNear(*dj.rotationOrder, glm::mat3_cast(local), current);
    return {e[0], e[1], e[2]};
}

void setClinicalAngles(const Skeleton& s, const SegmentCalibration& cal, double* row, ClinicalJoint joint,
                       Side side, const glm::dvec3& desiredDeg) {
    const std::array<double, 3> v = solveRotationChannels(s, cal, row, joint, side, desiredDeg);
    const Joint& dj = s.joint(channelJoint(cal, joint, side));
    for (std::size_t k = 0; k < 3; ++k) row[dj.rotationColumn[k]] = v[k];
}

void setClinicalAngles(const Skeleton& s, const SegmentCalibration& cal, Motion& motion, std::size_t first,
                       std::size_t count, ClinicalJoint joint, Side side, const glm::dvec3* desiredDeg) {
    if (first + count > motion.frameCount())
        throw Error(core::format(
            core::translate("kinema::core::ClinicalAngles", "frames %1..%2 beyond the motion's %3"),
            {std::to_string(first), std::to_string(first + count), std::to_string(motion.frameCount())}));
    for (std::size_t i = 0; i < count; ++i)
        setClinicalAngles(s, cal, motion.frame(first + i), joint, side, desiredDeg[i]);
}

}  // namespace kinema::core
