#include "core/SuitProtocol.h"

#include <cmath>
#include <cstring>

#include <boost/crc.hpp>

#include "core/Error.h"
#include "core/Translate.h"

namespace kinema::core::suit {
namespace {

// Frame chunk byte 1: bits 0-1 chunk index, bits 2-3 chunks per frame - 1, bits 4-7 protocol version.
constexpr std::uint8_t kChunkIndexMask = 0x03;
constexpr int kChunksShift = 2;
constexpr std::uint8_t kChunksMask = 0x03;
constexpr int kVersionShift = 4;
constexpr std::size_t kSlotOffset = 8;  // slot k at 8 + 9k: qw qx qy qz (int16 Q14), status
constexpr std::size_t kSlotSize = 9;
constexpr int kUnusedChunk = 2, kUnusedSlot = 5;  // sensor 17 does not exist

// Other reports: byte 1 is the protocol version, the payload starts at byte 2 (docs/suit-protocol.md).
constexpr std::size_t kVersionOffset = 1;
// Status flags (0x02 byte 7, 0x12 byte 29).
constexpr std::uint8_t kFlagCharging = 0x01, kFlagLowBattery = 0x02, kFlagLinkDegraded = 0x04;
constexpr std::uint8_t kKnownStatusFlags = kFlagCharging | kFlagLowBattery | kFlagLinkDegraded;
// Stream flags (0x11 byte 3, 0x12 byte 2).
constexpr std::uint8_t kFlagTestPattern = 0x01, kFlagStreaming = 0x02;
constexpr double kTemperatureStep = 0.01;   // °C per unit
constexpr std::uint8_t kAllSensorsByte = 0xFF;
constexpr std::uint8_t kFirstPrintable = 0x20, kLastPrintable = 0x7E;

// CRC-16/CCITT-FALSE: polynomial 0x1021, initial value 0xFFFF, no reflection, no final XOR (Boost.CRC's
// table-driven engine; check("123456789") = 0x29B1 is a test).
using CrcCcittFalse = boost::crc_optimal<16, 0x1021, 0xFFFF, 0, false, false>;

// Little-endian field access.
void put16(Report& r, std::size_t at, std::uint16_t v) {
    r[at] = static_cast<std::uint8_t>(v & 0xFFu);
    r[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
void put32(Report& r, std::size_t at, std::uint32_t v) {
    for (std::size_t i = 0; i < 4; ++i) r[at + i] = static_cast<std::uint8_t>((v >> (8 * i)) & 0xFFu);
}
void put64(Report& r, std::size_t at, std::uint64_t v) {
    for (std::size_t i = 0; i < 8; ++i) r[at + i] = static_cast<std::uint8_t>((v >> (8 * i)) & 0xFFu);
}
std::uint16_t get16(const std::uint8_t* d, std::size_t at) {
    return static_cast<std::uint16_t>(d[at] | (d[at + 1] << 8));
}
std::uint32_t get32(const std::uint8_t* d, std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v |= std::uint32_t{d[at + i]} << (8 * i);
    return v;
}
std::uint64_t get64(const std::uint8_t* d, std::size_t at) {
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < 8; ++i) v |= std::uint64_t{d[at + i]} << (8 * i);
    return v;
}

Report start(ReportId id) {
    Report r{};
    r[0] = static_cast<std::uint8_t>(id);
    r[kVersionOffset] = static_cast<std::uint8_t>(kProtocolVersion);
    return r;
}

// Length, ID and CRC: the checks every decoder runs first.
DecodeError checkFrame(const std::uint8_t* data, std::size_t size, ReportId id) {
    if (data == nullptr || size != kReportSize) return DecodeError::WrongLength;
    if (data[0] != static_cast<std::uint8_t>(id)) return DecodeError::UnknownId;
    if (crc16CcittFalse(data, kCrcOffset) != get16(data, kCrcOffset)) return DecodeError::BadCrc;
    return DecodeError::None;
}
// ... then the version byte for the reports other than the frame chunk.
DecodeError checkHeader(const std::uint8_t* data, std::size_t size, ReportId id) {
    const DecodeError e = checkFrame(data, size, id);
    if (e != DecodeError::None) return e;
    if (data[kVersionOffset] != kProtocolVersion) return DecodeError::BadVersion;
    return DecodeError::None;
}

// The field as two bytes (checkedU16) or one (checkedU8); else Error(sentence() with the value as %1).
// `sentence` looks the sentence up (core/Translate.h) and is called only when the value does not fit.
template <class Sentence>
std::uint16_t checkedU16(int v, Sentence sentence) {
    if (v < 0 || v > 0xFFFF) throw Error(core::format(sentence(), {std::to_string(v)}));
    return static_cast<std::uint16_t>(v);
}
template <class Sentence>
std::uint8_t checkedU8(int v, Sentence sentence) {
    if (v < 0 || v > 0xFF) throw Error(core::format(sentence(), {std::to_string(v)}));
    return static_cast<std::uint8_t>(v);
}
bool beyondTheSensors(std::uint32_t mask) {
    return (mask & ~kAllSensorsMask) != 0;
}
void checkSensorMap(const std::array<std::uint8_t, kSensorCount>& map) {
    for (std::uint8_t segment : map)
        if (segment >= kSensorCount && segment != kUnassignedSegment)
            throw Error(
                core::format(core::translate("kinema::core::SuitProtocol",
                                             "sensor map entry %1 names no body segment (0..16 or 255)"),
                             {std::to_string(segment)}));
}
bool validSensorMap(const std::uint8_t* d, std::size_t at) {
    for (int s = 0; s < kSensorCount; ++s) {
        const std::uint8_t segment = d[at + static_cast<std::size_t>(s)];
        if (segment >= kSensorCount && segment != kUnassignedSegment) return false;
    }
    return true;
}

// Status payload shared by 0x02 (at byte 2) and 0x12 (at byte 20): 20 bytes.
void putStatus(Report& r, std::size_t at, const StatusReport& s) {
    if (s.batteryPercent > 100)
        throw Error(
            core::format(core::translate("kinema::core::SuitProtocol", "battery level %1 % is above 100 %"),
                         {std::to_string(s.batteryPercent)}));
    if (beyondTheSensors(s.sensorPresentMask))
        throw Error(core::translate("kinema::core::SuitProtocol",
                                    "the sensor-present mask has bits beyond the 17 sensors"));
    const double t = std::round(s.temperatureC / kTemperatureStep);
    if (!(t >= -32768.0 && t <= 32767.0))
        throw Error(
            core::format(core::translate("kinema::core::SuitProtocol", "temperature %1 °C cannot be sent"),
                         {std::to_string(s.temperatureC)}));
    put16(r, at, s.sequence);
    r[at + 2] = s.batteryPercent;
    put16(r, at + 3, s.batteryMillivolts);
    r[at + 5] = static_cast<std::uint8_t>((s.charging ? kFlagCharging : 0) | (s.lowBattery ? kFlagLowBattery : 0) |
                                          (s.linkDegraded ? kFlagLinkDegraded : 0));
    put16(r, at + 6, static_cast<std::uint16_t>(static_cast<std::int16_t>(t)));
    put32(r, at + 8, s.sensorPresentMask);
    put32(r, at + 12, s.deviceDroppedFrames);
    put32(r, at + 16, s.radioPacketsLost);
}
bool getStatus(const std::uint8_t* d, std::size_t at, StatusReport& s) {
    const std::uint8_t flags = d[at + 5];
    const std::uint32_t mask = get32(d, at + 8);
    if (d[at + 2] > 100 || (flags & ~kKnownStatusFlags) != 0 || (mask & ~kAllSensorsMask) != 0) return false;
    s.sequence = get16(d, at);
    s.batteryPercent = d[at + 2];
    s.batteryMillivolts = get16(d, at + 3);
    s.charging = (flags & kFlagCharging) != 0;
    s.lowBattery = (flags & kFlagLowBattery) != 0;
    s.linkDegraded = (flags & kFlagLinkDegraded) != 0;
    s.temperatureC = static_cast<std::int16_t>(get16(d, at + 6)) * kTemperatureStep;
    s.sensorPresentMask = mask;
    s.deviceDroppedFrames = get32(d, at + 12);
    s.radioPacketsLost = get32(d, at + 16);
    return true;
}

}  // namespace

bool isKnownReportId(std::uint8_t id) {
    switch (static_cast<ReportId>(id)) {
    case ReportId::FrameChunk: case ReportId::Status: case ReportId::DeviceInfo: case ReportId::StreamControl:
    case ReportId::DeviceStatus: case ReportId::SensorMap: case ReportId::TimeSync: case ReportId::Command:
        return true;
    }
    return false;
}

std::uint16_t crc16CcittFalse(const std::uint8_t* data, std::size_t size) {
    CrcCcittFalse crc;
    crc.process_bytes(data, size);
    return crc.checksum();
}

void sealReport(Report& report) { put16(report, kCrcOffset, crc16CcittFalse(report.data(), kCrcOffset)); }

std::int16_t toQ14(double v) {
    if (std::isnan(v)) return 0;
    const double scaled = std::round(v * kQ14Scale);
    if (scaled >= 32767.0) return 32767;
    if (scaled <= -32768.0) return -32768;
    return static_cast<std::int16_t>(scaled);
}

double fromQ14(std::int16_t v) { return v / kQ14Scale; }

std::array<std::uint8_t, kSensorCount> identitySensorMap() {
    std::array<std::uint8_t, kSensorCount> map{};
    for (int s = 0; s < kSensorCount; ++s) map[static_cast<std::size_t>(s)] = static_cast<std::uint8_t>(s);
    return map;
}

std::string toString(DecodeError error) {
    switch (error) {
        case DecodeError::None:
            return core::translate("kinema::core::SuitProtocol", "the report is valid");
        case DecodeError::WrongLength:
            return core::translate("kinema::core::SuitProtocol", "the report is not 64 bytes long");
        case DecodeError::UnknownId:
            return core::translate("kinema::core::SuitProtocol", "the report ID is not the one expected");
        case DecodeError::BadCrc:
            return core::translate("kinema::core::SuitProtocol", "the report's checksum is wrong");
        case DecodeError::BadVersion:
            return core::translate("kinema::core::SuitProtocol", "the report is of another protocol version");
        case DecodeError::BadLayout:
            return core::translate("kinema::core::SuitProtocol", "a field of the report is out of its range");
    }
    return core::translate("kinema::core::SuitProtocol", "the report is invalid");
}

// ---- 0x01 frame chunk -------------------------------------------------------------------------------

Report encodeChunk(const FrameChunk& chunk) {
    if (chunk.chunkIndex < 0 || chunk.chunkIndex >= kChunksPerFrame)
        throw Error(
            core::format(core::translate("kinema::core::SuitProtocol", "chunk index %1 is not 0, 1 or 2"),
                         {std::to_string(chunk.chunkIndex)}));
    Report r{};
    r[0] = static_cast<std::uint8_t>(ReportId::FrameChunk);
    r[1] = static_cast<std::uint8_t>(chunk.chunkIndex | ((kChunksPerFrame - 1) << kChunksShift) |
                                     (kProtocolVersion << kVersionShift));
    put16(r, 2, chunk.sequence);
    put32(r, 4, chunk.timestampUs);
    for (int k = 0; k < kSensorsPerChunk; ++k) {
        const std::size_t at = kSlotOffset + kSlotSize * static_cast<std::size_t>(k);
        if (chunk.chunkIndex == kUnusedChunk && k == kUnusedSlot) {
            r[at + 8] = status::kSlotUnused;  // quaternion bytes stay zero
            continue;
        }
        const SensorSample& s = chunk.samples[static_cast<std::size_t>(k)];
        put16(r, at, static_cast<std::uint16_t>(toQ14(s.orientation.w)));
        put16(r, at + 2, static_cast<std::uint16_t>(toQ14(s.orientation.x)));
        put16(r, at + 4, static_cast<std::uint16_t>(toQ14(s.orientation.y)));
        put16(r, at + 6, static_cast<std::uint16_t>(toQ14(s.orientation.z)));
        r[at + 8] = static_cast<std::uint8_t>(s.status & ~status::kSlotUnused);
    }
    sealReport(r);
    return r;
}

DecodeError decodeChunk(const std::uint8_t* data, std::size_t size, FrameChunk& out) {
    const DecodeError e = checkFrame(data, size, ReportId::FrameChunk);
    if (e != DecodeError::None) return e;
    const std::uint8_t layout = data[1];
    if ((layout >> kVersionShift) != kProtocolVersion) return DecodeError::BadVersion;
    const int index = layout & kChunkIndexMask;
    if (index >= kChunksPerFrame || ((layout >> kChunksShift) & kChunksMask) != kChunksPerFrame - 1)
        return DecodeError::BadLayout;
    for (int k = 0; k < kSensorsPerChunk; ++k) {
        const bool unused = (data[kSlotOffset + kSlotSize * static_cast<std::size_t>(k) + 8] & status::kSlotUnused) != 0;
        if (unused != (index == kUnusedChunk && k == kUnusedSlot)) return DecodeError::BadLayout;
    }
    out.chunkIndex = index;
    out.sequence = get16(data, 2);
    out.timestampUs = get32(data, 4);
    for (int k = 0; k < kSensorsPerChunk; ++k) {
        const std::size_t at = kSlotOffset + kSlotSize * static_cast<std::size_t>(k);
        SensorSample& s = out.samples[static_cast<std::size_t>(k)];
        s.status = data[at + 8];
        glm::dquat q(fromQ14(static_cast<std::int16_t>(get16(data, at))),
                     fromQ14(static_cast<std::int16_t>(get16(data, at + 2))),
                     fromQ14(static_cast<std::int16_t>(get16(data, at + 4))),
                     fromQ14(static_cast<std::int16_t>(get16(data, at + 6))));
        const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
        constexpr double kMinNorm2 = 0.25;  // |q| < 0.5: not a rounded unit quaternion
        s.orientation = n2 > kMinNorm2 ? q * (1.0 / std::sqrt(n2)) : glm::dquat(1, 0, 0, 0);
    }
    return DecodeError::None;
}

// ---- 0x02 status ------------------------------------------------------------------------------------

Report encodeStatus(const StatusReport& report) {
    Report r = start(ReportId::Status);
    putStatus(r, 2, report);
    sealReport(r);
    return r;
}

DecodeError decodeStatus(const std::uint8_t* data, std::size_t size, StatusReport& out) {
    const DecodeError e = checkHeader(data, size, ReportId::Status);
    if (e != DecodeError::None) return e;
    StatusReport s;
    if (!getStatus(data, 2, s)) return DecodeError::BadLayout;
    out = s;
    return DecodeError::None;
}

// ---- 0x10 device info -------------------------------------------------------------------------------

namespace {
constexpr std::size_t kSerialOffset = 12, kInfoMapOffset = 28;
}

Report encodeDeviceInfo(const DeviceInfo& info) {
    if (info.serial.size() > kSerialBytes)
        throw Error(core::format(core::translate("kinema::core::SuitProtocol",
                                                 "serial number \"%1\" is longer than 16 characters"),
                                 {info.serial}));
    for (char c : info.serial)
        if (static_cast<unsigned char>(c) < kFirstPrintable || static_cast<unsigned char>(c) > kLastPrintable)
            throw Error(core::format(
                core::translate("kinema::core::SuitProtocol",
                                "serial number \"%1\" has a character that is not printable ASCII"),
                {info.serial}));
    checkSensorMap(info.sensorToSegment);
    Report r = start(ReportId::DeviceInfo);
    r[1] = checkedU8(info.protocolVersion, [] {
        return core::translate("kinema::core::SuitProtocol", "protocol version %1 does not fit in 0..255");
    });
    r[2] = checkedU8(info.firmwareMajor, [] {
        return core::translate("kinema::core::SuitProtocol",
                               "firmware major version %1 does not fit in 0..255");
    });
    r[3] = checkedU8(info.firmwareMinor, [] {
        return core::translate("kinema::core::SuitProtocol",
                               "firmware minor version %1 does not fit in 0..255");
    });
    r[4] = checkedU8(info.sensorCount, [] {
        return core::translate("kinema::core::SuitProtocol", "sensor count %1 does not fit in 0..255");
    });
    r[5] = checkedU8(info.sensorsPerChunk, [] {
        return core::translate("kinema::core::SuitProtocol", "sensors per chunk %1 does not fit in 0..255");
    });
    r[6] = checkedU8(info.chunksPerFrame, [] {
        return core::translate("kinema::core::SuitProtocol", "chunks per frame %1 does not fit in 0..255");
    });
    r[7] = checkedU8(info.quaternionFormat, [] {
        return core::translate("kinema::core::SuitProtocol", "quaternion format %1 does not fit in 0..255");
    });
    put16(r, 8, checkedU16(info.defaultRateHz, [] {
              return core::translate("kinema::core::SuitProtocol",
                                     "default rate %1 does not fit in 0..65535");
          }));
    put16(r, 10, checkedU16(info.maxRateHz, [] {
              return core::translate("kinema::core::SuitProtocol",
                                     "maximum rate %1 does not fit in 0..65535");
          }));
    std::memcpy(r.data() + kSerialOffset, info.serial.data(), info.serial.size());
    std::memcpy(r.data() + kInfoMapOffset, info.sensorToSegment.data(), kSensorCount);
    sealReport(r);
    return r;
}

DecodeError decodeDeviceInfo(const std::uint8_t* data, std::size_t size, DeviceInfo& out) {
    const DecodeError e = checkHeader(data, size, ReportId::DeviceInfo);
    if (e != DecodeError::None) return e;
    std::size_t length = 0;
    while (length < kSerialBytes && data[kSerialOffset + length] != 0) ++length;
    for (std::size_t i = 0; i < kSerialBytes; ++i) {
        const std::uint8_t c = data[kSerialOffset + i];
        if (i < length ? (c < kFirstPrintable || c > kLastPrintable) : c != 0) return DecodeError::BadLayout;
    }
    if (!validSensorMap(data, kInfoMapOffset)) return DecodeError::BadLayout;
    out.protocolVersion = data[1];
    out.firmwareMajor = data[2];
    out.firmwareMinor = data[3];
    out.sensorCount = data[4];
    out.sensorsPerChunk = data[5];
    out.chunksPerFrame = data[6];
    out.quaternionFormat = data[7];
    out.defaultRateHz = get16(data, 8);
    out.maxRateHz = get16(data, 10);
    out.serial.assign(reinterpret_cast<const char*>(data + kSerialOffset), length);
    std::memcpy(out.sensorToSegment.data(), data + kInfoMapOffset, kSensorCount);
    return DecodeError::None;
}

// ---- 0x11 stream control ----------------------------------------------------------------------------

Report encodeStreamControl(const StreamControl& control) {
    if (static_cast<int>(control.command) > static_cast<int>(StreamCommand::Restart))
        throw Error(core::format(
            core::translate("kinema::core::SuitProtocol", "stream command %1 is not stop, start or restart"),
            {std::to_string(static_cast<int>(control.command))}));
    Report r = start(ReportId::StreamControl);
    r[2] = static_cast<std::uint8_t>(control.command);
    r[3] = control.testPattern ? kFlagTestPattern : 0;
    put16(r, 4, checkedU16(control.rateHz, [] {
              return core::translate("kinema::core::SuitProtocol", "rate %1 does not fit in 0..65535");
          }));
    sealReport(r);
    return r;
}

DecodeError decodeStreamControl(const std::uint8_t* data, std::size_t size, StreamControl& out) {
    const DecodeError e = checkHeader(data, size, ReportId::StreamControl);
    if (e != DecodeError::None) return e;
    if (data[2] > static_cast<std::uint8_t>(StreamCommand::Restart) || (data[3] & ~kFlagTestPattern) != 0)
        return DecodeError::BadLayout;
    out.command = static_cast<StreamCommand>(data[2]);
    out.testPattern = (data[3] & kFlagTestPattern) != 0;
    out.rateHz = get16(data, 4);
    return DecodeError::None;
}

// ---- 0x12 device status -----------------------------------------------------------------------------

namespace {
constexpr std::size_t kDeviceStatusFieldsOffset = 20;  // the status fields, as in report 0x02
}

Report encodeDeviceStatus(const DeviceStatus& status) {
    if (beyondTheSensors(status.sensorStaleMask))
        throw Error(core::translate("kinema::core::SuitProtocol",
                                    "the stale-sensor mask has bits beyond the 17 sensors"));
    Report r = start(ReportId::DeviceStatus);
    r[2] = static_cast<std::uint8_t>((status.streaming ? kFlagStreaming : 0) | (status.testPattern ? kFlagTestPattern : 0));
    put16(r, 4, checkedU16(status.rateHz, [] {
              return core::translate("kinema::core::SuitProtocol", "rate %1 does not fit in 0..65535");
          }));
    put16(r, 6, status.nextSequence);
    put32(r, 8, status.framesSent);
    put32(r, 12, status.sensorStaleMask);
    putStatus(r, kDeviceStatusFieldsOffset, status.status);
    sealReport(r);
    return r;
}

DecodeError decodeDeviceStatus(const std::uint8_t* data, std::size_t size, DeviceStatus& out) {
    const DecodeError e = checkHeader(data, size, ReportId::DeviceStatus);
    if (e != DecodeError::None) return e;
    DeviceStatus d;
    const std::uint32_t stale = get32(data, 12);
    if ((data[2] & ~(kFlagStreaming | kFlagTestPattern)) != 0 || (stale & ~kAllSensorsMask) != 0 ||
        !getStatus(data, kDeviceStatusFieldsOffset, d.status))
        return DecodeError::BadLayout;
    d.streaming = (data[2] & kFlagStreaming) != 0;
    d.testPattern = (data[2] & kFlagTestPattern) != 0;
    d.rateHz = get16(data, 4);
    d.nextSequence = get16(data, 6);
    d.framesSent = get32(data, 8);
    d.sensorStaleMask = stale;
    out = d;
    return DecodeError::None;
}

// ---- 0x13 sensor map --------------------------------------------------------------------------------

Report encodeSensorMap(const SensorMap& map) {
    checkSensorMap(map.sensorToSegment);
    Report r = start(ReportId::SensorMap);
    std::memcpy(r.data() + 2, map.sensorToSegment.data(), kSensorCount);
    sealReport(r);
    return r;
}

DecodeError decodeSensorMap(const std::uint8_t* data, std::size_t size, SensorMap& out) {
    const DecodeError e = checkHeader(data, size, ReportId::SensorMap);
    if (e != DecodeError::None) return e;
    if (!validSensorMap(data, 2)) return DecodeError::BadLayout;
    std::memcpy(out.sensorToSegment.data(), data + 2, kSensorCount);
    return DecodeError::None;
}

// ---- 0x14 time sync ---------------------------------------------------------------------------------

Report encodeTimeSync(const TimeSync& sync) {
    Report r = start(ReportId::TimeSync);
    put64(r, 2, sync.deviceTimeUs);
    sealReport(r);
    return r;
}

DecodeError decodeTimeSync(const std::uint8_t* data, std::size_t size, TimeSync& out) {
    const DecodeError e = checkHeader(data, size, ReportId::TimeSync);
    if (e != DecodeError::None) return e;
    out.deviceTimeUs = get64(data, 2);
    return DecodeError::None;
}

// ---- 0x15 command -----------------------------------------------------------------------------------

Report encodeCommand(const DeviceCommand& command) {
    if (command.kind != DeviceCommand::GyroBiasCalibration && command.kind != DeviceCommand::IdentifySensor)
        throw Error(
            core::format(core::translate("kinema::core::SuitProtocol", "device command %1 is unknown"),
                         {std::to_string(static_cast<int>(command.kind))}));
    const bool all = command.sensor == DeviceCommand::kAllSensors;
    if ((all && command.kind != DeviceCommand::GyroBiasCalibration) ||
        (!all && (command.sensor < 0 || command.sensor >= kSensorCount)))
        throw Error(core::format(
            core::translate("kinema::core::SuitProtocol", "sensor %1 is not one of the 17 sensors (0..16)"),
            {std::to_string(command.sensor)}));
    Report r = start(ReportId::Command);
    r[2] = static_cast<std::uint8_t>(command.kind);
    r[3] = all ? kAllSensorsByte : static_cast<std::uint8_t>(command.sensor);
    sealReport(r);
    return r;
}

DecodeError decodeCommand(const std::uint8_t* data, std::size_t size, DeviceCommand& out) {
    const DecodeError e = checkHeader(data, size, ReportId::Command);
    if (e != DecodeError::None) return e;
    const std::uint8_t kind = data[2], sensor = data[3];
    if (kind != DeviceCommand::GyroBiasCalibration && kind != DeviceCommand::IdentifySensor) return DecodeError::BadLayout;
    const bool all = sensor == kAllSensorsByte;
    if ((all && kind != DeviceCommand::GyroBiasCalibration) || (!all && sensor >= kSensorCount))
        return DecodeError::BadLayout;
    out.kind = static_cast<DeviceCommand::Kind>(kind);
    out.sensor = all ? DeviceCommand::kAllSensors : sensor;
    return DecodeError::None;
}

}  // namespace kinema::core::suit
