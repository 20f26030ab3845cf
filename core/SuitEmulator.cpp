#include "core/SuitEmulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/Error.h"
#include "core/Translate.h"

namespace kinema::core::suit {
namespace {

constexpr std::uint64_t kMicrosPerSecond = 1000000;
constexpr double kMicrosPerMinute = 60.0e6;
constexpr std::uint64_t kStatusPeriodUs = kMicrosPerSecond;  // status reports at 1 Hz
constexpr std::uint8_t kAccuracyHigh = 3;
constexpr double kFrameSnap = 1e-9;          // a sample this close (in frames) to a track frame takes it as is
constexpr std::uint8_t kCrcCorruption = 0x5A;  // XORed into the CRC's low byte: never a valid CRC
// Emulated battery: full at power-up, -1 % every 6 minutes streamed or not, never below 5 %.
constexpr double kBatteryMinutesPerPercent = 6.0;
constexpr int kBatteryFloorPercent = 5, kLowBatteryPercent = 15;
constexpr int kEmptyMillivolts = 3300, kMillivoltsPerPercent = 9;
constexpr double kEmulatedTemperatureC = 31.5;

// Rotation about global X (0), Y (1) or Z (2).
glm::dquat axisAngle(int axis, double degrees) {
    glm::dvec3 v(0.0);
    v[axis] = 1.0;
    return glm::angleAxis(glm::radians(degrees), v);
}

// Error(sentence() with the value as %1) unless 0 <= p <= 1; `sentence` looks the sentence up
// (core/Translate.h) and is called only then.
template <class Sentence>
void checkProbability(double p, Sentence sentence) {
    if (!(p >= 0.0 && p <= 1.0)) throw Error(core::format(sentence(), {std::to_string(p)}));
}

template <class Sentence>
void checkSensors(const std::vector<int>& sensors, Sentence sentence) {
    for (int s : sensors)
        if (s < 0 || s >= kSensorCount) throw Error(core::format(sentence(), {std::to_string(s)}));
}

}  // namespace

SensorTrack fullSuitTrack(double frameTimeSeconds, std::vector<std::array<glm::dquat, kSensorCount>> frames,
                          bool loop) {
    SensorTrack t;
    t.frameTimeSeconds = frameTimeSeconds;
    t.frames = std::move(frames);
    t.present.fill(true);
    t.loop = loop;
    return t;
}

SuitEmulator::SuitEmulator(SensorTrack track, EmulatorOptions options)
    : m_track(std::move(track)), m_options(std::move(options)), m_random(m_options.impairments.seed),
      m_rateHz(m_options.rateHz) {
    if (m_rateHz < 1 || m_rateHz > kEmulatorMaxRateHz)
        throw Error(core::format(core::translate("kinema::core::SuitEmulator",
                                                 "the emulator's rate of %1 Hz is not between 1 and %2 Hz"),
                                 {std::to_string(m_rateHz), std::to_string(kEmulatorMaxRateHz)}));
    if (!(m_track.frameTimeSeconds > 0.0) || !std::isfinite(m_track.frameTimeSeconds))
        throw Error(core::translate("kinema::core::SuitEmulator",
                                    "the sensor track's frame time must be a positive number of seconds"));
    const Impairments& imp = m_options.impairments;
    checkProbability(imp.chunkLoss, [] {
        return core::translate("kinema::core::SuitEmulator",
                               "the chunk loss probability %1 is not between 0 and 1");
    });
    checkProbability(imp.chunkDuplicate, [] {
        return core::translate("kinema::core::SuitEmulator",
                               "the chunk duplication probability %1 is not between 0 and 1");
    });
    checkProbability(imp.chunkReorder, [] {
        return core::translate("kinema::core::SuitEmulator",
                               "the chunk reordering probability %1 is not between 0 and 1");
    });
    checkProbability(imp.crcCorruption, [] {
        return core::translate("kinema::core::SuitEmulator",
                               "the CRC corruption probability %1 is not between 0 and 1");
    });
    if (!(imp.noiseDeg >= 0.0) || !std::isfinite(imp.yawDriftDegPerMin))
        throw Error(core::translate(
            "kinema::core::SuitEmulator",
            "the emulator's noise must be zero or more degrees and its drift a finite number"));
    checkSensors(imp.staleSensors, [] {
        return core::translate("kinema::core::SuitEmulator", "the stale sensor %1 is not one of 0..16");
    });
    checkSensors(imp.absentSensors, [] {
        return core::translate("kinema::core::SuitEmulator", "the absent sensor %1 is not one of 0..16");
    });
    encodeDeviceInfo(DeviceInfo{kProtocolVersion, 0, 0, kSensorCount, kSensorsPerChunk, kChunksPerFrame,
                                kQuaternionFormatQ14Wxyz, 1, 1, m_options.serial, identitySensorMap()});  // checks the serial
    for (int s = 0; s < kSensorCount; ++s) m_absent[static_cast<std::size_t>(s)] = !m_track.present[static_cast<std::size_t>(s)];
    for (int s : imp.absentSensors) m_absent[static_cast<std::size_t>(s)] = true;
    // A stale sensor keeps the orientation it had at the start of the track.
    const std::array<SensorSample, kSensorCount> first = sampleAt(0.0, false);
    for (int s : imp.staleSensors) {
        m_staleOrientation[static_cast<std::size_t>(s)] = first[static_cast<std::size_t>(s)].orientation;
        m_stale[static_cast<std::size_t>(s)] = true;
    }
    m_sensorToSegment = identitySensorMap();
    m_sequence = m_options.firstSequence;
    if (m_options.startStreaming) startStream(0, true);
}

std::uint64_t SuitEmulator::deviceTime(std::uint64_t nowUs) const {
    return m_options.firstTimestampUs + (nowUs - m_connectedAtUs);
}

bool SuitEmulator::chance(double probability) {
    if (probability <= 0.0) return false;  // no draw: turning one impairment on leaves the others' draws alone
    return std::uniform_real_distribution<double>(0.0, 1.0)(m_random) < probability;
}

void SuitEmulator::startStream(std::uint64_t atUs, bool fromTrackStart) {
    m_streaming = true;
    m_streamStartUs = atUs;
    m_streamFrame = 0;
    if (fromTrackStart) m_nextTrackSeconds = 0;
    m_streamTrackSeconds = m_nextTrackSeconds;
}

std::array<SensorSample, kSensorCount> SuitEmulator::sampleAt(double seconds, bool testPattern) const {
    std::array<SensorSample, kSensorCount> out{};
    const std::size_t n = m_track.frames.size();
    std::size_t a = 0, b = 0;
    double fraction = 0;
    if (!testPattern && n > 0) {
        double position = std::max(0.0, seconds) / m_track.frameTimeSeconds;
        if (m_track.loop)
            position = std::fmod(position, static_cast<double>(n));
        else
            position = std::min(position, static_cast<double>(n - 1));
        const double nearest = std::round(position);
        if (std::abs(position - nearest) < kFrameSnap) position = nearest;
        a = std::min(static_cast<std::size_t>(position), n - 1);
        fraction = position - static_cast<double>(a);
        b = m_track.loop ? (a + 1) % n : std::min(a + 1, n - 1);
    }
    for (std::size_t s = 0; s < static_cast<std::size_t>(kSensorCount); ++s) {
        SensorSample& sample = out[s];
        if (m_absent[s]) {
            sample.status = status::kAbsent;
            continue;
        }
        sample.status = kAccuracyHigh;
        if (m_stale[s]) {
            sample.orientation = m_staleOrientation[s];
            sample.status |= status::kStale;
        } else if (testPattern) {
            const int sensor = static_cast<int>(s);
            sample.orientation = axisAngle(sensor % 3, kTestPatternDegPerSecond * (sensor + 1) * seconds);
        } else if (n > 0) {
            const glm::dquat& qa = m_track.frames[a][s];
            sample.orientation = fraction == 0.0 ? qa : glm::slerp(qa, m_track.frames[b][s], fraction);
        }
    }
    return out;
}

StatusReport SuitEmulator::statusReport() const {
    StatusReport r;
    r.sequence = m_statusSequence;
    const double minutes = static_cast<double>(m_lastPollUs) / kMicrosPerMinute;
    const int percent = std::max(kBatteryFloorPercent, 100 - static_cast<int>(minutes / kBatteryMinutesPerPercent));
    r.batteryPercent = static_cast<std::uint8_t>(percent);
    r.batteryMillivolts = static_cast<std::uint16_t>(kEmptyMillivolts + kMillivoltsPerPercent * percent);
    r.lowBattery = percent <= kLowBatteryPercent;
    r.linkDegraded = m_linkTrouble;
    r.temperatureC = kEmulatedTemperatureC;
    for (int s = 0; s < kSensorCount; ++s)
        if (!m_absent[static_cast<std::size_t>(s)]) r.sensorPresentMask |= 1u << s;
    r.deviceDroppedFrames = static_cast<std::uint32_t>(m_counters.framesDropped);
    r.radioPacketsLost = static_cast<std::uint32_t>(m_counters.chunksLost);
    return r;
}

void SuitEmulator::sendStatus(std::vector<Report>& out) {
    out.push_back(encodeStatus(statusReport()));
    ++m_statusSequence;
    ++m_counters.statusSent;
    m_linkTrouble = false;
}

bool SuitEmulator::sendChunk(Report report, std::vector<Report>& out) {
    const Impairments& imp = m_options.impairments;
    if (chance(imp.chunkLoss)) {
        ++m_counters.chunksLost;
        m_linkTrouble = true;
        return false;
    }
    bool intact = true;
    if (chance(imp.crcCorruption)) {
        report[kCrcOffset] ^= kCrcCorruption;
        ++m_counters.crcCorrupted;
        m_linkTrouble = true;
        intact = false;
    }
    const bool twice = chance(imp.chunkDuplicate);
    if (!m_holding && chance(imp.chunkReorder)) {
        m_held = report;
        m_heldTwice = twice;
        m_holding = true;
        return intact;
    }
    out.push_back(report);
    ++m_counters.chunksSent;
    if (twice) {
        out.push_back(report);
        ++m_counters.chunksSent;
        ++m_counters.chunksDuplicated;
    }
    if (m_holding) {  // the held chunk goes out after this one
        ++m_counters.chunksReordered;
        releaseHeld(out);
    }
    return intact;
}

void SuitEmulator::releaseHeld(std::vector<Report>& out) {
    if (!m_holding) return;
    m_holding = false;
    out.push_back(m_held);
    ++m_counters.chunksSent;
    if (m_heldTwice) {
        out.push_back(m_held);
        ++m_counters.chunksSent;
        ++m_counters.chunksDuplicated;
    }
}

void SuitEmulator::sendFrame(std::uint64_t sampleUs, std::vector<Report>& out) {
    const double trackSeconds =
        m_streamTrackSeconds + static_cast<double>(m_streamFrame) / static_cast<double>(m_rateHz);
    std::array<SensorSample, kSensorCount> samples = sampleAt(trackSeconds, m_testPattern);
    const Impairments& imp = m_options.impairments;
    const double minutes = static_cast<double>(sampleUs - m_connectedAtUs) / kMicrosPerMinute;
    const glm::dquat drift = axisAngle(2, imp.yawDriftDegPerMin * minutes);
    for (std::size_t s = 0; s < samples.size(); ++s) {
        if (m_absent[s] || m_stale[s]) continue;  // no live reading to disturb
        glm::dquat q = samples[s].orientation;
        if (imp.noiseDeg > 0.0) {
            std::normal_distribution<double> gauss(0.0, 1.0);
            glm::dvec3 axis(gauss(m_random), gauss(m_random), gauss(m_random));
            const double length = glm::length(axis);
            if (length > 0.0) q = glm::angleAxis(glm::radians(imp.noiseDeg * gauss(m_random)), axis / length) * q;
        }
        if (imp.yawDriftDegPerMin != 0.0) q = drift * q;
        samples[s].orientation = q;
    }
    FrameChunk chunk;
    chunk.sequence = m_sequence;
    chunk.timestampUs = static_cast<std::uint32_t>(deviceTime(sampleUs) & 0xFFFFFFFFu);
    int intact = 0;
    for (int c = 0; c < kChunksPerFrame; ++c) {
        chunk.chunkIndex = c;
        for (int k = 0; k < kSensorsPerChunk; ++k) {
            const int sensor = c * kSensorsPerChunk + k;
            chunk.samples[static_cast<std::size_t>(k)] =
                sensor < kSensorCount ? samples[static_cast<std::size_t>(sensor)] : SensorSample{};
        }
        if (sendChunk(encodeChunk(chunk), out)) ++intact;
    }
    if (intact == 0) ++m_counters.framesDropped;
    else if (intact < kChunksPerFrame) ++m_counters.framesIncomplete;
    ++m_sequence;
    ++m_framesSinceConnect;
    ++m_counters.framesSent;
    ++m_streamFrame;
    m_nextTrackSeconds = trackSeconds + 1.0 / static_cast<double>(m_rateHz);
}

bool SuitEmulator::poll(std::uint64_t nowUs, std::vector<Report>& out) {
    if (!m_connected) return false;
    nowUs = std::max(nowUs, m_lastPollUs);
    const double disconnectAfter = m_options.impairments.disconnectAfterSeconds;
    if (disconnectAfter >= 0.0 &&
        static_cast<double>(nowUs - m_connectedAtUs) >= disconnectAfter * static_cast<double>(kMicrosPerSecond)) {
        m_lastPollUs = nowUs;
        m_connected = false;
        m_streaming = false;
        m_holding = false;
        ++m_counters.disconnects;
        return false;
    }
    m_lastPollUs = nowUs;
    if (!m_streaming) releaseHeld(out);
    const double lastTrackSeconds =
        m_track.frames.empty() ? 0.0 : m_track.frameTimeSeconds * static_cast<double>(m_track.frames.size() - 1);
    constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();
    for (;;) {
        std::uint64_t frameUs = kNever;
        if (m_streaming) {
            frameUs = m_streamStartUs + m_streamFrame * kMicrosPerSecond / static_cast<std::uint64_t>(m_rateHz);
            const double trackSeconds =
                m_streamTrackSeconds + static_cast<double>(m_streamFrame) / static_cast<double>(m_rateHz);
            if (!m_track.loop && !m_track.frames.empty() &&
                trackSeconds > lastTrackSeconds + kFrameSnap * m_track.frameTimeSeconds && frameUs <= nowUs) {
                m_streaming = false;  // the track is over: the last chunk held back goes out now
                releaseHeld(out);
                frameUs = kNever;
            }
        }
        if (m_nextStatusUs <= nowUs && m_nextStatusUs <= frameUs) {
            sendStatus(out);
            m_nextStatusUs += kStatusPeriodUs;
        } else if (frameUs <= nowUs) {
            sendFrame(frameUs, out);
        } else {
            break;
        }
    }
    return true;
}

void SuitEmulator::reconnect() {
    m_connected = true;
    m_connectedAtUs = m_lastPollUs;
    m_nextStatusUs = m_lastPollUs;
    m_sequence = m_options.firstSequence;
    m_statusSequence = 0;
    m_framesSinceConnect = 0;
    m_holding = false;
    m_linkTrouble = false;
    m_streaming = false;
    m_testPattern = false;
    m_rateHz = m_options.rateHz;
    if (m_options.startStreaming) startStream(m_lastPollUs, false);
}

int SuitEmulator::getFeature(std::uint8_t reportId, Report& out) {
    if (!m_connected) return -1;
    switch (static_cast<ReportId>(reportId)) {
    case ReportId::DeviceInfo:
        out = encodeDeviceInfo(DeviceInfo{kProtocolVersion, kEmulatorFirmwareMajor, kEmulatorFirmwareMinor, kSensorCount,
                                          kSensorsPerChunk, kChunksPerFrame, kQuaternionFormatQ14Wxyz,
                                          kEmulatorDefaultRateHz, kEmulatorMaxRateHz, m_options.serial, m_sensorToSegment});
        break;
    case ReportId::StreamControl:
        out = encodeStreamControl(
            StreamControl{m_streaming ? StreamCommand::Start : StreamCommand::Stop, m_rateHz, m_testPattern});
        break;
    case ReportId::DeviceStatus: {
        DeviceStatus d;
        d.streaming = m_streaming;
        d.testPattern = m_testPattern;
        d.rateHz = m_rateHz;
        d.nextSequence = m_sequence;
        d.framesSent = m_framesSinceConnect;
        for (int s = 0; s < kSensorCount; ++s)
            if (m_stale[static_cast<std::size_t>(s)]) d.sensorStaleMask |= 1u << s;
        d.status = statusReport();
        out = encodeDeviceStatus(d);
        break;
    }
    case ReportId::SensorMap: out = encodeSensorMap(SensorMap{m_sensorToSegment}); break;
    case ReportId::TimeSync: out = encodeTimeSync(TimeSync{deviceTime(m_lastPollUs)}); break;
    default: return -1;  // unknown, set-only (COMMAND) or an input report: the device stalls
    }
    return static_cast<int>(kReportSize);
}

int SuitEmulator::setFeature(const std::uint8_t* data, std::size_t size) {
    if (!m_connected || data == nullptr || size != kReportSize) return -1;
    switch (static_cast<ReportId>(data[0])) {
    case ReportId::StreamControl: {
        StreamControl c;
        if (decodeStreamControl(data, size, c) != DecodeError::None || c.rateHz > kEmulatorMaxRateHz) return -1;
        m_testPattern = c.testPattern;
        const int rate = c.rateHz == 0 ? m_rateHz : c.rateHz;
        if (c.command == StreamCommand::Stop) {
            m_streaming = false;
            m_rateHz = rate;
        } else if (c.command == StreamCommand::Restart) {
            m_rateHz = rate;
            startStream(m_lastPollUs, true);
        } else if (!m_streaming) {
            m_rateHz = rate;
            startStream(m_lastPollUs, false);
        } else if (rate != m_rateHz) {  // a new rate from the next frame on, without a gap
            const std::uint64_t nextUs =
                m_streamStartUs + m_streamFrame * kMicrosPerSecond / static_cast<std::uint64_t>(m_rateHz);
            m_rateHz = rate;
            startStream(std::max(nextUs, m_lastPollUs), false);
        }
        break;
    }
    case ReportId::SensorMap: {
        SensorMap map;
        if (decodeSensorMap(data, size, map) != DecodeError::None) return -1;
        m_sensorToSegment = map.sensorToSegment;
        break;
    }
    case ReportId::Command: {
        DeviceCommand command;
        if (decodeCommand(data, size, command) != DecodeError::None) return -1;
        if (command.kind == DeviceCommand::GyroBiasCalibration)
            ++m_gyroBiasCalibrations;
        else
            m_identifiedSensor = command.sensor;
        break;
    }
    default: return -1;  // unknown or get-only
    }
    return static_cast<int>(size);
}

}  // namespace kinema::core::suit
