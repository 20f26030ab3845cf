#include "core/SuitCalibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/Translate.h"

namespace kinema::core::suit {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kMicrosecondsPerSecond = 1e6;
// The pelvis sensor's x axis (or anterior axis) must lie at least this far from the vertical.
constexpr double kMinHorizontalDeg = 5.0;
constexpr std::uint8_t kUnusable = status::kStale | status::kAbsent | status::kSlotUnused;

bool usable(std::uint8_t bits) {
    return (bits & kUnusable) == 0;
}

double angleBetweenDeg(const glm::dquat& a, const glm::dquat& b) {
    const double d = std::min(1.0, std::abs(glm::dot(glm::normalize(a), glm::normalize(b))));
    return 2.0 * std::acos(d) * kRadToDeg;
}

std::string oneDecimal(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.1f", v);
    return buffer;
}

constexpr int kPelvis = sensorIndex(SensorSlot::Pelvis);

}  // namespace

glm::dquat globalToRoomFromForward(const glm::dvec3& pelvisForwardGlobal) {
    const double length = glm::length(pelvisForwardGlobal);
    glm::dvec3 h(pelvisForwardGlobal.x, pelvisForwardGlobal.y, 0.0);
    if (!(length > 0.0) || glm::length(h) < length * std::sin(kMinHorizontalDeg / kRadToDeg))
        throw CalibrationError(core::format(
            core::translate(
                "kinema::core::SuitCalibration",
                "the pelvis sensor's forward axis points within %1 degrees of the vertical, so the "
                "heading is unknown: strap it with its x axis forward and stand upright"),
            {std::to_string(static_cast<int>(kMinHorizontalDeg))}));
    h = glm::normalize(h);
    const glm::dvec3 up(0.0, 0.0, 1.0);
    const glm::dvec3 left = glm::cross(up, h);
    // Columns: where the global forward, left and up go in the room (+Z, +X, +Y).
    const glm::dmat3 from(h, left, up);
    const glm::dmat3 to(glm::dvec3(0.0, 0.0, 1.0), glm::dvec3(1.0, 0.0, 0.0), glm::dvec3(0.0, 1.0, 0.0));
    return glm::normalize(glm::quat_cast(to * glm::transpose(from)));
}

SuitCalibration solveCalibration(const std::array<glm::dquat, kSensorCount>& meanSensorToGlobal,
                                 const std::array<bool, kSensorCount>& have, CalibrationPose pose) {
    if (!have[kPelvis])
        throw CalibrationError(core::translate(
            "kinema::core::SuitCalibration",
            "the pelvis sensor sent no orientation during the calibration: the heading comes from it"));
    SuitCalibration cal;
    cal.pose = pose;
    cal.globalToRoom = globalToRoomFromForward(meanSensorToGlobal[kPelvis] * glm::dvec3(1.0, 0.0, 0.0));
    const std::array<glm::dquat, kSensorCount> target = poseBodyFrames(pose);
    for (std::size_t k = 0; k < target.size(); ++k) {
        cal.calibrated[k] = have[k];
        cal.sensorToSegment[k] =
            have[k] ? glm::normalize(glm::conjugate(cal.globalToRoom * glm::normalize(meanSensorToGlobal[k])) *
                                     target[k])
                    : glm::dquat(1.0, 0.0, 0.0, 0.0);
    }
    return cal;
}

SuitCalibration headingReset(const SuitCalibration& calibration, const SuitFrame& standing) {
    if (!calibration.calibrated[kPelvis])
        throw CalibrationError(core::translate(
            "kinema::core::SuitCalibration",
            "the pelvis sensor is not calibrated: calibrate the suit before a heading reset"));
    if (!usable(standing.status[kPelvis]))
        throw CalibrationError(core::translate(
            "kinema::core::SuitCalibration",
            "the pelvis sensor has no fresh orientation in this frame: the heading reset needs it"));
    const glm::dvec3 anterior = standing.orientation[kPelvis] * calibration.sensorToSegment[kPelvis] *
                                glm::dvec3(1.0, 0.0, 0.0);
    const glm::dvec3 room = calibration.globalToRoom * anterior;
    if (std::hypot(room.x, room.z) < glm::length(room) * std::sin(kMinHorizontalDeg / kRadToDeg))
        throw CalibrationError(core::translate(
            "kinema::core::SuitCalibration",
            "the pelvis faces up or down, so the heading is unknown: stand upright for the heading reset"));
    const double yaw = std::atan2(room.x, room.z);
    SuitCalibration out = calibration;
    out.globalToRoom =
        glm::normalize(glm::angleAxis(-yaw, glm::dvec3(0.0, 1.0, 0.0)) * calibration.globalToRoom);
    out.epoch = calibration.epoch + 1;
    out.calibratedAtSequence = standing.sequence;
    return out;
}

CalibrationCollector::CalibrationCollector(CalibrationPose pose, double seconds, double maxMotionDeg,
                                           double countdownSeconds)
    : m_pose(pose), m_seconds(seconds), m_maxMotionDeg(maxMotionDeg), m_countdownSeconds(countdownSeconds) {
    if (!(seconds > 0.0) || !std::isfinite(seconds))
        throw Error(core::translate("kinema::core::SuitCalibration",
                                    "the calibration must last a positive number of seconds"));
    if (!(maxMotionDeg > 0.0) || !std::isfinite(maxMotionDeg))
        throw Error(
            core::translate("kinema::core::SuitCalibration",
                            "the calibration's stillness limit must be a positive number of degrees"));
    if (!(countdownSeconds >= 0.0) || !std::isfinite(countdownSeconds))
        throw Error(core::translate("kinema::core::SuitCalibration",
                                    "the calibration's countdown must be zero or more seconds"));
}

