#pragma once
// The software suit (docs/suit-protocol.md "Emulator"): the device side of the protocol, byte for byte.
// It plays a SensorTrack (sensor -> global orientations per frame) at a chosen rate, resampling the track by
// time (slerp between its frames), as frame chunks plus a status report every second; it answers every
// feature report (an unknown one stalls: -1, as hidapi reports a device's stall); and it applies seeded
// impairments (noise, yaw drift, lost / duplicated / reordered chunks, corrupted CRCs, stale or absent
// sensors, a disconnect after N seconds). No clock and no thread: the caller passes the time in.

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "core/SuitProtocol.h"

namespace kinema::core::suit {

/// Every sensor present (SensorTrack::present's default).
constexpr std::array<bool, kSensorCount> allSensorsPresent() {
    std::array<bool, kSensorCount> present{};
    for (bool& p : present) p = true;
    return present;
}

/// What the emulator plays: sensor -> global (Z up) orientations per frame. Made from a capture by
/// core/SuitTrack.h; any source will do.
struct SensorTrack {
    double frameTimeSeconds = 1.0 / 120.0;
    std::vector<std::array<glm::dquat, kSensorCount>> frames;  ///< empty: every sensor at identity
    std::array<bool, kSensorCount> present = allSensorsPresent();  ///< all true (a full suit); false: absent
    /// true: the track repeats (the last frame is followed by the first); false: streaming stops by itself
    /// after the frame at the track's last frame time.
    bool loop = true;
};
/// A track with every sensor present.
SensorTrack fullSuitTrack(double frameTimeSeconds, std::vector<std::array<glm::dquat, kSensorCount>> frames,
                          bool loop = true);

/// Seeded disturbances of the byte stream (all off by default). Probabilities are per chunk.
struct Impairments {
    double noiseDeg = 0;           ///< each sample turned about a random axis by N(0, noiseDeg) degrees
    double yawDriftDegPerMin = 0;  ///< every sensor turned about global Z by this * minutes since (re)connect
    double chunkLoss = 0;          ///< a chunk is not sent
    double chunkDuplicate = 0;     ///< a chunk is sent twice in a row
    double chunkReorder = 0;       ///< a chunk is held back and sent after the next chunk sent
    double crcCorruption = 0;      ///< a chunk's CRC is wrong (the host refuses it)
    std::vector<int> staleSensors;   ///< these sensors keep their first orientation, flagged kStale
    std::vector<int> absentSensors;  ///< these sensors send identity flagged kAbsent (and leave the mask)
    double disconnectAfterSeconds = -1;  ///< < 0: never; else poll() returns false this long after (re)connect
    std::uint64_t seed = 1;
};

/// How the emulated suit behaves.
struct EmulatorOptions {
    int rateHz = 120;                 ///< 1..kEmulatorMaxRateHz
    std::string serial = "KEMU-0001";  ///< printable ASCII, at most 16 characters
    Impairments impairments;
    std::uint16_t firstSequence = 0;      ///< sequence of the first frame after power-up / reconnect
    std::uint32_t firstTimestampUs = 0;   ///< device clock at power-up / reconnect (low 32 bits: timestamps)
    bool startStreaming = true;       ///< stream from power-up (false: wait for STREAM_CONTROL Start)
};

inline constexpr int kEmulatorMaxRateHz = 10000;  ///< beyond full-speed (1000 reports/s) and high-speed HID
inline constexpr int kEmulatorDefaultRateHz = 120;
inline constexpr int kEmulatorFirmwareMajor = 1, kEmulatorFirmwareMinor = 0;
/// Test pattern: sensor s turns about global X, Y or Z (s % 3) at (s + 1) * this many degrees per second.
inline constexpr double kTestPatternDegPerSecond = 10.0;

/// What the emulator did, so that tests can check the host saw exactly that.
struct EmulatorCounters {
    std::uint64_t framesSent = 0;        ///< frames sampled while streaming (whatever became of their chunks)
    std::uint64_t chunksSent = 0;        ///< chunk reports appended (duplicates and corrupted ones included)
    std::uint64_t chunksLost = 0;
    std::uint64_t chunksDuplicated = 0;
    std::uint64_t chunksReordered = 0;
    std::uint64_t crcCorrupted = 0;
    std::uint64_t statusSent = 0;
    std::uint64_t disconnects = 0;
    /// Frames that reached the wire with some but not all of their chunks intact (lost or corrupted).
    std::uint64_t framesIncomplete = 0;
    /// Frames none of whose chunks reached the wire intact (the status report's deviceDroppedFrames).
    std::uint64_t framesDropped = 0;
};

/// The emulated suit; see the file comment. Not thread-safe (the transport owns it on one thread).
class SuitEmulator {
public:
    /// Throws kinema::Error for a rate outside 1..kEmulatorMaxRateHz, a bad serial, a sensor number
    /// outside 0..16 in the impairments, a probability outside [0, 1], a negative noise, or a track with a
    /// frame time that is not positive and finite.
    SuitEmulator(SensorTrack track, EmulatorOptions options);

