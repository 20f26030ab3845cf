#include "core/SegmentFrames.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/ForwardKinematics.h"
#include "core/Translate.h"

namespace kinema::core {
namespace {

constexpr std::array<std::string_view, kClinicalJointCount> kJointNames = {"hip", "knee", "ankle", "shoulder",
                                                                           "elbow"};

Segment sided(Segment left, Side side) {
    return static_cast<Segment>(static_cast<int>(left) + static_cast<int>(side));
}

// Minimal rotation taking unit vector u onto unit vector v; a half turn about `fallbackAxis` when opposite.
glm::dquat swing(const glm::dvec3& u, const glm::dvec3& v, const glm::dvec3& fallbackAxis) {
    const double d = glm::dot(u, v);
    if (d < -1.0 + 1e-12) return glm::dquat(0.0, fallbackAxis.x, fallbackAxis.y, fallbackAxis.z);
    const glm::dvec3 c = glm::cross(u, v);
    return glm::normalize(glm::dquat(1.0 + d, c.x, c.y, c.z));
}

struct Pose {
    std::vector<glm::dvec3> positions;
    std::vector<glm::dquat> rotations;
};

// Position of the point ending the segment that starts at `joint`: the role's joint if known, else the
// first child of `joint` (an End Site counts). nullopt when neither exists.
std::optional<glm::dvec3> distalPoint(const Skeleton& s, const Pose& pose, int joint, int roleJoint) {
    if (roleJoint >= 0) return pose.positions[static_cast<std::size_t>(roleJoint)];
    const auto kids = s.children(joint);
    if (kids.empty()) return std::nullopt;
    return pose.positions[static_cast<std::size_t>(kids.front())];
}

}  // namespace

std::string_view toString(ClinicalJoint joint) {
    return kJointNames[static_cast<std::size_t>(joint)];
}

std::optional<ClinicalJoint> clinicalJointFromString(std::string_view text) {
    std::string low;
    for (char c : text) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (ClinicalJoint j : kAllClinicalJoints)
        if (toString(j) == low) return j;
    return std::nullopt;
}

Segment proximalSegment(ClinicalJoint joint, Side side) {
    switch (joint) {
        case ClinicalJoint::Hip:
            return Segment::Pelvis;
        case ClinicalJoint::Knee:
            return sided(Segment::ThighLeft, side);
        case ClinicalJoint::Ankle:
            return sided(Segment::ShankLeft, side);
        case ClinicalJoint::Shoulder:
            return Segment::Thorax;
        case ClinicalJoint::Elbow:
            return sided(Segment::UpperArmLeft, side);
    }
    return Segment::Pelvis;
}

Segment distalSegment(ClinicalJoint joint, Side side) {
    switch (joint) {
        case ClinicalJoint::Hip:
            return sided(Segment::ThighLeft, side);
        case ClinicalJoint::Knee:
            return sided(Segment::ShankLeft, side);
        case ClinicalJoint::Ankle:
            return sided(Segment::FootLeft, side);
        case ClinicalJoint::Shoulder:
            return sided(Segment::UpperArmLeft, side);
        case ClinicalJoint::Elbow:
            return sided(Segment::ForearmLeft, side);
    }
    return Segment::Pelvis;
}

void noteMissingRoles(SegmentCalibration& cal, const JointRoleMap& roles) {
    std::vector<RoleKey> keys;
    for (const RoleKey& k : roles.missing())
        if (k.role != Role::Head && k.role != Role::Toe && k.role != Role::Clavicle) keys.push_back(k);
    if (const std::string missing = describeMissingRoles(keys); !missing.empty()) cal.messages.push_back(missing);
}

void markAvailability(SegmentCalibration& cal) {
    std::vector<std::string> unavailable;
    for (ClinicalJoint j : kAllClinicalJoints)
        for (Side side : kBothSides) {
            const bool ok = cal.segment(proximalSegment(j, side)).joint >= 0 &&
                            cal.segment(distalSegment(j, side)).joint >= 0;
            cal.available[static_cast<std::size_t>(j) * 2 + static_cast<std::size_t>(side)] = ok;
            if (!ok) unavailable.push_back(std::string(toString(j)) + " " + std::string(toString(side)));
        }
    if (!unavailable.empty()) {
        std::string names;
        for (std::size_t i = 0; i < unavailable.size(); ++i) names += (i ? ", " : "") + unavailable[i];
        cal.messages.push_back(core::format(
            core::translate("kinema::core::SegmentFrames", "no clinical angles for: %1"), {names}));
    }
}

SegmentCalibration calibrateSegments(const Skeleton& s, const JointRoleMap& roles,
                                     const double* calibrationRow,
                                     std::optional<std::size_t> referenceFrame) {
    SegmentCalibration cal;
    cal.roles = roles;
    cal.referenceFrame = calibrationRow ? referenceFrame : std::nullopt;
    cal.neutral.kind = calibrationRow ? Neutral::Kind::ReferenceFrame : Neutral::Kind::RestPose;
    cal.neutral.referenceFrame = cal.referenceFrame;
    cal.neutral.description =
        calibrationRow
            ? (referenceFrame ? core::format(core::translate("kinema::core::SegmentFrames", "frame %1"),
                                             {std::to_string(*referenceFrame)})
                              : core::translate("kinema::core::SegmentFrames", "a chosen frame"))
            : core::translate("kinema::core::SegmentFrames", "the zero-channel rest pose");
    Pose pose;
    pose.positions.resize(static_cast<std::size_t>(s.jointCount()));
    pose.rotations.resize(pose.positions.size());
    if (s.jointCount() == 0) {
        cal.messages.push_back(core::translate("kinema::core::SegmentFrames", "the skeleton has no joints"));
        return cal;
    }
    computeWorldPose(s, calibrationRow, pose.positions.data(), pose.rotations.data());
    auto pos = [&](int j) { return pose.positions[static_cast<std::size_t>(j)]; };
    auto rot = [&](int j) { return pose.rotations[static_cast<std::size_t>(j)]; };
    auto role = [&](Role r, Side side = Side::Left) { return roles.joint(r, side); };

    noteMissingRoles(cal, roles);

    // Body axes.
    glm::dvec3 right(0.0);
    if (role(Role::Hip, Side::Left) >= 0 && role(Role::Hip, Side::Right) >= 0)
        right = pos(role(Role::Hip, Side::Right)) - pos(role(Role::Hip, Side::Left));
    else if (role(Role::Shoulder, Side::Left) >= 0 && role(Role::Shoulder, Side::Right) >= 0)
        right = pos(role(Role::Shoulder, Side::Right)) - pos(role(Role::Shoulder, Side::Left));
    if (glm::length(right) < 1e-9) {
        cal.messages.push_back(
            core::translate("kinema::core::SegmentFrames",
                            "cannot tell left from right: neither both hips nor both shoulders "
                            "were found"));
        return cal;
    }
    right = glm::normalize(right);
    std::optional<glm::dvec3> top, bottom;
    if (role(Role::Thorax) >= 0)
        top = pos(role(Role::Thorax));
    else if (role(Role::Head) >= 0)
        top = pos(role(Role::Head));
    else if (role(Role::Shoulder, Side::Left) >= 0 && role(Role::Shoulder, Side::Right) >= 0)
        top = 0.5 * (pos(role(Role::Shoulder, Side::Left)) + pos(role(Role::Shoulder, Side::Right)));
    if (role(Role::Hip, Side::Left) >= 0 && role(Role::Hip, Side::Right) >= 0)
        bottom = 0.5 * (pos(role(Role::Hip, Side::Left)) + pos(role(Role::Hip, Side::Right)));
    else if (role(Role::Pelvis) >= 0)
        bottom = pos(role(Role::Pelvis));
    glm::dvec3 up(0.0, 1.0, 0.0);
    if (top && bottom && glm::length(*top - *bottom) > 1e-9)
        up = *top - *bottom;
    else if (role(Role::Knee, Side::Left) >= 0 && role(Role::Knee, Side::Right) >= 0 && bottom)
        up = *bottom - 0.5 * (pos(role(Role::Knee, Side::Left)) + pos(role(Role::Knee, Side::Right)));
    else
        cal.messages.push_back(core::translate(
            "kinema::core::SegmentFrames", "no trunk or legs to find the up direction: using the file's +Y"));
    up -= glm::dot(up, right) * right;
    if (glm::length(up) < 1e-9) {
        cal.messages.push_back(core::translate("kinema::core::SegmentFrames",
                                               "the up direction is parallel to the left-right direction"));
        return cal;
    }
    up = glm::normalize(up);
    const glm::dvec3 forward = glm::cross(up, right);
    cal.forward = forward;
    cal.up = up;
    cal.right = right;
    const glm::dquat body = glm::normalize(glm::quat_cast(glm::dmat3(forward, up, right)));

    auto setSegment = [&](Segment seg, int joint, const glm::dquat& worldFrame) {
        SegmentFrame& f = cal.segments[static_cast<std::size_t>(seg)];
        f.joint = joint;
        f.anatomical = glm::normalize(glm::conjugate(rot(joint)) * worldFrame);
    };
    // A long segment starting at `joint`: the body frame swung so that Y points from the distal end to joint.
    // `noLength`: the message when the segment has no length, "the left thigh has no length (joint %1)".
    auto longSegment = [&](Segment seg, int joint, int distalRole,
                           const std::string& noLength) -> std::optional<glm::dquat> {
        if (joint < 0) return std::nullopt;
        const auto end = distalPoint(s, pose, joint, distalRole);
        if (!end || glm::length(pos(joint) - *end) < 1e-9) {
            cal.messages.push_back(core::format(noLength, {s.joint(joint).name}));
            return std::nullopt;
        }
        // At a chosen reference frame every joint reads zero except the shoulder's elevation: the segment
        // then takes its proximal neighbour's frame (the body frame for legs, the upper arm's for the
        // forearm).
        const bool upperArm = seg == Segment::UpperArmLeft || seg == Segment::UpperArmRight;
        const bool forearm = seg == Segment::ForearmLeft || seg == Segment::ForearmRight;
        glm::dquat frame = swing(up, glm::normalize(pos(joint) - *end), forward) * body;
        if (calibrationRow && forearm) {
            const SegmentFrame& arm = cal.segments[static_cast<std::size_t>(seg) - 2];
            if (arm.joint >= 0) frame = rot(arm.joint) * arm.anatomical;
        } else if (calibrationRow && !upperArm) {
            frame = body;
        }
        setSegment(seg, joint, frame);
        return frame;
    };

    if (role(Role::Pelvis) >= 0) setSegment(Segment::Pelvis, role(Role::Pelvis), body);
    if (role(Role::Thorax) >= 0) setSegment(Segment::Thorax, role(Role::Thorax), body);
    for (Side side : kBothSides) {
        const bool left = side == Side::Left;
        longSegment(
            sided(Segment::ThighLeft, side), role(Role::Hip, side), role(Role::Knee, side),
            left
                ? core::translate("kinema::core::SegmentFrames", "the left thigh has no length (joint %1)")
                : core::translate("kinema::core::SegmentFrames", "the right thigh has no length (joint %1)"));
        const auto shank = longSegment(
            sided(Segment::ShankLeft, side), role(Role::Knee, side), role(Role::Ankle, side),
            left
                ? core::translate("kinema::core::SegmentFrames", "the left shank has no length (joint %1)")
                : core::translate("kinema::core::SegmentFrames", "the right shank has no length (joint %1)"));
        if (shank && role(Role::Ankle, side) >= 0)
            setSegment(sided(Segment::FootLeft, side), role(Role::Ankle, side), *shank);
        longSegment(sided(Segment::UpperArmLeft, side), role(Role::Shoulder, side), role(Role::Elbow, side),
                    left ? core::translate("kinema::core::SegmentFrames",
                                           "the left upper arm has no length (joint %1)")
                         : core::translate("kinema::core::SegmentFrames",
                                           "the right upper arm has no length (joint %1)"));
        longSegment(
            sided(Segment::ForearmLeft, side), role(Role::Elbow, side), role(Role::Wrist, side),
            left ? core::translate("kinema::core::SegmentFrames", "the left forearm has no length (joint %1)")
                 : core::translate("kinema::core::SegmentFrames",
                                   "the right forearm has no length (joint %1)"));
    }
    markAvailability(cal);
    return cal;
}

}  // namespace kinema::core
