#pragma once
// Anatomical segment frames from the skeleton's geometry (docs/angles.md). Every frame is right-handed
// with X anterior, Y superior (along the segment from its distal to its proximal joint), Z to the body's
// right, on both sides. A segment's frame is fixed to the BVH joint that moves it:
//   world anatomical frame at time t = worldRotation(joint, t) * anatomical.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/JointRoles.h"
#include "core/Skeleton.h"

namespace kinema::core {

/// The joints with clinical angles.
enum class ClinicalJoint : std::uint8_t { Hip = 0, Knee, Ankle, Shoulder, Elbow };
inline constexpr int kClinicalJointCount = 5;
inline constexpr std::array<ClinicalJoint, kClinicalJointCount> kAllClinicalJoints = {
    ClinicalJoint::Hip, ClinicalJoint::Knee, ClinicalJoint::Ankle, ClinicalJoint::Shoulder,
    ClinicalJoint::Elbow};
/// "hip", "knee", "ankle", "shoulder", "elbow".
std::string_view toString(ClinicalJoint joint);
/// Parses toString's output (case-insensitive); nullopt when unknown.
std::optional<ClinicalJoint> clinicalJointFromString(std::string_view text);

/// Body segments. Sided segments: left at the even index, right at the odd one after them.
enum class Segment : std::uint8_t {
    Pelvis = 0,
    Thorax,
    ThighLeft,
    ThighRight,
    ShankLeft,
    ShankRight,
    FootLeft,
    FootRight,
    UpperArmLeft,
    UpperArmRight,
    ForearmLeft,
    ForearmRight,
};
inline constexpr int kSegmentCount = 12;

/// Proximal and distal segments of a clinical joint (hip: pelvis -> thigh; shoulder: thorax -> upper arm).
Segment proximalSegment(ClinicalJoint joint, Side side);
Segment distalSegment(ClinicalJoint joint, Side side);

/// One segment's anatomical frame, relative to the world rotation of the joint that moves it.
struct SegmentFrame {
    int joint = -1;                             ///< skeleton joint moving the segment, -1 if not found
    glm::dquat anatomical{1.0, 0.0, 0.0, 0.0};  ///< anatomical axes in that joint's frame
};

/// Everything needed to compute (and invert) clinical angles for one skeleton: the segment frames fixed at
/// a calibration pose (the rest pose, or a chosen reference frame), and what could not be found.
struct SegmentCalibration {
    std::array<SegmentFrame, kSegmentCount> segments{};
    /// Per joint-side (index joint * 2 + side): both its segments were found.
    std::array<bool, kClinicalJointCount * 2> available{};
    glm::dvec3 forward{0.0}, up{0.0}, right{0.0};  ///< body axes at the calibration pose, world
    std::optional<std::size_t> referenceFrame;     ///< the frame taken as zero; nullopt: the rest pose
    JointRoleMap roles;                            ///< the roles used
    std::vector<std::string> messages;             ///< what is missing and why, for the user

    const SegmentFrame& segment(Segment s) const { return segments[static_cast<std::size_t>(s)]; }
    bool isAvailable(ClinicalJoint joint, Side side) const {
        return available[static_cast<std::size_t>(joint) * 2 + static_cast<std::size_t>(side)];
    }
};

/// Builds the segment frames. Body axes: right = right hip - left hip (or the shoulders), up = thorax (or
/// head, shoulders) minus pelvis made orthogonal to right, forward = up x right. Thigh, shank, upper arm and
/// forearm: the body frame swung (minimal rotation) so that Y lies along the segment (proximal minus distal
/// joint); pelvis and thorax: the body frame; foot: the shank's frame (ankle zero at the calibration pose).
/// So straight legs and arms read zero at the rest pose, and a T-pose reads 90 degrees shoulder abduction.
/// With a reference frame (calibrationRow given) every joint reads zero there except the shoulder, whose
/// elevation stays geometric (thigh, shank, foot take the body frame, the forearm the upper arm's).
/// `calibrationRow` null = the rest pose (all channels zero); else that frame row, with `referenceFrame`
/// recorded. Never throws: what cannot be built is named in `messages` and left unavailable.
SegmentCalibration calibrateSegments(const Skeleton& skeleton, const JointRoleMap& roles,
                                     const double* calibrationRow = nullptr,
                                     std::optional<std::size_t> referenceFrame = std::nullopt);

}  // namespace kinema::core
