#pragma once
// The inertial suit's wire protocol (docs/suit-protocol.md): 64-byte numbered HID reports, little-endian,
// each ending in a CRC-16/CCITT-FALSE over bytes 0..61 (bytes 62..63, low byte first). Input reports: 0x01
// frame chunk (three make one frame of 17 sensors, quaternions in Q14) and 0x02 status (1 Hz). Feature
// reports: 0x10 device info, 0x11 stream control, 0x12 device status, 0x13 sensor map, 0x14 time sync,
// 0x15 command. Byte 1 of every report carries the protocol version (in bits 4..7 for a frame chunk).
// One encode/decode pair per report; decoding checks, in this order, the length, the report ID, the CRC,
// the version and the layout, and never allocates. No Qt, no OS calls: the device side (the emulator)
// and the host side (the acquisition) share this code.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <glm/gtc/quaternion.hpp>

namespace kinema::core::suit {

inline constexpr std::size_t kReportSize = 64;   ///< every report: the ID byte + 63
inline constexpr std::size_t kCrcOffset = 62;    ///< CRC bytes 62..63 (little-endian) over bytes 0..61
inline constexpr int kSensorCount = 17;
inline constexpr int kSensorsPerChunk = 6;
inline constexpr int kChunksPerFrame = 3;
inline constexpr int kProtocolVersion = 1;
inline constexpr int kQuaternionFormatQ14Wxyz = 1;  ///< DeviceInfo::quaternionFormat: int16 Q14, w x y z
inline constexpr double kQ14Scale = 16384.0;        ///< Q14: value = int16 / 16384
inline constexpr std::size_t kSerialBytes = 16;     ///< DeviceInfo serial: printable ASCII, NUL-padded
inline constexpr std::uint8_t kUnassignedSegment = 0xFF;  ///< sensor map entry of a sensor on no segment
inline constexpr std::uint32_t kAllSensorsMask = (1u << kSensorCount) - 1u;  ///< 17-bit sensor masks
inline constexpr std::uint16_t kVendorId = 0x1209, kProductId = 0x5EED, kUsagePage = 0xFF00, kUsage = 0x01;

/// The first byte of every report.
enum class ReportId : std::uint8_t {
    FrameChunk = 0x01,
    Status = 0x02,
    DeviceInfo = 0x10,
    StreamControl = 0x11,
    DeviceStatus = 0x12,
    SensorMap = 0x13,
    TimeSync = 0x14,
    Command = 0x15
};
/// True for the eight IDs above.
bool isKnownReportId(std::uint8_t id);

/// One report as it travels: exactly 64 bytes, ID first.
using Report = std::array<std::uint8_t, kReportSize>;

/// Bits of a sensor slot's status byte in a frame chunk.
namespace status {
constexpr std::uint8_t kAccuracyMask = 0x03;         ///< fusion accuracy 0 (unreliable) .. 3 (high)
constexpr std::uint8_t kMagneticDisturbance = 0x04;
constexpr std::uint8_t kStale = 0x08;                ///< no new sample: the orientation is an old one
constexpr std::uint8_t kAbsent = 0x10;               ///< no sensor on this slot
constexpr std::uint8_t kClipping = 0x20;             ///< a raw sensor saturated
constexpr std::uint8_t kSlotUnused = 0x80;           ///< chunk 2 slot 5 only (there are 17 sensors, 18 slots)
}  // namespace status

/// CRC-16/CCITT-FALSE: polynomial 0x1021, initial value 0xFFFF, no reflection, no final XOR.
/// crc16CcittFalse("123456789", 9) == 0x29B1. Table-driven.
std::uint16_t crc16CcittFalse(const std::uint8_t* data, std::size_t size);

/// Q14 fixed point: round(v * 16384), clamped to [-32768, 32767] (i.e. [-2, 2)); NaN gives 0.
std::int16_t toQ14(double v);
double fromQ14(std::int16_t v);

/// One sensor of a frame: its fused orientation (sensor -> global, Z up) and its status bits.
struct SensorSample {
    glm::dquat orientation{1, 0, 0, 0};
    std::uint8_t status = 0;
};

/// Input report 0x01: a third of a frame. Sensor = chunkIndex * 6 + slot; chunk 2 slot 5 is unused
/// (encoded as zeros with kSlotUnused, decoded as identity with kSlotUnused).
struct FrameChunk {
    int chunkIndex = 0;              ///< 0..2
    std::uint16_t sequence = 0;      ///< frame sequence, +1 per frame, wraps; the same in a frame's chunks
    std::uint32_t timestampUs = 0;   ///< device time of the sampling instant (wraps after ~71.6 min)
    std::array<SensorSample, kSensorsPerChunk> samples{};
};

/// Input report 0x02, sent once a second while connected (streaming or not).
struct StatusReport {
    std::uint16_t sequence = 0;          ///< +1 per status report, wraps
    std::uint8_t batteryPercent = 0;     ///< 0..100
    std::uint16_t batteryMillivolts = 0;
    bool charging = false, lowBattery = false, linkDegraded = false;
    double temperatureC = 0;             ///< sent in 0.01 °C steps (int16: -327.68 .. 327.67)
    std::uint32_t sensorPresentMask = 0; ///< bit s: sensor s answers (17 bits)
    std::uint32_t deviceDroppedFrames = 0;  ///< frames the device could not send (cumulative, wraps)
    std::uint32_t radioPacketsLost = 0;     ///< sensor radio packets lost (cumulative, wraps)
};

/// Feature 0x10 (get): what the device is.
struct DeviceInfo {
    int protocolVersion = kProtocolVersion;
    int firmwareMajor = 0, firmwareMinor = 0;     ///< 0..255 each
    int sensorCount = kSensorCount, sensorsPerChunk = kSensorsPerChunk, chunksPerFrame = kChunksPerFrame;
    int quaternionFormat = kQuaternionFormatQ14Wxyz;
    int defaultRateHz = 120, maxRateHz = 1000;    ///< 1..65535
    std::string serial;                           ///< printable ASCII, at most 16 characters
    /// The body segment (SensorSlot number 0..16, or kUnassignedSegment) each sensor is strapped on.
    std::array<std::uint8_t, kSensorCount> sensorToSegment{};
};
/// The identity sensor map: sensor s on segment s.
std::array<std::uint8_t, kSensorCount> identitySensorMap();

enum class StreamCommand : std::uint8_t { Stop = 0, Start = 1, Restart = 2 };
/// Feature 0x11 (set and get). Set: the command, the rate (0 keeps the current one) and the test-pattern
/// flag. Get: Start while streaming, Stop otherwise, the current rate and flag.
struct StreamControl {
    StreamCommand command = StreamCommand::Stop;
    int rateHz = 0;              ///< 0..65535
    bool testPattern = false;
};

/// Feature 0x12 (get): the device's state in one report.
struct DeviceStatus {
    bool streaming = false, testPattern = false;
    int rateHz = 0;
    std::uint16_t nextSequence = 0;        ///< sequence of the next frame to be sent
    std::uint32_t framesSent = 0;          ///< since power-up (wraps)
    std::uint32_t sensorStaleMask = 0;     ///< 17 bits
    StatusReport status;                   ///< the fields of the last status report (its sequence too)
};

/// Feature 0x13 (set and get): the body segment each sensor is strapped on (as DeviceInfo).
struct SensorMap {
    std::array<std::uint8_t, kSensorCount> sensorToSegment{};
};

/// Feature 0x14 (get): the device clock, 64 bits (the low 32 bits are the frame timestamps).
struct TimeSync {
    std::uint64_t deviceTimeUs = 0;
};

/// Feature 0x15 (set): a one-off command.
struct DeviceCommand {
    enum Kind : std::uint8_t { GyroBiasCalibration = 1, IdentifySensor = 2 } kind = GyroBiasCalibration;
    int sensor = kAllSensors;   ///< 0..16; kAllSensors (gyro-bias calibration only) for every sensor
    static constexpr int kAllSensors = -1;  ///< encoded as 0xFF
};

/// Encoders: a full report with the CRC in place. Values out of their field's range throw kinema::Error
/// (a serial too long or not printable, a chunk index outside 0..2, a rate above 65535, a sensor outside
/// 0..16, a mask with more than 17 bits). Quaternions are written as given (unit expected), each part
/// clamped to Q14's range.
Report encodeChunk(const FrameChunk& chunk);
Report encodeStatus(const StatusReport& report);
Report encodeDeviceInfo(const DeviceInfo& info);
Report encodeStreamControl(const StreamControl& control);
Report encodeDeviceStatus(const DeviceStatus& status);
Report encodeSensorMap(const SensorMap& map);
Report encodeTimeSync(const TimeSync& sync);
Report encodeCommand(const DeviceCommand& command);

/// Why a report was refused, in the order the checks run.
enum class DecodeError {
    None,
    WrongLength,  ///< not exactly 64 bytes
    UnknownId,    ///< not the report this decoder reads
    BadCrc,       ///< bytes 62..63 do not match bytes 0..61
    BadVersion,   ///< protocol version is not kProtocolVersion
    BadLayout     ///< a field outside its range (chunk index, chunks per frame, unused slot, mask, ...)
};
/// A sentence a user can read, e.g. "the report's checksum is wrong", in the user's language
/// (core/Translate.h).
std::string toString(DecodeError error);

/// Decoders: fill `out` only when they return DecodeError::None. A decoded quaternion is normalised (a
/// slot whose Q14 values are all zero or far from unit length decodes as identity). No allocation,
/// except decodeDeviceInfo (the serial).
DecodeError decodeChunk(const std::uint8_t* data, std::size_t size, FrameChunk& out);
DecodeError decodeStatus(const std::uint8_t* data, std::size_t size, StatusReport& out);
DecodeError decodeDeviceInfo(const std::uint8_t* data, std::size_t size, DeviceInfo& out);
DecodeError decodeStreamControl(const std::uint8_t* data, std::size_t size, StreamControl& out);
DecodeError decodeDeviceStatus(const std::uint8_t* data, std::size_t size, DeviceStatus& out);
DecodeError decodeSensorMap(const std::uint8_t* data, std::size_t size, SensorMap& out);
DecodeError decodeTimeSync(const std::uint8_t* data, std::size_t size, TimeSync& out);
DecodeError decodeCommand(const std::uint8_t* data, std::size_t size, DeviceCommand& out);

/// Writes a fresh CRC into bytes 62..63 of `report` (after changing its bytes 0..61).
void sealReport(Report& report);

}  // namespace kinema::core::suit
