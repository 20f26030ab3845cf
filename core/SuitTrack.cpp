#include "core/SuitTrack.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/ClinicalAnalysis.h"
#include "core/Error.h"
#include "core/ForwardKinematics.h"
#include "core/Translate.h"

namespace kinema::core::suit {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
// The pelvis sensor's x axis stays in the sagittal plane, pitched up or down by at most this.
constexpr double kPelvisMaxPitchDeg = 60.0;
// At most this many frames are averaged for the constant of a sensor without a clinical segment.
constexpr std::size_t kMaxNeutralSamples = 4096;
// Seeds of the heading and of each sensor's mounting are drawn from separate streams.
constexpr std::uint64_t kHeadingStream = 0xC0FFEE;

// SplitMix64 (Steele, Lea & Flood 2014): a small seeded generator whose output is the same everywhere
// (std:: distributions are not specified bit for bit).
struct SplitMix {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
    double symmetric() { return 2.0 * uniform() - 1.0; }                       // [-1, 1)
};

SplitMix streamFor(std::uint64_t seed, std::uint64_t stream) {
    SplitMix mix{seed};
    mix.state ^= mix.next() + stream * 0xD1B54A32D192ED03ULL;
    return mix;
}

glm::dquat axisAngle(const glm::dvec3& axis, double deg) {
    return glm::angleAxis(deg * kDegToRad, glm::normalize(axis));
}

// Rotation with the columns' images: maps a -> A, b -> B, c -> C (orthonormal, right-handed triples).
glm::dquat mapFrames(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& A,
                     const glm::dvec3& B, const glm::dvec3& C) {
    const glm::dmat3 from(a, b, c), to(A, B, C);
    return glm::normalize(glm::quat_cast(to * glm::transpose(from)));
}

glm::dquat aligned(const glm::dquat& q, const glm::dquat& reference) {
    return glm::dot(q, reference) < 0.0 ? -q : q;
}

glm::dvec3 horizontal(const glm::dvec3& v, const glm::dvec3& up) {
    return v - up * glm::dot(v, up);
}

}  // namespace

glm::dquat seededMounting(std::uint64_t seed, int sensor, double spreadDeg) {
    SplitMix mix = streamFor(seed, static_cast<std::uint64_t>(sensor) + 1);
    const double spread = std::clamp(spreadDeg, 0.0, 180.0);
    glm::dquat sensorInBody;  // q_BS: the sensor's axes in the body frame
    if (sensor == sensorIndex(SensorSlot::Pelvis)) {
        // x stays in the body's X-Y (sagittal) plane, pointing forward; any roll about it.
        // Each at most half the spread, so that the whole offset stays within it.
        const double pitch = mix.symmetric() * std::min(0.5 * spread, kPelvisMaxPitchDeg);
        const double roll = mix.symmetric() * 0.5 * spread;
        sensorInBody = axisAngle({0.0, 0.0, 1.0}, pitch) * axisAngle({1.0, 0.0, 0.0}, roll);
    } else {
        const double z = mix.symmetric();
        const double phi = 2.0 * kPi * mix.uniform();
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        const glm::dvec3 axis(r * std::cos(phi), r * std::sin(phi), z);
        sensorInBody = axisAngle(axis, mix.uniform() * spread);
    }
    return glm::normalize(glm::conjugate(sensorInBody));
}

