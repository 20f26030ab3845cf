#include "core/GaitKinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Error.h"
#include "core/Rotation.h"
#include "core/Translate.h"

namespace kinema::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The sources of the hip, knee and ankle variables (docs/gait.md): Plug-in Gait value = sign * Kinema angle.
struct SourceEntry {
    GaitVariable variable;
    GaitClinicalSource source;
};
constexpr std::array<SourceEntry, 7> kSources = {{
    {GaitVariable::HipFlexion, {ClinicalJoint::Hip, 0, 1.0}},
    {GaitVariable::HipAdduction, {ClinicalJoint::Hip, 1, -1.0}},
    {GaitVariable::HipRotation, {ClinicalJoint::Hip, 2, 1.0}},
    {GaitVariable::KneeFlexion, {ClinicalJoint::Knee, 0, 1.0}},
    {GaitVariable::KneeAdduction, {ClinicalJoint::Knee, 1, -1.0}},
    {GaitVariable::KneeRotation, {ClinicalJoint::Knee, 2, 1.0}},
    {GaitVariable::AnkleDorsiflexion, {ClinicalJoint::Ankle, 0, 1.0}},
}};

std::optional<glm::dvec3> horizontalUnit(const glm::dvec3& v, const glm::dvec3& up) {
    const glm::dvec3 h = v - glm::dot(v, up) * up;
    const double n = glm::length(h);
    if (!(n > 1e-9)) return std::nullopt;
    return h / n;
}

glm::dvec3 unitUp(const SegmentCalibration& calibration) {
    const glm::dvec3 v = calibration.neutral.vertical;
    const double n = glm::length(v);
    return n > 0.0 ? v / n : glm::dvec3(0.0, 1.0, 0.0);
}

// World anatomical frame of a segment at a frame (columns: anterior, superior, right).
glm::dmat3 segmentWorld(const PoseCache& poses, const SegmentFrame& seg, std::size_t frame) {
    return glm::mat3_cast(poses.rotation(frame, seg.joint) * seg.anatomical);
}

}  // namespace

double meanLegLength(const PoseCache& poses, const JointRoleMap& roles) {
    for (Side side : kBothSides) {
        const int hip = roles.joint(Role::Hip, side), knee = roles.joint(Role::Knee, side),
                  ankle = roles.joint(Role::Ankle, side);
        if (hip < 0 || knee < 0 || ankle < 0) continue;
        const std::size_t n = poses.frameCount();
        const std::size_t samples = std::min<std::size_t>(n, 64);
        double sum = 0.0;
        for (std::size_t k = 0; k < samples; ++k) {
            const std::size_t f = samples > 1 ? k * (n - 1) / (samples - 1) : 0;
            sum += glm::length(poses.position(f, hip) - poses.position(f, knee)) +
                   glm::length(poses.position(f, knee) - poses.position(f, ankle));
        }
        return samples ? sum / static_cast<double>(samples) : 0.0;
    }
    return 0.0;
}

namespace {

// A horizontal unit vector perpendicular to `up`, for when nothing else is known.
glm::dvec3 anyHorizontal(const glm::dvec3& up) {
    if (auto h = horizontalUnit(glm::dvec3(0.0, 0.0, 1.0), up)) return *h;
    return *horizontalUnit(glm::dvec3(1.0, 0.0, 0.0), up);
}

}  // namespace

std::optional<GaitClinicalSource> clinicalSourceOf(GaitVariable variable) {
    for (const SourceEntry& e : kSources)
        if (e.variable == variable) return e.source;
    return std::nullopt;
}

std::optional<GaitVariable> gaitVariableOfDof(ClinicalJoint joint, int slot, double* sign) {
    for (const SourceEntry& e : kSources)
        if (e.source.joint == joint && e.source.slot == slot) {
            if (sign) *sign = e.source.sign;
            return e.variable;
        }
    return std::nullopt;
}

glm::dvec3 progressionCardan(const glm::dmat3& segmentWorld, const glm::dvec3& direction,
                             const glm::dvec3& up) {
    const glm::dvec3 u = glm::normalize(up);
    const auto d = horizontalUnit(direction, u);
    if (!d) return glm::dvec3(kNaN);
    const glm::dmat3 progression(*d, u, glm::cross(*d, u));  // columns: anterior, superior, right
    // The segment in the progression frame, decomposed as Rz(a) Rx(b) Ry(c).
    return matrixToEuler(RotationOrder::ZXY, glm::transpose(progression) * segmentWorld);
}

glm::dvec3 pelvisAnglesLeft(const glm::dmat3& pelvisWorld, const glm::dvec3& direction,
                            const glm::dvec3& up) {
    const glm::dvec3 abc = progressionCardan(pelvisWorld, direction, up);
    // Rz(a) > 0 lifts the anterior axis (posterior tilt); Rx(b) > 0 lowers the right side; Ry(c) > 0 moves
    // the right side forward.
    return {-abc[0], abc[1], -abc[2]};
}

