#pragma once
// The body the inertial suit is worn on (docs/suit-protocol.md "Sensor slots", docs/angles.md "From sensors
// to joint angles"): the 17 sensor slots in the protocol's order, the suit skeleton (Kinema's default
// skeleton sized to the subject), which joint of it each sensor drives, and the calibration poses.
//
// Frames. Every sensor s has a body frame B_s: for the pelvis, sternum (thorax), thighs, shanks, feet,
// upper arms and forearms it is the segment's anatomical frame (X anterior, Y superior, Z right; core/
// SegmentFrames.h); the head and the clavicles take the thorax's axes, the hands the forearm's, as they
// stand in the N-pose. B_s is fixed to the suit joint the sensor drives: world rotation of that joint =
// q_RB(s) * conj(bodyFrame[s]), where q_RB(s) is the body frame in the room (Y up, the N-pose facing +Z).

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/SegmentFrames.h"
#include "core/Skeleton.h"
#include "core/SuitProtocol.h"

namespace kinema::core::suit {

/// The sensor slots of the 17-sensor suit, in the protocol's order (slot = sensor index on the wire).
enum class SensorSlot : int {
    Pelvis = 0,
    Sternum,
    Head,
    RightShoulder,
    RightUpperArm,
    RightForearm,
    RightHand,
    LeftShoulder,
    LeftUpperArm,
    LeftForearm,
    LeftHand,
    RightUpperLeg,
    RightLowerLeg,
    RightFoot,
    LeftUpperLeg,
    LeftLowerLeg,
    LeftFoot,
};

/// The index of a slot (0 .. kSensorCount-1) and back.
constexpr int sensorIndex(SensorSlot slot) { return static_cast<int>(slot); }
constexpr SensorSlot sensorSlot(int index) { return static_cast<SensorSlot>(index); }

/// Stable name: "pelvis", "sternum", "head", "right_shoulder", "right_upper_arm", ..., "left_foot".
std::string_view toString(SensorSlot slot);
/// Display name for messages and panels: "pelvis", "sternum (T8)", "right upper arm", ... (English: the
/// panels look it up in the program's vocabulary, ui/document/Vocabulary.h).
std::string_view displayName(SensorSlot slot);
/// displayName in the user's language (core/Translate.h), for the sentences core and io build: the
/// program's vocabulary's translation (context "kinema::ui::Vocabulary"), the same word the panels show.
std::string translatedDisplayName(SensorSlot slot);
/// Parses toString's output (case-insensitive); nullopt when unknown.
std::optional<SensorSlot> sensorSlotFromString(std::string_view text);

/// The sensor on the proximal neighbour segment (-1 for the pelvis): the sternum for the head and the
/// clavicles, the clavicle for the upper arm, the upper arm for the forearm, the forearm for the hand, the
/// pelvis for the thighs, then down each leg. Always a lower slot number.
int parentSensor(SensorSlot slot);
/// The segment whose anatomical axes the sensor's body frame takes (head and clavicles: the thorax;
/// hands: the forearm).
Segment axesSegment(SensorSlot slot);
/// True for the sensors on a segment with clinical axes of its own (pelvis, sternum, thighs, shanks, feet,
/// upper arms, forearms); false for the head, the clavicles and the hands.
bool onClinicalSegment(SensorSlot slot);
/// The joint role that a sensor without a clinical segment follows in a capture (head: Head; shoulders:
/// Clavicle; hands: Wrist) with its side; nullopt for the others.
std::optional<RoleKey> followedRole(SensorSlot slot);

/// The pose the subject stands in to calibrate: N-pose = the suit skeleton's rest pose (standing, legs
/// straight, arms hanging, palms in); T-pose = the same with both arms raised sideways to horizontal.
enum class CalibrationPose { NPose, TPose };
/// "n-pose" / "t-pose" (an id: metadata, options).
std::string_view toString(CalibrationPose pose);
/// "n-pose" / "t-pose" in the user's language (core/Translate.h), for sentences ("Hold still in the n-pose").
std::string translatedPoseName(CalibrationPose pose);
/// Parses "n-pose"/"npose"/"n" and "t-pose"/"tpose"/"t" (case-insensitive); nullopt when unknown.
std::optional<CalibrationPose> calibrationPoseFromString(std::string_view text);

/// Measured segment lengths (cm); unset ones follow the height.
struct SegmentLengths {
    std::optional<double> thighCm;     ///< hip joint centre to knee
    std::optional<double> shankCm;     ///< knee to ankle
    std::optional<double> upperArmCm;  ///< shoulder to elbow
    std::optional<double> forearmCm;   ///< elbow to wrist
    std::optional<double> footCm;      ///< ankle to the toe tip, along the floor
};

/// The suit skeleton: Kinema's default skeleton (core/DefaultSkeleton.h: centimetres, Y up, facing +Z, the
/// figure's left on +X, limbs in XZY channels) scaled to `heightCm`. With only the height it is exactly
/// makeDefaultSkeleton(heightCm), so isKinemaSkeleton() holds and its clinical neutral is known by
/// construction (its rest pose). A measured length replaces that bone (both sides alike): thigh and shank
/// also move the hips up or down so the feet stay on the floor; the foot length scales the ankle-to-toe
/// bones. Such a skeleton no longer has the default proportions, so isKinemaSkeleton() is false and
/// analyseClinically would calibrate a recording of it from the motion; its rest pose is still the N-pose
/// (limbs straight down), so suitSegmentCalibration() gives the same construction neutral for it.
/// Throws kinema::Error for a height or length that is not positive and finite (or implausible: a bone
/// longer than the height).
Skeleton makeSuitSkeleton(double heightCm, const SegmentLengths& lengths = {});

/// The clinical segment calibration of a suit skeleton taken from its rest pose (the N-pose), labelled as
/// the construction neutral: for makeSuitSkeleton(h) the same as core::calibrate() gives, and for a
/// skeleton with measured lengths the neutral the suit was calibrated on.
SegmentCalibration suitSegmentCalibration(const Skeleton& suitSkeleton);

/// Which joint of the suit skeleton each sensor drives, and the joints in between.
struct SuitBodyMap {
    std::array<int, kSensorCount> joint{};  ///< the joint each sensor's body frame is fixed to
    /// The sensor's body frame in its joint's frame (the anatomical frame at the rest pose).
    std::array<glm::dquat, kSensorCount> bodyFrame{};
    /// Uninstrumented joints whose world rotation is slerped halfway between two driven joints:
    /// Spine (between the pelvis and the sternum's Spine1) and Neck (between Spine1 and the head).
    struct Between {
        int joint = -1, from = -1, to = -1;
        double fraction = 0.5;
    };
    std::vector<Between> interpolated;
    /// Uninstrumented joints held at their rest orientation relative to the parent (the toes).
    std::vector<int> held;
};

/// The map for a suit skeleton (makeSuitSkeleton's joint names). Throws kinema::Error naming the joints
/// that are missing.
SuitBodyMap mapSuitBody(const Skeleton& suitSkeleton);

/// A frame row of the suit skeleton in the calibration pose: the rest pose (N-pose), or the T-pose (arms
/// abducted 90 degrees at the shoulder joints). Root at its rest offset.
std::vector<double> calibrationPoseRow(const Skeleton& suitSkeleton, CalibrationPose pose);

/// Every sensor's body frame in the room (q_RB) when the subject stands in `pose` facing +Z: what the
/// calibration solves each mounting offset against. The same for every makeSuitSkeleton height and length.
std::array<glm::dquat, kSensorCount> poseBodyFrames(CalibrationPose pose);

}  // namespace kinema::core::suit
