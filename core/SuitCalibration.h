#pragma once
// Calibrating the suit on the subject (docs/angles.md "From sensors to joint angles"): the subject stands
// still in a known pose (N-pose or T-pose, core/SuitBody.h) for a few seconds; every sensor's fused
// orientation q_GS (sensor -> Z-up global) is averaged over that time (signs aligned first); the heading
// comes from the pelvis sensor, whose x axis is strapped in the sagittal plane pointing forward; then
//   q_RG = the rotation taking the Z-up global frame to Kinema's Y-up room with the pelvis sensor's x axis,
//          made horizontal, onto the room's +Z (forward): an up-axis change and a yaw, nothing else;
//   q_SB = (q_RG q_GS)^-1 q_RB(pose), with q_RB(pose) the sensor's body frame in the room in that pose
//          (poseBodyFrames), so that q_RB = q_RG q_GS q_SB holds for every segment in the pose.
// A heading reset later (yaw drift) recomputes only q_RG from one standing frame.

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/Error.h"
#include "core/SuitBody.h"
#include "core/SuitFrames.h"

namespace kinema::core::suit {

/// The result of a calibration: what the solver needs to turn sensor orientations into segment ones.
struct SuitCalibration {
    /// q_SB per sensor: the body frame in the sensor's frame (body -> sensor), the mounting offset.
    std::array<glm::dquat, kSensorCount> sensorToSegment{};
    /// Sensors that had samples in the pose (the others have no q_SB and are held at rest by the solver).
    std::array<bool, kSensorCount> calibrated{};
    glm::dquat globalToRoom{1.0, 0.0, 0.0, 0.0};  ///< q_RG: Z-up sensor global -> Y-up room
    CalibrationPose pose = CalibrationPose::NPose;
    std::uint32_t epoch = 0;                  ///< which calibration this is (a reconnect starts a new one)
    std::uint64_t calibratedAtSequence = 0;   ///< device sequence of the last frame used
};

/// Refused by solveCalibration / headingReset (no pelvis sensor, its x axis vertical, ...).
class CalibrationError : public Error {
public:
    using Error::Error;
};

/// The solve from averaged orientations (q_GS per sensor, `have[s]` false for sensors without samples).
/// Throws CalibrationError when the pelvis sensor is missing or its x axis is within a few degrees of the
/// vertical (no heading).
SuitCalibration solveCalibration(const std::array<glm::dquat, kSensorCount>& meanSensorToGlobal,
                                 const std::array<bool, kSensorCount>& have, CalibrationPose pose);

/// q_RG from the pelvis sensor: the global Z axis onto the room's +Y, the horizontal part of
/// `pelvisForwardGlobal` onto the room's +Z. Throws CalibrationError when that part is (nearly) zero.
glm::dquat globalToRoomFromForward(const glm::dvec3& pelvisForwardGlobal);

/// Recomputes only q_RG from a frame where the subject stands facing what is to be forward (after yaw drift):
/// the pelvis's anterior axis (q_GS q_SB applied to the body's X) made horizontal becomes the room's +Z.
/// Mounting offsets stay; epoch + 1, calibratedAtSequence = the frame's. Throws CalibrationError when the
/// pelvis sensor is stale, absent or not calibrated, or its anterior axis is vertical.
SuitCalibration headingReset(const SuitCalibration& calibration, const SuitFrame& standing);

/// The few seconds of standing still: an optional countdown, then `seconds` of frames whose sensors must
/// each stay within `maxMotionDeg` of where they started. A sensor that moves more refuses the collection
/// (State::Moving, message() names it) and collection starts again with the next frame. Stale, absent and
/// unused samples are left out of the averages. Single-threaded.
class CalibrationCollector {
public:
    enum class State { Waiting, Collecting, Moving, Done };

    /// Throws kinema::Error for seconds or maxMotionDeg not positive and finite, or a negative countdown.
    explicit CalibrationCollector(CalibrationPose pose, double seconds = 3.0, double maxMotionDeg = 3.0,
                                  double countdownSeconds = 0.0);

    /// Takes the next frame (in sequence order). Waiting: during the countdown, or until the pelvis sensor
    /// reports; Collecting; Moving: this frame was refused (see message()); Done: the result is ready
    /// (further frames are ignored). A solve that fails (e.g. the pelvis sensor's x axis vertical) ends in
    /// Moving with the reason and starts over.
    State push(const SuitFrame& frame);
    State state() const { return m_state; }
    /// 0 .. 1 of the collection (the countdown is not counted).
    double progress() const;
    /// One sentence for the user: "Stand still in the N-pose: collecting in 2 s", "Hold still: 1.4 s left",
    /// "The right forearm sensor moved 12.5 degrees: stand still in the N-pose and try again", "Calibrated ...".
    std::string message() const;
    /// Throws kinema::Error when not Done.
    SuitCalibration result() const;
    /// The epoch the result carries (default 0).
    void setEpoch(std::uint32_t epoch) { m_epoch = epoch; }
    /// Starts over (countdown included).
    void restart();

private:
    void startCollecting();
    double intervalUs() const;

    CalibrationPose m_pose;
    double m_seconds, m_maxMotionDeg, m_countdownSeconds;
    std::uint32_t m_epoch = 0;
    State m_state = State::Waiting;
    std::string m_refusal;
    bool m_countdownStarted = false;
    std::uint64_t m_countdownStartUs = 0;
    std::uint64_t m_lastTimestampUs = 0;
    bool m_collecting = false;
    std::uint64_t m_firstSequence = 0, m_lastSequence = 0;
    std::uint64_t m_firstTimestampUs = 0;
    std::array<glm::dquat, kSensorCount> m_reference{}, m_sum{};
    std::array<std::size_t, kSensorCount> m_count{};
    std::optional<SuitCalibration> m_result;
};

}  // namespace kinema::core::suit