double footProgression(const glm::dmat3& footWorld, const glm::dvec3& direction, const glm::dvec3& up,
                       Side side) {
    // Ry(c) > 0 turns the anterior axis toward the left: internal for the right foot, external for the left.
    const double c = progressionCardan(footWorld, direction, up)[2];
    return side == Side::Right ? c : -c;
}

std::vector<glm::dvec3> walkingDirections(const PoseCache& poses, const SegmentCalibration& calibration,
                                          double frameTimeSeconds) {
    const std::size_t n = poses.frameCount();
    std::vector<glm::dvec3> out(n);
    if (n == 0) return out;
    const glm::dvec3 up = unitUp(calibration);
    const glm::dvec3 fallback = horizontalUnit(calibration.forward, up).value_or(anyHorizontal(up));
    const SegmentFrame& pelvis = calibration.segment(Segment::Pelvis);
    const int pelvisJoint = pelvis.joint >= 0 ? pelvis.joint : calibration.roles.joint(Role::Pelvis);
    if (pelvisJoint < 0) {
        std::fill(out.begin(), out.end(), fallback);
        return out;
    }
    const double dt = frameTimeSeconds > 0.0 ? frameTimeSeconds : 1.0 / 30.0;
    const auto half = static_cast<std::size_t>(std::max(1.0, std::round(0.5 / dt)));
    const double leg = meanLegLength(poses, calibration.roles);
    const double slow = 0.05 * leg, fast = 0.15 * leg;  // file units per second
    for (std::size_t f = 0; f < n; ++f) {
        glm::dvec3 facing = fallback;
        if (pelvis.joint >= 0)
            facing = horizontalUnit(segmentWorld(poses, pelvis, f)[0], up).value_or(fallback);
        const std::size_t a = f >= half ? f - half : 0, b = std::min(n - 1, f + half);
        if (b == a) {
            out[f] = facing;
            continue;
        }
        glm::dvec3 v = (poses.position(b, pelvisJoint) - poses.position(a, pelvisJoint)) /
                       (dt * static_cast<double>(b - a));
        v -= glm::dot(v, up) * up;
        const double speed = glm::length(v);
        const double w =
            fast > slow ? std::clamp((speed - slow) / (fast - slow), 0.0, 1.0) : (speed > 0.0 ? 1.0 : 0.0);
        if (w <= 0.0) {
            out[f] = facing;
            continue;
        }
        const glm::dvec3 moving = v / speed;
        out[f] = horizontalUnit(w * moving + (1.0 - w) * facing, up).value_or(moving);
    }
    return out;
}

GaitVariableSeries computeGaitVariables(const ClinicalAngleSeries& angles, const PoseCache& poses,
                                        const SegmentCalibration& calibration,
                                        const std::vector<glm::dvec3>& directions) {
    const std::size_t n = poses.frameCount();
    if (angles.frameCount() != n || directions.size() != n)
        throw Error(core::format(
            core::translate("kinema::core::GaitKinematics",
                            "gait variables: %1 frames of angles, %2 of poses and %3 walking "
                            "directions (they must be the same)"),
            {std::to_string(angles.frameCount()), std::to_string(n), std::to_string(directions.size())}));
    GaitVariableSeries out;
    out.frameCount = n;
    out.values.assign(n * kGaitColumnCount, kNaN);
    const glm::dvec3 up = unitUp(calibration);
    const SegmentFrame& pelvis = calibration.segment(Segment::Pelvis);
    std::array<const SegmentFrame*, 2> feet{};
    for (Side side : kBothSides) {
        const SegmentFrame& foot =
            calibration.segment(side == Side::Left ? Segment::FootLeft : Segment::FootRight);
        if (foot.joint >= 0 && angles.available(ClinicalJoint::Ankle, side))
            feet[static_cast<std::size_t>(side)] = &foot;
    }
    for (std::size_t f = 0; f < n; ++f) {
        double* row = out.values.data() + f * kGaitColumnCount;
        const double* a = angles.frame(f);
        for (Side side : kBothSides) {
            for (const SourceEntry& e : kSources)
                if (angles.available(e.source.joint, side))
                    row[gaitColumn(e.variable, side)] =
                        e.source.sign * a[angleColumn(e.source.joint, side, e.source.slot)];
            if (const SegmentFrame* foot = feet[static_cast<std::size_t>(side)])
                row[gaitColumn(GaitVariable::FootProgression, side)] =
                    footProgression(segmentWorld(poses, *foot, f), directions[f], up, side);
        }
        if (pelvis.joint >= 0) {
            const glm::dvec3 p = pelvisAnglesLeft(segmentWorld(poses, pelvis, f), directions[f], up);
            for (Side side : kBothSides) {
                const double s = side == Side::Left ? 1.0 : -1.0;
                row[gaitColumn(GaitVariable::PelvisTilt, side)] = p[0];
                row[gaitColumn(GaitVariable::PelvisObliquity, side)] = s * p[1];
                row[gaitColumn(GaitVariable::PelvisRotation, side)] = s * p[2];
            }
        }
    }
    return out;
}

}  // namespace kinema::core