void CalibrationCollector::restart() {
    m_state = State::Waiting;
    m_refusal.clear();
    m_countdownStarted = false;
    m_collecting = false;
    m_result.reset();
}

void CalibrationCollector::startCollecting() {
    m_collecting = true;
    m_count.fill(0);
    m_sum.fill(glm::dquat(0.0, 0.0, 0.0, 0.0));
}

double CalibrationCollector::intervalUs() const {
    if (!m_collecting || m_lastSequence <= m_firstSequence) return 0.0;
    return static_cast<double>(m_lastTimestampUs - m_firstTimestampUs) /
           static_cast<double>(m_lastSequence - m_firstSequence);
}

CalibrationCollector::State CalibrationCollector::push(const SuitFrame& frame) {
    if (m_state == State::Done) return m_state;
    m_lastTimestampUs = frame.timestampUs;
    if (!m_countdownStarted) {
        m_countdownStarted = true;
        m_countdownStartUs = frame.timestampUs;
    }
    const double sinceCountdown =
        static_cast<double>(frame.timestampUs - m_countdownStartUs) / kMicrosecondsPerSecond;
    if (!m_collecting) {
        // Collection starts once the countdown is over and the pelvis sensor (the heading) reports.
        if (sinceCountdown < m_countdownSeconds || !usable(frame.status[kPelvis])) {
            return m_state = State::Waiting;
        }
        startCollecting();
        m_firstSequence = m_lastSequence = frame.sequence;
        m_firstTimestampUs = frame.timestampUs;
    }
    m_lastSequence = frame.sequence;
    for (int s = 0; s < kSensorCount; ++s) {
        const auto k = static_cast<std::size_t>(s);
        if (!usable(frame.status[k])) continue;
        const glm::dquat q = glm::normalize(frame.orientation[k]);
        if (m_count[k] == 0) m_reference[k] = q;
        const double moved = angleBetweenDeg(q, m_reference[k]);
        if (moved > m_maxMotionDeg) {
            m_refusal = core::format(
                core::translate("kinema::core::SuitCalibration",
                                "The %1 sensor moved %2 degrees: stand still in the %3 and try again"),
                {translatedDisplayName(sensorSlot(s)), oneDecimal(moved), translatedPoseName(m_pose)});
            m_collecting = false;
            return m_state = State::Moving;
        }
        // Sign-aligned sum: q and -q are the same orientation.
        m_sum[k] += glm::dot(q, m_reference[k]) < 0.0 ? -q : q;
        ++m_count[k];
    }
    const double interval = intervalUs();
    const double covered = static_cast<double>(m_lastSequence - m_firstSequence + 1) * interval;
    if (interval > 0.0 && covered >= m_seconds * kMicrosecondsPerSecond - 0.5 * interval) {
        std::array<glm::dquat, kSensorCount> mean{};
        std::array<bool, kSensorCount> have{};
        for (std::size_t k = 0; k < mean.size(); ++k) {
            have[k] = m_count[k] > 0;
            mean[k] = have[k] ? glm::normalize(m_sum[k]) : glm::dquat(1.0, 0.0, 0.0, 0.0);
        }
        try {
            SuitCalibration cal = solveCalibration(mean, have, m_pose);
            cal.epoch = m_epoch;
            cal.calibratedAtSequence = m_lastSequence;
            m_result = cal;
            m_refusal.clear();
            return m_state = State::Done;
        } catch (const CalibrationError& e) {
            m_refusal = e.what();
            m_collecting = false;
            return m_state = State::Moving;
        }
    }
    return m_state = State::Collecting;
}

double CalibrationCollector::progress() const {
    if (m_state == State::Done) return 1.0;
    const double interval = intervalUs();
    if (!m_collecting || interval <= 0.0) return 0.0;
    const double covered = static_cast<double>(m_lastSequence - m_firstSequence + 1) * interval;
    return std::clamp(covered / (m_seconds * kMicrosecondsPerSecond), 0.0, 1.0);
}

std::string CalibrationCollector::message() const {
    const std::string pose = translatedPoseName(m_pose);
    switch (m_state) {
        case State::Done:
            return core::format(
                core::translate("kinema::core::SuitCalibration", "Calibrated in the %1 (epoch %2)"),
                {pose, std::to_string(m_epoch)});
        case State::Moving:
            return m_refusal;
        case State::Waiting: {
            if (!m_countdownStarted)
                return core::format(core::translate("kinema::core::SuitCalibration",
                                                    "Stand still in the %1: waiting for the suit"),
                                    {pose});
            const double left = m_countdownSeconds -
                                static_cast<double>(m_lastTimestampUs - m_countdownStartUs) / kMicrosecondsPerSecond;
            if (left > 0.0)
                return core::format(core::translate("kinema::core::SuitCalibration",
                                                    "Stand still in the %1: collecting in %2 s"),
                                    {pose, std::to_string(static_cast<int>(std::ceil(left)))});
            return core::format(core::translate("kinema::core::SuitCalibration",
                                                "Stand still in the %1: waiting for the pelvis sensor"),
                                {pose});
        }
        case State::Collecting:
            break;
    }
    return core::format(core::translate("kinema::core::SuitCalibration", "Hold still in the %1: %2 s left"),
                        {pose, oneDecimal(std::max(0.0, m_seconds * (1.0 - progress())))});
}

SuitCalibration CalibrationCollector::result() const {
    if (!m_result)
        throw Error(core::format(
            core::translate("kinema::core::SuitCalibration", "the suit is not calibrated yet: %1"),
            {message()}));
    return *m_result;
}

}  // namespace kinema::core::suit
