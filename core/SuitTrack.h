#pragma once
// What the software suit plays, made from any capture (docs/suit-protocol.md "Emulator", docs/angles.md
// "From sensors to joint angles"): every sensor's fused orientation (sensor -> global) per frame, as a
// real suit worn by the captured subject would report it.
//
// 1. The capture's anatomical segment frames in its world: W_j(t) * A_s, with A_s from the one clinical
//    calibration (core::calibrate: by construction for Kinema's skeleton, else from the motion), so any
//    exporter's skeleton, rest orientations, units and up axis give the same body motion.
// 2. Its world mapped to the sensors' Z-up global frame: the capture's vertical (the calibration's
//    vertical axis) onto +Z, and its initial heading (the pelvis's anterior axis at frame 0, made
//    horizontal) onto the heading `headingDeg` (from +X toward +Y; seeded when NaN).
// 3. Each sensor: q_GS = q_GB * q_SB^-1, with a seeded mounting offset q_SB (body -> sensor; the sensor on
//    its strap). The pelvis sensor is mounted with its x axis in the sagittal plane pointing forward
//    (pitched up or down by at most 60 degrees and half the spread, rolled about x by at most half the
//    spread): the calibration takes the subject's heading from it. Other sensors: a rotation of up to
//    mountingSpreadDeg about a random axis.
// Sensors without an anatomical segment (head, clavicles, hands) follow their joint's world rotation times
// a constant: the mean over the capture of that joint's rotation to its proximal segment (thorax; forearm
// for the hands), so on average they sit as in the N-pose. Without such a joint they move with the proximal
// segment.
// The track starts with `calibrationSeconds` of the subject standing still in the calibration pose (the
// suit skeleton's N-pose or T-pose) facing the capture's initial heading, then the capture's frames.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/Motion.h"
#include "core/SegmentFrames.h"
#include "core/Skeleton.h"
#include "core/SuitBody.h"
#include "core/SuitEmulator.h"

namespace kinema::core::suit {

/// How the synthetic suit is put on the captured subject.
struct MountingOptions {
    std::uint64_t seed = 1;           ///< seeds the mounting offsets and (when NaN) the heading
    double mountingSpreadDeg = 180.0; ///< largest mounting rotation of a sensor on its segment (0: aligned)
    double headingDeg = std::numeric_limits<double>::quiet_NaN();  ///< global heading of the initial facing
    double calibrationSeconds = 3.0;  ///< standing still in `pose` before the capture
    CalibrationPose pose = CalibrationPose::NPose;
};

/// What sensorTrackFromMotion used, for tests and the emulator's command-line summary.
struct TrackTruth {
    std::array<glm::dquat, kSensorCount> sensorToSegment{};  ///< the seeded q_SB (body -> sensor)
    double headingDeg = 0.0;                  ///< heading used (degrees, from global +X toward +Y)
    glm::dquat roomToGlobal{1.0, 0.0, 0.0, 0.0};  ///< Kinema's room (Y up, facing +Z) -> sensor global
    std::size_t calibrationFrames = 0;        ///< leading frames of standing still
    std::size_t captureFrames = 0;            ///< the capture's frames after them
    std::array<int, kSensorCount> sourceJoint{};  ///< capture joint each sensor follows, -1: none
    std::array<bool, kSensorCount> fromSegment{};  ///< the sensor follows an anatomical segment frame
    SegmentCalibration sourceCalibration;     ///< the capture's clinical calibration used
    std::vector<std::string> messages;        ///< sensors that had to follow a neighbour, and why
};

/// The emulator's input from a capture (see the file comment). Frame time = the capture's; present = all
/// sensors; loop = true. Throws kinema::Error for an empty motion, a skeleton without a pelvis frame
/// (no hips found), a non-finite option or a negative calibration time.
SensorTrack sensorTrackFromMotion(const Skeleton& skeleton, const Motion& motion, const MountingOptions& options,
                                  TrackTruth* truth = nullptr);

/// A seeded mounting offset q_SB (body -> sensor) as sensorTrackFromMotion draws it for `sensor`.
glm::dquat seededMounting(std::uint64_t seed, int sensor, double spreadDeg);

}  // namespace kinema::core::suit