SensorTrack sensorTrackFromMotion(const Skeleton& skeleton, const Motion& motion, const MountingOptions& options,
                                  TrackTruth* truth) {
    if (motion.frameCount() == 0 || skeleton.jointCount() == 0)
        throw Error(
            core::translate("kinema::core::SuitTrack", "the capture has no frames to play on the suit"));
    if (!(options.calibrationSeconds >= 0.0) || !std::isfinite(options.calibrationSeconds))
        throw Error(
            core::translate("kinema::core::SuitTrack", "the calibration time must be zero or more seconds"));
    if (!std::isfinite(options.mountingSpreadDeg) || options.mountingSpreadDeg < 0.0)
        throw Error(
            core::translate("kinema::core::SuitTrack", "the mounting spread must be zero or more degrees"));
    if (!(motion.frameTimeSeconds() > 0.0) || !std::isfinite(motion.frameTimeSeconds()))
        throw Error(core::translate("kinema::core::SuitTrack",
                                    "the capture's frame time must be a positive number of seconds"));

    const PoseCache poses(skeleton, motion);
    const JointRoleSearch roles = findRoles(skeleton, poses);
    TrackTruth t;
    t.sourceCalibration = calibrate(skeleton, motion, poses, roles.roles);
    const SegmentCalibration& cal = t.sourceCalibration;
    if (cal.segment(Segment::Pelvis).joint < 0)
        throw Error(
            cal.messages.empty()
                ? core::translate("kinema::core::SuitTrack",
                                  "the capture has no pelvis frame to put the suit on: no hips found")
                : core::format(core::translate("kinema::core::SuitTrack",
                                               "the capture has no pelvis frame to put the suit on: %1"),
                               {cal.messages.front()}));

    const std::size_t frames = motion.frameCount();
    // What each sensor follows: an anatomical segment (joint, axes), a joint times a constant, or its parent.
    std::array<int, kSensorCount> joint{};
    std::array<glm::dquat, kSensorCount> constant{};
    std::array<bool, kSensorCount> followsParent{};
    for (int s = 0; s < kSensorCount; ++s) {
        const auto k = static_cast<std::size_t>(s);
        const SensorSlot slot = sensorSlot(s);
        joint[k] = -1;
        if (onClinicalSegment(slot)) {
            const SegmentFrame& seg = cal.segment(axesSegment(slot));
            joint[k] = seg.joint;
            constant[k] = seg.anatomical;
            t.fromSegment[k] = seg.joint >= 0;
        } else if (const auto role = followedRole(slot)) {
            joint[k] = cal.roles.joint(*role);
        }
        followsParent[k] = joint[k] < 0;
        if (followsParent[k] && s != sensorIndex(SensorSlot::Pelvis))
            t.messages.push_back(core::format(
                onClinicalSegment(slot)
                    ? core::translate("kinema::core::SuitTrack",
                                      "the %1 sensor moves with the %2: the capture has no such segment")
                    : core::translate("kinema::core::SuitTrack",
                                      "the %1 sensor moves with the %2: the capture has no such joint"),
                {translatedDisplayName(slot), translatedDisplayName(sensorSlot(parentSensor(slot)))}));
        t.sourceJoint[k] = joint[k];
    }
    // Body frames in the capture's world at frame f (parents first: a parent has a lower slot number).
    auto bodyFrames = [&](std::size_t f, std::array<glm::dquat, kSensorCount>& out) {
        for (int s = 0; s < kSensorCount; ++s) {
            const auto k = static_cast<std::size_t>(s);
            out[k] = followsParent[k] ? out[static_cast<std::size_t>(parentSensor(sensorSlot(s)))]
                                      : glm::normalize(poses.rotation(f, joint[k]) * constant[k]);
        }
    };
    // Sensors on a joint without clinical axes: the mean rotation from that joint to the parent's body frame.
    {
        std::array<glm::dquat, kSensorCount> sum{}, reference{}, body{};
        std::array<bool, kSensorCount> started{};
        const std::size_t samples = std::min(frames, kMaxNeutralSamples);
        for (std::size_t i = 0; i < samples; ++i) {
            const std::size_t f = samples == 1 ? 0 : i * (frames - 1) / (samples - 1);
            bodyFrames(f, body);  // parents are final before children need them
            for (int s = 0; s < kSensorCount; ++s) {
                const auto k = static_cast<std::size_t>(s);
                if (t.fromSegment[k] || followsParent[k]) continue;
                const glm::dquat q = glm::conjugate(poses.rotation(f, joint[k])) *
                                     body[static_cast<std::size_t>(parentSensor(sensorSlot(s)))];
                if (!started[k]) {
                    reference[k] = q;
                    sum[k] = glm::dquat(0.0, 0.0, 0.0, 0.0);
                    started[k] = true;
                }
                sum[k] += aligned(q, reference[k]);
            }
        }
        for (std::size_t k = 0; k < constant.size(); ++k)
            if (started[k]) constant[k] = glm::normalize(sum[k]);
    }

    // The capture's world -> the sensors' Z-up global frame.
    glm::dvec3 up = cal.neutral.vertical;
    if (!(glm::length(up) > 0.5)) up = glm::length(cal.up) > 0.5 ? cal.up : glm::dvec3(0.0, 1.0, 0.0);
    up = glm::normalize(up);
    std::array<glm::dquat, kSensorCount> body{};
    bodyFrames(0, body);
    glm::dvec3 forward = horizontal(body[0] * glm::dvec3(1.0, 0.0, 0.0), up);
    if (glm::length(forward) < 1e-6) forward = horizontal(cal.forward, up);
    if (glm::length(forward) < 1e-6) forward = horizontal(glm::dvec3(up.y, up.z, up.x), up);
    forward = glm::normalize(forward);
    const glm::dvec3 left = glm::cross(up, forward);
    t.headingDeg = std::isfinite(options.headingDeg) ? options.headingDeg
                                                     : 360.0 * streamFor(options.seed, kHeadingStream).uniform();
    const double psi = t.headingDeg * kDegToRad;
    const glm::dvec3 gForward(std::cos(psi), std::sin(psi), 0.0), gUp(0.0, 0.0, 1.0);
    const glm::dvec3 gLeft = glm::cross(gUp, gForward);
    const glm::dquat worldToGlobal = mapFrames(forward, left, up, gForward, gLeft, gUp);
    // Kinema's room: forward +Z, left +X, up +Y.
    t.roomToGlobal = mapFrames({0.0, 0.0, 1.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, gForward, gLeft, gUp);

    std::array<glm::dquat, kSensorCount> inverseMounting{};
    for (int s = 0; s < kSensorCount; ++s) {
        const auto k = static_cast<std::size_t>(s);
        t.sensorToSegment[k] = seededMounting(options.seed, s, options.mountingSpreadDeg);
        inverseMounting[k] = glm::conjugate(t.sensorToSegment[k]);
    }

    SensorTrack track;
    track.frameTimeSeconds = motion.frameTimeSeconds();
    track.present.fill(true);
    track.loop = true;
    t.calibrationFrames =
        static_cast<std::size_t>(std::llround(options.calibrationSeconds / motion.frameTimeSeconds()));
    t.captureFrames = frames;
    track.frames.reserve(t.calibrationFrames + frames);
    std::array<glm::dquat, kSensorCount> sample{};
    const std::array<glm::dquat, kSensorCount> pose = poseBodyFrames(options.pose);
    for (std::size_t k = 0; k < sample.size(); ++k)
        sample[k] = glm::normalize(t.roomToGlobal * pose[k] * inverseMounting[k]);
    for (std::size_t f = 0; f < t.calibrationFrames; ++f) track.frames.push_back(sample);
    for (std::size_t f = 0; f < frames; ++f) {
        bodyFrames(f, body);
        for (std::size_t k = 0; k < sample.size(); ++k) {
            const glm::dquat q = glm::normalize(worldToGlobal * body[k] * inverseMounting[k]);
            // Keep each sensor's quaternion on one hemisphere from frame to frame (no sign flips).
            sample[k] = track.frames.empty() ? q : aligned(q, track.frames.back()[k]);
        }
        track.frames.push_back(sample);
    }
    if (truth) *truth = std::move(t);
    return track;
}

}  // namespace kinema::core::suit
