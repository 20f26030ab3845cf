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

#include "core/ForwardKinematics.h"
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

/// Where the zero of every clinical angle comes from (docs/angles.md, "Neutral").
struct Neutral {
    enum class Kind : std::uint8_t {
        Motion,          ///< functional calibration from frames of the motion itself (the default)
        ReferenceFrame,  ///< a frame the user chose reads zero
        Construction,    ///< Kinema's own skeleton: its standing rest pose is the neutral by construction
        RestPose,        ///< the zero-channel pose (only when there is no motion to learn from)
    };
    Kind kind = Kind::RestPose;
    std::optional<std::size_t> referenceFrame;  ///< with Kind::ReferenceFrame
    /// Frames of the motion that defined each axis, per side [left, right]: knees and elbows bent by more
    /// than kBentJointDeg (their flexion axes), feet flat on the floor (their level).
    std::array<std::size_t, 2> bentKneeFrames{}, bentElbowFrames{}, flatFootFrames{};
    std::size_t sampledFrames = 0;   ///< frames of the motion examined
    glm::dvec3 vertical{0.0, 1.0, 0.0};  ///< world up used to level the feet (unit, file axes)
    std::string description;         ///< one line for captions, tables and JSON
};
/// "motion", "reference_frame", "construction", "rest_pose".
std::string_view toString(Neutral::Kind kind);

/// A knee or elbow bent by more than this (degrees, three-point angle of its joints) defines its flexion axis.
inline constexpr double kBentJointDeg = 20.0;

/// Everything needed to compute (and invert) clinical angles for one skeleton: the segment frames (each
/// fixed to the joint that moves it), the neutral they were calibrated on, and what could not be found.
struct SegmentCalibration {
    std::array<SegmentFrame, kSegmentCount> segments{};
    /// Per joint-side (index joint * 2 + side): both its segments were found.
    std::array<bool, kClinicalJointCount * 2> available{};
    glm::dvec3 forward{0.0}, up{0.0}, right{0.0};  ///< body axes at the calibration pose, world
    std::optional<std::size_t> referenceFrame;     ///< the frame taken as zero; nullopt: none
    Neutral neutral;                               ///< where the zero comes from
    JointRoleMap roles;                            ///< the roles used (sides swapped when `sidesSwapped`)
    bool sidesSwapped = false;                     ///< the file's left and right were swapped (or mirrored)
    std::vector<std::string> messages;             ///< what is missing and why, for the user
    /// Plain sentences where the file's geometry contradicted anatomy and what was used instead (shown
    /// beside the numbers: CLI, the table's caption, JSON).
    std::vector<std::string> checks;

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

/// Adds to `cal.messages` the roles the clinical angles need that `roles` lacks (head, toes and clavicles
/// are optional).
void noteMissingRoles(SegmentCalibration& cal, const JointRoleMap& roles);
/// Sets `cal.available` from the segments found and names the joint-sides without angles in `messages`.
void markAvailability(SegmentCalibration& cal);

/// Options of calibrateFromMotion.
struct MotionCalibrationOptions {
    double frameTimeSeconds = 1.0 / 30.0;  ///< for the feet's speed
    /// Every joint but the shoulder's elevation reads zero at this frame (the user's choice).
    std::optional<std::size_t> referenceFrame;
    std::size_t maxSampledFrames = 4096;  ///< frames examined, evenly spread over the motion
};

/// Segment frames from the motion alone (docs/angles.md, "Segment frames" and "Neutral"): long axes from
/// the joint positions, the knees' and elbows' flexion axes from the frames where they bend, the feet
/// levelled in the frames where they stand flat, the pelvis and thorax from the hip and shoulder lines
/// cross-checked against each other and against the knees; each carried to the frames in between by the
/// joint that moves the segment. The same world motion written with any other per-joint rest orientation
/// gives the same frames (to rounding). Swapped or mirrored sides are detected (the knees bend forward for
/// the facing the names imply) and the roles' sides exchanged, said in `checks`. Never throws.
SegmentCalibration calibrateFromMotion(const Skeleton& skeleton, const JointRoleMap& roles, const PoseCache& poses,
                                       const MotionCalibrationOptions& options = {});

/// True when `skeleton` is Kinema's own default skeleton (core/DefaultSkeleton.h) at any height: same
/// joints, channels and proportions. Its calibration is known by construction.
bool isKinemaSkeleton(const Skeleton& skeleton);

}  // namespace kinema::core
