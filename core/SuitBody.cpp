#include "core/SuitBody.h"

#include <cctype>
#include <cmath>
#include <string>

#include "core/CurveBake.h"
#include "core/DefaultSkeleton.h"
#include "core/Error.h"
#include "core/ForwardKinematics.h"
#include "core/JointRoles.h"
#include "core/Translate.h"

namespace kinema::core::suit {
namespace {

struct SlotNames {
    const char* id;
    const char* display;
};
constexpr std::array<SlotNames, kSensorCount> kSlotNames = {{
    {"pelvis", "pelvis"},
    {"sternum", "sternum (T8)"},
    {"head", "head"},
    {"right_shoulder", "right shoulder"},
    {"right_upper_arm", "right upper arm"},
    {"right_forearm", "right forearm"},
    {"right_hand", "right hand"},
    {"left_shoulder", "left shoulder"},
    {"left_upper_arm", "left upper arm"},
    {"left_forearm", "left forearm"},
    {"left_hand", "left hand"},
    {"right_upper_leg", "right upper leg"},
    {"right_lower_leg", "right lower leg"},
    {"right_foot", "right foot"},
    {"left_upper_leg", "left upper leg"},
    {"left_lower_leg", "left lower leg"},
    {"left_foot", "left foot"},
}};

// The suit joint (makeDefaultSkeleton's names) each sensor drives, in slot order.
constexpr std::array<const char*, kSensorCount> kSlotJoints = {
    "Hips",         "Spine1",       "Head",       "RightShoulder", "RightArm",     "RightForeArm",
    "RightHand",    "LeftShoulder", "LeftArm",    "LeftForeArm",   "LeftHand",     "RightUpLeg",
    "RightLeg",     "RightFoot",    "LeftUpLeg",  "LeftLeg",       "LeftFoot"};

// The segment whose anatomical axes each sensor's body frame takes (the head and clavicles: the thorax's;
// the hands: the forearm's).
constexpr std::array<Segment, kSensorCount> kSlotSegments = {
    Segment::Pelvis,       Segment::Thorax,       Segment::Thorax,       Segment::Thorax,
    Segment::UpperArmRight, Segment::ForearmRight, Segment::ForearmRight, Segment::Thorax,
    Segment::UpperArmLeft, Segment::ForearmLeft,  Segment::ForearmLeft,  Segment::ThighRight,
    Segment::ShankRight,   Segment::FootRight,    Segment::ThighLeft,    Segment::ShankLeft,
    Segment::FootLeft};

constexpr std::array<int, kSensorCount> kParentSensors = {-1, 0, 1, 1, 3, 4, 5, 1, 7, 8, 9, 0, 11, 12, 0, 14, 15};

// Default skeleton lengths for a 170 cm figure (core/DefaultSkeleton.cpp).
constexpr double kReferenceHeightCm = 170.0;
constexpr double kThigh170 = 0.245 * 170.0;
constexpr double kShank170 = 0.246 * 170.0;
constexpr double kUpperArm170 = 0.186 * 170.0;
constexpr double kForearm170 = 0.146 * 170.0;
constexpr double kToeForward170 = 13.5, kToeTipForward170 = 5.5;  // ankle to toe joint, toe joint to tip
// T-pose: the arms raised sideways by this much at the shoulder joints.
constexpr double kTPoseAbductionDeg = 90.0;

std::string lower(std::string_view text) {
    std::string out;
    for (char c : text) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

// Error(sentence() with the length as %1 and the height as %2) unless 0 < cm < heightCm / 2; `sentence`
// looks the sentence up (core/Translate.h) and is called only then.
template <class Sentence>
void checkLength(double cm, double heightCm, Sentence sentence) {
    if (!std::isfinite(cm) || cm <= 0.0 || cm >= heightCm * 0.5)
        throw Error(core::format(sentence(), {std::to_string(cm), std::to_string(heightCm)}));
}

int findJoint(const Skeleton& s, const char* name, std::string& missing) {
    const int j = s.find(name);
    if (j < 0) missing += (missing.empty() ? "" : ", ") + std::string(name);
    return j;
}

}  // namespace

std::string_view toString(SensorSlot slot) {
    return kSlotNames[static_cast<std::size_t>(slot)].id;
}

std::string_view displayName(SensorSlot slot) {
    return kSlotNames[static_cast<std::size_t>(slot)].display;
}

std::string translatedDisplayName(SensorSlot slot) {
    // The names are the vocabulary's words (ui/document/Vocabulary.cpp lists them for lupdate).
    return core::translate("kinema::ui::Vocabulary", kSlotNames[static_cast<std::size_t>(slot)].display);
}

std::optional<SensorSlot> sensorSlotFromString(std::string_view text) {
    const std::string low = lower(text);
    for (int i = 0; i < kSensorCount; ++i)
        if (low == kSlotNames[static_cast<std::size_t>(i)].id) return sensorSlot(i);
    return std::nullopt;
}

int parentSensor(SensorSlot slot) {
    return kParentSensors[static_cast<std::size_t>(slot)];
}

Segment axesSegment(SensorSlot slot) {
    return kSlotSegments[static_cast<std::size_t>(slot)];
}

bool onClinicalSegment(SensorSlot slot) {
    return !followedRole(slot).has_value();
}

std::optional<RoleKey> followedRole(SensorSlot slot) {
    switch (slot) {
        case SensorSlot::Head:
            return RoleKey{Role::Head, Side::Left};
        case SensorSlot::RightShoulder:
            return RoleKey{Role::Clavicle, Side::Right};
        case SensorSlot::LeftShoulder:
            return RoleKey{Role::Clavicle, Side::Left};
        case SensorSlot::RightHand:
            return RoleKey{Role::Wrist, Side::Right};
        case SensorSlot::LeftHand:
            return RoleKey{Role::Wrist, Side::Left};
        default:
            return std::nullopt;
    }
}

std::string_view toString(CalibrationPose pose) {
    return pose == CalibrationPose::TPose ? "t-pose" : "n-pose";
}

std::string translatedPoseName(CalibrationPose pose) {
    return pose == CalibrationPose::TPose ? core::translate("kinema::core::SuitBody", "t-pose")
                                          : core::translate("kinema::core::SuitBody", "n-pose");
}

std::optional<CalibrationPose> calibrationPoseFromString(std::string_view text) {
    const std::string low = lower(text);
    if (low == "n-pose" || low == "npose" || low == "n") return CalibrationPose::NPose;
    if (low == "t-pose" || low == "tpose" || low == "t") return CalibrationPose::TPose;
    return std::nullopt;
}

Skeleton makeSuitSkeleton(double heightCm, const SegmentLengths& lengths) {
    if (!std::isfinite(heightCm) || heightCm <= 0.0)
        throw Error(core::format(
            core::translate("kinema::core::SuitBody",
                            "the subject's height must be a positive number of centimetres (got %1)"),
            {std::to_string(heightCm)}));
    Skeleton base = makeDefaultSkeleton(heightCm);
    if (!lengths.thighCm && !lengths.shankCm && !lengths.upperArmCm && !lengths.forearmCm && !lengths.footCm)
        return base;
    const double s = heightCm / kReferenceHeightCm;
    std::vector<Joint> joints = base.joints();
    auto joint = [&](const std::string& name) -> Joint& {
        return joints[static_cast<std::size_t>(base.find(name))];
    };
    double legChange = 0.0;
    if (lengths.thighCm) {
        checkLength(*lengths.thighCm, heightCm, [] {
            return core::translate(
                "kinema::core::SuitBody",
                "the measured thigh length (%1 cm) must be positive and below half the height "
                "(%2 cm)");
        });
        legChange += *lengths.thighCm - kThigh170 * s;
    }
    if (lengths.shankCm) {
        checkLength(*lengths.shankCm, heightCm, [] {
            return core::translate(
                "kinema::core::SuitBody",
                "the measured shank length (%1 cm) must be positive and below half the height "
                "(%2 cm)");
        });
        legChange += *lengths.shankCm - kShank170 * s;
    }
    if (lengths.upperArmCm)
        checkLength(*lengths.upperArmCm, heightCm, [] {
            return core::translate(
                "kinema::core::SuitBody",
                "the measured upper arm length (%1 cm) must be positive and below half the "
                "height (%2 cm)");
        });
    if (lengths.forearmCm)
        checkLength(*lengths.forearmCm, heightCm, [] {
            return core::translate(
                "kinema::core::SuitBody",
                "the measured forearm length (%1 cm) must be positive and below half the height "
                "(%2 cm)");
        });
    if (lengths.footCm)
        checkLength(*lengths.footCm, heightCm, [] {
            return core::translate(
                "kinema::core::SuitBody",
                "the measured foot length (%1 cm) must be positive and below half the height "
                "(%2 cm)");
        });
    joint("Hips").offset.y += legChange;
    for (const std::string side : {"Left", "Right"}) {
        if (lengths.thighCm) joint(side + "Leg").offset = {0.0, -*lengths.thighCm, 0.0};
        if (lengths.shankCm) joint(side + "Foot").offset = {0.0, -*lengths.shankCm, 0.0};
        if (lengths.upperArmCm) joint(side + "ForeArm").offset = {0.0, -*lengths.upperArmCm, 0.0};
        if (lengths.forearmCm) joint(side + "Hand").offset = {0.0, -*lengths.forearmCm, 0.0};
        if (lengths.footCm) {
            // Only the forward part scales: the toes stay at their height above the floor.
            const double k = *lengths.footCm / ((kToeForward170 + kToeTipForward170) * s);
            joint(side + "ToeBase").offset.z *= k;
            joint(side + "ToeBase/End").offset.z *= k;
        }
    }
    return Skeleton(std::move(joints));
}

SegmentCalibration suitSegmentCalibration(const Skeleton& suitSkeleton) {
    SegmentCalibration cal = calibrateSegments(suitSkeleton, findJointRoles(suitSkeleton));
    cal.neutral.kind = Neutral::Kind::Construction;
    cal.neutral.description =
        core::translate("kinema::core::SuitBody",
                        "the suit skeleton's N-pose (its rest pose), the pose the suit was calibrated on");
    return cal;
}

SuitBodyMap mapSuitBody(const Skeleton& suitSkeleton) {
    SuitBodyMap map;
    std::string missing;
    for (int i = 0; i < kSensorCount; ++i)
        map.joint[static_cast<std::size_t>(i)] = findJoint(suitSkeleton, kSlotJoints[static_cast<std::size_t>(i)], missing);
    const int spine = findJoint(suitSkeleton, "Spine", missing);
    const int neck = findJoint(suitSkeleton, "Neck", missing);
    const int leftToe = findJoint(suitSkeleton, "LeftToeBase", missing);
    const int rightToe = findJoint(suitSkeleton, "RightToeBase", missing);
    if (!missing.empty())
        throw Error(
            core::format(core::translate("kinema::core::SuitBody",
                                         "the suit skeleton lacks the joints %1 (make it with the suit's "
                                         "default skeleton)"),
                         {missing}));
    const SegmentCalibration cal = suitSegmentCalibration(suitSkeleton);
    std::vector<glm::dvec3> pos(static_cast<std::size_t>(suitSkeleton.jointCount()));
    std::vector<glm::dquat> rot(pos.size());
    computeWorldPose(suitSkeleton, nullptr, pos.data(), rot.data());
    for (int i = 0; i < kSensorCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const SegmentFrame& seg = cal.segment(kSlotSegments[k]);
        if (seg.joint < 0)
            throw Error(
                cal.messages.empty()
                    ? core::format(core::translate("kinema::core::SuitBody",
                                                   "the suit skeleton's %1 has no anatomical frame: unknown"),
                                   {translatedDisplayName(sensorSlot(i))})
                    : core::format(core::translate("kinema::core::SuitBody",
                                                   "the suit skeleton's %1 has no anatomical frame: %2"),
                                   {translatedDisplayName(sensorSlot(i)), cal.messages.front()}));
        // The segment's axes at the rest pose, seen from the sensor's joint.
        const glm::dquat world = rot[static_cast<std::size_t>(seg.joint)] * seg.anatomical;
        map.bodyFrame[k] = glm::normalize(glm::conjugate(rot[static_cast<std::size_t>(map.joint[k])]) * world);
    }
    map.interpolated.push_back({spine, map.joint[sensorIndex(SensorSlot::Pelvis)],
                                map.joint[sensorIndex(SensorSlot::Sternum)], 0.5});
    map.interpolated.push_back({neck, map.joint[sensorIndex(SensorSlot::Sternum)],
                                map.joint[sensorIndex(SensorSlot::Head)], 0.5});
    map.held = {leftToe, rightToe};
    return map;
}

std::vector<double> calibrationPoseRow(const Skeleton& suitSkeleton, CalibrationPose pose) {
    std::vector<double> row = restPoseRow(suitSkeleton);
    if (pose != CalibrationPose::TPose) return row;
    for (const auto& [name, sign] : {std::pair<const char*, double>{"LeftArm", 1.0}, {"RightArm", -1.0}}) {
        const int j = suitSkeleton.find(name);
        if (j < 0)
            throw Error(core::format(
                core::translate("kinema::core::SuitBody", "the suit skeleton has no %1 joint for the T-pose"),
                {name}));
        const Joint& joint = suitSkeleton.joint(j);
        bool done = false;
        for (int k = 0; k < joint.rotationCount; ++k)
            if (joint.rotationAxes[static_cast<std::size_t>(k)] == Axis::Z) {
                // The default skeleton faces +Z: abduction is about the forward axis, left arm to +X.
                row[static_cast<std::size_t>(joint.rotationColumn[static_cast<std::size_t>(k)])] =
                    sign * kTPoseAbductionDeg;
                done = true;
            }
        if (!done)
            throw Error(core::format(core::translate("kinema::core::SuitBody",
                                                     "the suit skeleton's %1 joint has no Zrotation channel"),
                                     {name}));
    }
    return row;
}

std::array<glm::dquat, kSensorCount> poseBodyFrames(CalibrationPose pose) {
    const Skeleton skeleton = makeSuitSkeleton(kReferenceHeightCm);
    const SuitBodyMap map = mapSuitBody(skeleton);
    const std::vector<double> row = calibrationPoseRow(skeleton, pose);
    std::vector<glm::dvec3> pos(static_cast<std::size_t>(skeleton.jointCount()));
    std::vector<glm::dquat> rot(pos.size());
    computeWorldPose(skeleton, row.data(), pos.data(), rot.data());
    std::array<glm::dquat, kSensorCount> out{};
    for (std::size_t k = 0; k < out.size(); ++k)
        out[k] = glm::normalize(rot[static_cast<std::size_t>(map.joint[k])] * map.bodyFrame[k]);
    return out;
}

}  // namespace kinema::core::suit