    /// Answers a get-feature request: writes the report into `out` and returns 64, or -1 (stall) for an
    /// unknown or set-only ID (COMMAND), an input-report ID, or while disconnected. TIME_SYNC reads the
    /// clock at the last poll(); DEVICE_STATUS carries the current status values with the sequence the
    /// next status report will have.
    int getFeature(std::uint8_t reportId, Report& out);
    /// Takes a set-feature report (STREAM_CONTROL, SENSOR_MAP, COMMAND), effective at the time of the
    /// last poll(): returns its size, or -1 (stall) for an unknown or get-only ID, a report the decoder
    /// refuses, a rate above kEmulatorMaxRateHz, or while disconnected. Stop ends the stream (a chunk held
    /// back for reordering goes out at the next poll); Start begins it, or resumes the track where it
    /// stopped, and changes the rate of a running stream without a gap in sequence or time; Restart plays
    /// the track again from its start (the sequence goes on).
    int setFeature(const std::uint8_t* data, std::size_t size);

    /// Appends all input reports due up to device time `nowUs` (µs since power-up; never decreasing):
    /// chunks of every frame sampled at or before it while streaming, and a status report every second
    /// (the first at 0). Returns false once disconnected (after disconnectAfterSeconds), appending nothing.
    bool poll(std::uint64_t nowUs, std::vector<Report>& out);

    bool isStreaming() const { return m_streaming; }
    bool isConnected() const { return m_connected; }
    /// Re-plug after a disconnect, at the time of the last poll(): the device starts again as at power-up
    /// (sequence firstSequence, clock firstTimestampUs, streaming per startStreaming, the disconnect timer
    /// restarted); the track goes on where it was.
    void reconnect();

    std::uint64_t framesSent() const { return m_counters.framesSent; }
    const EmulatorCounters& counters() const { return m_counters; }
    int rateHz() const { return m_rateHz; }
    bool testPattern() const { return m_testPattern; }
    /// The last IDENTIFY_SENSOR sensor (-1: none) and the number of gyro-bias calibrations received.
    int identifiedSensor() const { return m_identifiedSensor; }
    int gyroBiasCalibrations() const { return m_gyroBiasCalibrations; }
    /// The orientations the frame sampled at track time `seconds` carries before noise, drift and Q14
    /// (test pattern or track, stale and absent sensors applied): what a test compares with.
    std::array<SensorSample, kSensorCount> sampleAt(double seconds, bool testPattern) const;

private:
    void startStream(std::uint64_t atUs, bool fromTrackStart);
    void sendFrame(std::uint64_t sampleUs, std::vector<Report>& out);
    bool sendChunk(Report report, std::vector<Report>& out);  // true: it reaches the wire intact
    void releaseHeld(std::vector<Report>& out);
    void sendStatus(std::vector<Report>& out);
    StatusReport statusReport() const;
    std::uint64_t deviceTime(std::uint64_t nowUs) const;
    bool chance(double probability);

    SensorTrack m_track;
    EmulatorOptions m_options;
    std::mt19937_64 m_random;
    std::array<bool, kSensorCount> m_stale{};
    std::array<bool, kSensorCount> m_absent{};
    std::array<glm::dquat, kSensorCount> m_staleOrientation{};
    std::array<std::uint8_t, kSensorCount> m_sensorToSegment{};

    bool m_connected = true;
    bool m_streaming = false;
    bool m_testPattern = false;
    int m_rateHz;
    std::uint64_t m_lastPollUs = 0;
    std::uint64_t m_connectedAtUs = 0;      // poll time of power-up / the last reconnect
    std::uint64_t m_nextStatusUs = 0;       // poll time of the next status report
    std::uint64_t m_streamStartUs = 0;      // poll time of frame 0 of the current schedule
    std::uint64_t m_streamFrame = 0;        // frames sent on the current schedule
    double m_streamTrackSeconds = 0;        // track time at frame 0 of the current schedule
    double m_nextTrackSeconds = 0;          // track time of the next frame (where a Start resumes)
    bool m_linkTrouble = false;             // a chunk lost or corrupted since the last status report
    std::uint16_t m_sequence = 0;
    std::uint16_t m_statusSequence = 0;
    std::uint32_t m_framesSinceConnect = 0;
    bool m_holding = false;                 // a chunk held back for reordering
    bool m_heldTwice = false;               // ... and to be sent twice
    Report m_held{};
    int m_identifiedSensor = -1;
    int m_gyroBiasCalibrations = 0;
    EmulatorCounters m_counters;
};

}  // namespace kinema::core::suit
