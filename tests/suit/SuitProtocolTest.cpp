// The suit's wire protocol: the test vector of the design (both chunks, byte for byte, both ways), the CRC
// check value, Q14 rounding and clamping, a round trip of every report, and every way a report is refused.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "core/Error.h"
#include "core/SuitProtocol.h"

namespace kinema::core::suit {
namespace {

// The design's test vector: sequence 0x1234, t = 1,000,000 µs, accuracy 3, identity except sensor 5 =
// 45° about Z.
const Report kChunk0 = {
    0x01, 0x18, 0x34, 0x12, 0x40, 0x42, 0x0F, 0x00, 0x00, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x03, 0x00, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x03, 0x00, 0x40, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x03, 0x00, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x03, 0x00, 0x40, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x03, 0x21, 0x3B, 0x00, 0x00, 0x00, 0x00, 0x7E, 0x18, 0x03, 0x5E, 0x66};
const Report kChunk2 = {
    0x01, 0x1A, 0x34, 0x12, 0x40, 0x42, 0x0F, 0x00, 0x00, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x03, 0x00, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x03, 0x00, 0x40, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x03, 0x00, 0x40, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x03, 0x00, 0x40, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0xAA, 0xE1};

FrameChunk vectorChunk(int index) {
    FrameChunk c;
    c.chunkIndex = index;
    c.sequence = 0x1234;
    c.timestampUs = 1000000;
    for (SensorSample& s : c.samples) s.status = 3;
    if (index == 0) c.samples[5].orientation = glm::angleAxis(glm::radians(45.0), glm::dvec3(0, 0, 1));
    return c;
}

double angleBetweenDeg(const glm::dquat& a, const glm::dquat& b) {
    const double d = std::min(1.0, std::abs(glm::dot(a, b)));
    return glm::degrees(2.0 * std::acos(d));
}

TEST(SuitProtocol, CrcCheckValue) {
    const std::string check = "123456789";
    EXPECT_EQ(crc16CcittFalse(reinterpret_cast<const std::uint8_t*>(check.data()), check.size()), 0x29B1);
    EXPECT_EQ(crc16CcittFalse(nullptr, 0), 0xFFFF);  // the initial value, nothing fed
}

TEST(SuitProtocol, TestVectorEncodesByteForByte) {
    EXPECT_EQ(encodeChunk(vectorChunk(0)), kChunk0);
    EXPECT_EQ(encodeChunk(vectorChunk(2)), kChunk2);
}

TEST(SuitProtocol, TestVectorDecodes) {
    FrameChunk c;
    ASSERT_EQ(decodeChunk(kChunk0.data(), kChunk0.size(), c), DecodeError::None);
    EXPECT_EQ(c.chunkIndex, 0);
    EXPECT_EQ(c.sequence, 0x1234);
    EXPECT_EQ(c.timestampUs, 1000000u);
    for (int k = 0; k < kSensorsPerChunk; ++k) EXPECT_EQ(c.samples[static_cast<std::size_t>(k)].status, 3);
    EXPECT_LT(angleBetweenDeg(c.samples[0].orientation, glm::dquat(1, 0, 0, 0)), 1e-9);
    EXPECT_LT(angleBetweenDeg(c.samples[5].orientation, glm::angleAxis(glm::radians(45.0), glm::dvec3(0, 0, 1))), 0.01);
    EXPECT_NEAR(glm::length(c.samples[5].orientation), 1.0, 1e-12);  // normalised

    ASSERT_EQ(decodeChunk(kChunk2.data(), kChunk2.size(), c), DecodeError::None);
    EXPECT_EQ(c.chunkIndex, 2);
    EXPECT_EQ(c.samples[4].status, 3);
    EXPECT_EQ(c.samples[5].status, status::kSlotUnused);
    EXPECT_EQ(c.samples[5].orientation, glm::dquat(1, 0, 0, 0));
    EXPECT_EQ(encodeChunk(c), kChunk2);  // decoded and encoded again: the same bytes
}

TEST(SuitProtocol, Q14RoundsAndClamps) {
    EXPECT_EQ(toQ14(1.0), 16384);
    EXPECT_EQ(toQ14(-1.0), -16384);
    EXPECT_EQ(toQ14(std::cos(glm::radians(22.5))), 15137);
    EXPECT_EQ(toQ14(std::sin(glm::radians(22.5))), 6270);
    EXPECT_EQ(toQ14(0.5 / 16384.0), 1);  // halves round away from zero
    EXPECT_EQ(toQ14(1.9999), 32766);
    EXPECT_EQ(toQ14(2.0), 32767);        // clamped: Q14 covers [-2, 2)
    EXPECT_EQ(toQ14(1e9), 32767);
    EXPECT_EQ(toQ14(-2.0), -32768);
    EXPECT_EQ(toQ14(-1e9), -32768);
    EXPECT_EQ(toQ14(std::nan("")), 0);
    for (int v = -32768; v <= 32767; v += 7) EXPECT_EQ(toQ14(fromQ14(static_cast<std::int16_t>(v))), v);
    double worst = 0;
    for (double x = -1.0; x <= 1.0; x += 0.000123) worst = std::max(worst, std::abs(fromQ14(toQ14(x)) - x));
    EXPECT_LE(worst, 0.5 / 16384.0 + 1e-15);
    EXPECT_GT(worst, 0.4 / 16384.0);  // the bound is met, not beaten by an accident
}

TEST(SuitProtocol, ChunkRoundTripKeepsOrientationWithinQ14) {
    FrameChunk c;
    c.chunkIndex = 1;
    c.sequence = 65535;
    c.timestampUs = 0xFFFFFFFFu;
    for (int k = 0; k < kSensorsPerChunk; ++k) {
        c.samples[static_cast<std::size_t>(k)].orientation =
            glm::normalize(glm::dquat(0.3 * k - 0.7, 0.5, -0.2 * k, 0.1 + k));
        c.samples[static_cast<std::size_t>(k)].status =
            static_cast<std::uint8_t>(k | status::kMagneticDisturbance | (k == 3 ? status::kStale : 0));
    }
    c.samples[2].status = status::kAbsent | status::kClipping;
    FrameChunk d;
    const Report r = encodeChunk(c);
    ASSERT_EQ(decodeChunk(r.data(), r.size(), d), DecodeError::None);
    EXPECT_EQ(d.chunkIndex, 1);
    EXPECT_EQ(d.sequence, 65535);
    EXPECT_EQ(d.timestampUs, 0xFFFFFFFFu);
    for (std::size_t k = 0; k < c.samples.size(); ++k) {
        EXPECT_EQ(d.samples[k].status, c.samples[k].status);
        EXPECT_LT(angleBetweenDeg(d.samples[k].orientation, c.samples[k].orientation), 0.01) << k;
    }
    EXPECT_THROW(encodeChunk(FrameChunk{3, 0, 0, {}}), Error);
}

TEST(SuitProtocol, StatusRoundTrip) {
    StatusReport s;
    s.sequence = 0xBEEF;
    s.batteryPercent = 87;
    s.batteryMillivolts = 3950;
    s.charging = true;
    s.linkDegraded = true;
    s.temperatureC = -12.34;
    s.sensorPresentMask = kAllSensorsMask & ~(1u << 7);
    s.deviceDroppedFrames = 0xFFFFFFF0u;
    s.radioPacketsLost = 12345;
    const Report r = encodeStatus(s);
    EXPECT_EQ(r[0], 0x02);
    EXPECT_EQ(r[1], kProtocolVersion);
    StatusReport d;
    ASSERT_EQ(decodeStatus(r.data(), r.size(), d), DecodeError::None);
    EXPECT_EQ(d.sequence, s.sequence);
    EXPECT_EQ(d.batteryPercent, 87);
    EXPECT_EQ(d.batteryMillivolts, 3950);
    EXPECT_TRUE(d.charging);
    EXPECT_FALSE(d.lowBattery);
    EXPECT_TRUE(d.linkDegraded);
    EXPECT_NEAR(d.temperatureC, -12.34, 1e-9);
    EXPECT_EQ(d.sensorPresentMask, s.sensorPresentMask);
    EXPECT_EQ(d.deviceDroppedFrames, s.deviceDroppedFrames);
    EXPECT_EQ(d.radioPacketsLost, s.radioPacketsLost);
    s.sensorPresentMask = 1u << kSensorCount;
    EXPECT_THROW(encodeStatus(s), Error);
}

TEST(SuitProtocol, DeviceInfoRoundTrip) {
    DeviceInfo i;
    i.firmwareMajor = 2;
    i.firmwareMinor = 17;
    i.defaultRateHz = 240;
    i.maxRateHz = 4000;
    i.serial = "KS-0123456789ABC";  // 16 characters: the whole field
    i.sensorToSegment = identitySensorMap();
    i.sensorToSegment[3] = kUnassignedSegment;
    const Report r = encodeDeviceInfo(i);
    DeviceInfo d;
    ASSERT_EQ(decodeDeviceInfo(r.data(), r.size(), d), DecodeError::None);
    EXPECT_EQ(d.protocolVersion, 1);
    EXPECT_EQ(d.firmwareMajor, 2);
    EXPECT_EQ(d.firmwareMinor, 17);
    EXPECT_EQ(d.sensorCount, 17);
    EXPECT_EQ(d.sensorsPerChunk, 6);
    EXPECT_EQ(d.chunksPerFrame, 3);
    EXPECT_EQ(d.quaternionFormat, kQuaternionFormatQ14Wxyz);
    EXPECT_EQ(d.defaultRateHz, 240);
    EXPECT_EQ(d.maxRateHz, 4000);
    EXPECT_EQ(d.serial, i.serial);
    EXPECT_EQ(d.sensorToSegment, i.sensorToSegment);
    i.serial = "short";
    const Report r2 = encodeDeviceInfo(i);
    ASSERT_EQ(decodeDeviceInfo(r2.data(), r2.size(), d), DecodeError::None);
    EXPECT_EQ(d.serial, "short");
    i.serial = "KS-0123456789ABCD";  // 17
    EXPECT_THROW(encodeDeviceInfo(i), Error);
    i.serial = "tab\there";
    EXPECT_THROW(encodeDeviceInfo(i), Error);
    i.serial = "ok";
    i.sensorToSegment[0] = 17;
    EXPECT_THROW(encodeDeviceInfo(i), Error);
}

TEST(SuitProtocol, StreamControlRoundTrip) {
    for (StreamCommand command : {StreamCommand::Stop, StreamCommand::Start, StreamCommand::Restart}) {
        const StreamControl c{command, 1000, command == StreamCommand::Start};
        const Report r = encodeStreamControl(c);
        StreamControl d;
        ASSERT_EQ(decodeStreamControl(r.data(), r.size(), d), DecodeError::None);
        EXPECT_EQ(d.command, command);
        EXPECT_EQ(d.rateHz, 1000);
        EXPECT_EQ(d.testPattern, c.testPattern);
    }
    EXPECT_THROW(encodeStreamControl(StreamControl{StreamCommand::Start, 70000, false}), Error);
    EXPECT_THROW(encodeStreamControl(StreamControl{static_cast<StreamCommand>(3), 0, false}), Error);
}

TEST(SuitProtocol, DeviceStatusRoundTrip) {
    DeviceStatus s;
    s.streaming = true;
    s.testPattern = true;
    s.rateHz = 120;
    s.nextSequence = 65535;
    s.framesSent = 123456789;
    s.sensorStaleMask = (1u << 4) | (1u << 16);
    s.status.sequence = 9;
    s.status.batteryPercent = 14;
    s.status.lowBattery = true;
    s.status.temperatureC = 31.5;
    s.status.sensorPresentMask = kAllSensorsMask;
    s.status.radioPacketsLost = 77;
    const Report r = encodeDeviceStatus(s);
    DeviceStatus d;
    ASSERT_EQ(decodeDeviceStatus(r.data(), r.size(), d), DecodeError::None);
    EXPECT_TRUE(d.streaming);
    EXPECT_TRUE(d.testPattern);
    EXPECT_EQ(d.rateHz, 120);
    EXPECT_EQ(d.nextSequence, 65535);
    EXPECT_EQ(d.framesSent, 123456789u);
    EXPECT_EQ(d.sensorStaleMask, s.sensorStaleMask);
    EXPECT_EQ(d.status.sequence, 9);
    EXPECT_EQ(d.status.batteryPercent, 14);
    EXPECT_TRUE(d.status.lowBattery);
    EXPECT_NEAR(d.status.temperatureC, 31.5, 1e-9);
    EXPECT_EQ(d.status.sensorPresentMask, kAllSensorsMask);
    EXPECT_EQ(d.status.radioPacketsLost, 77u);
}

TEST(SuitProtocol, SensorMapTimeSyncAndCommandRoundTrip) {
    SensorMap m;
    for (int s = 0; s < kSensorCount; ++s) m.sensorToSegment[static_cast<std::size_t>(s)] = static_cast<std::uint8_t>(16 - s);
    Report r = encodeSensorMap(m);
    SensorMap dm;
    ASSERT_EQ(decodeSensorMap(r.data(), r.size(), dm), DecodeError::None);
    EXPECT_EQ(dm.sensorToSegment, m.sensorToSegment);

    r = encodeTimeSync(TimeSync{0x0123456789ABCDEFull});
    TimeSync t;
    ASSERT_EQ(decodeTimeSync(r.data(), r.size(), t), DecodeError::None);
    EXPECT_EQ(t.deviceTimeUs, 0x0123456789ABCDEFull);

    for (const DeviceCommand c : {DeviceCommand{DeviceCommand::GyroBiasCalibration, DeviceCommand::kAllSensors},
                                  DeviceCommand{DeviceCommand::GyroBiasCalibration, 3},
                                  DeviceCommand{DeviceCommand::IdentifySensor, 16}}) {
        r = encodeCommand(c);
        DeviceCommand d;
        ASSERT_EQ(decodeCommand(r.data(), r.size(), d), DecodeError::None);
        EXPECT_EQ(d.kind, c.kind);
        EXPECT_EQ(d.sensor, c.sensor);
    }
    EXPECT_THROW(encodeCommand(DeviceCommand{DeviceCommand::IdentifySensor, DeviceCommand::kAllSensors}), Error);
    EXPECT_THROW(encodeCommand(DeviceCommand{DeviceCommand::IdentifySensor, 17}), Error);
}

// Changes byte `at` of a copy and seals it again, so that only the layout (not the CRC) is wrong.
Report resealed(Report r, std::size_t at, std::uint8_t value) {
    r[at] = value;
    sealReport(r);
    return r;
}

TEST(SuitProtocol, EveryErrorKindOfAChunk) {
    FrameChunk c;
    EXPECT_EQ(decodeChunk(kChunk0.data(), 63, c), DecodeError::WrongLength);
    EXPECT_EQ(decodeChunk(nullptr, 64, c), DecodeError::WrongLength);
    EXPECT_EQ(decodeChunk(resealed(kChunk0, 0, 0x02).data(), 64, c), DecodeError::UnknownId);
    Report bad = kChunk0;
    bad[20] ^= 0x01;  // one bit of a quaternion
    EXPECT_EQ(decodeChunk(bad.data(), 64, c), DecodeError::BadCrc);
    bad = kChunk0;
    bad[63] ^= 0x80;  // the CRC itself
    EXPECT_EQ(decodeChunk(bad.data(), 64, c), DecodeError::BadCrc);
    EXPECT_EQ(decodeChunk(resealed(kChunk0, 1, 0x28).data(), 64, c), DecodeError::BadVersion);  // version 2
    EXPECT_EQ(decodeChunk(resealed(kChunk0, 1, 0x1B).data(), 64, c), DecodeError::BadLayout);   // chunk index 3
    EXPECT_EQ(decodeChunk(resealed(kChunk0, 1, 0x14).data(), 64, c), DecodeError::BadLayout);   // 2 chunks per frame
    EXPECT_EQ(decodeChunk(resealed(kChunk2, 61, 0x03).data(), 64, c), DecodeError::BadLayout);  // slot 17 in use
    EXPECT_EQ(decodeChunk(resealed(kChunk0, 16, 0x83).data(), 64, c), DecodeError::BadLayout);  // slot 0 "unused"
    c.sequence = 7;
    EXPECT_EQ(decodeChunk(bad.data(), 64, c), DecodeError::BadCrc);
    EXPECT_EQ(c.sequence, 7);  // a refused report leaves the output alone
    for (DecodeError e : {DecodeError::None, DecodeError::WrongLength, DecodeError::UnknownId, DecodeError::BadCrc,
                          DecodeError::BadVersion, DecodeError::BadLayout})
        EXPECT_FALSE(toString(e).empty());
    EXPECT_NE(toString(DecodeError::BadCrc), toString(DecodeError::BadLayout));
}

TEST(SuitProtocol, EveryErrorKindOfTheOtherReports) {
    StatusReport status;
    status.batteryPercent = 50;
    const Report s = encodeStatus(status);
    StatusReport ds;
    EXPECT_EQ(decodeStatus(s.data(), 65, ds), DecodeError::WrongLength);
    EXPECT_EQ(decodeStatus(kChunk0.data(), 64, ds), DecodeError::UnknownId);
    Report bad = s;
    bad[5] ^= 1;
    EXPECT_EQ(decodeStatus(bad.data(), 64, ds), DecodeError::BadCrc);
    EXPECT_EQ(decodeStatus(resealed(s, 1, 2).data(), 64, ds), DecodeError::BadVersion);
    EXPECT_EQ(decodeStatus(resealed(s, 4, 101).data(), 64, ds), DecodeError::BadLayout);   // 101 %
    EXPECT_EQ(decodeStatus(resealed(s, 7, 0x08).data(), 64, ds), DecodeError::BadLayout);  // unknown flag
    EXPECT_EQ(decodeStatus(resealed(s, 12, 0x02).data(), 64, ds), DecodeError::BadLayout); // 18th sensor

    DeviceInfo info;
    info.serial = "AB";
    const Report i = encodeDeviceInfo(info);
    DeviceInfo di;
    EXPECT_EQ(decodeDeviceInfo(resealed(i, 1, 0).data(), 64, di), DecodeError::BadVersion);
    EXPECT_EQ(decodeDeviceInfo(resealed(i, 13, 0x07).data(), 64, di), DecodeError::BadLayout);  // control char
    EXPECT_EQ(decodeDeviceInfo(resealed(i, 15, 'x').data(), 64, di), DecodeError::BadLayout);   // after the NUL
    EXPECT_EQ(decodeDeviceInfo(resealed(i, 28, 40).data(), 64, di), DecodeError::BadLayout);    // no segment 40

    const Report c = encodeStreamControl(StreamControl{StreamCommand::Start, 120, false});
    StreamControl dc;
    EXPECT_EQ(decodeStreamControl(resealed(c, 2, 3).data(), 64, dc), DecodeError::BadLayout);
    EXPECT_EQ(decodeStreamControl(resealed(c, 3, 0x02).data(), 64, dc), DecodeError::BadLayout);
    EXPECT_EQ(decodeStreamControl(resealed(c, 0, 0x15).data(), 64, dc), DecodeError::UnknownId);

    const Report d = encodeDeviceStatus(DeviceStatus{});
    DeviceStatus dd;
    EXPECT_EQ(decodeDeviceStatus(resealed(d, 2, 0x04).data(), 64, dd), DecodeError::BadLayout);
    EXPECT_EQ(decodeDeviceStatus(resealed(d, 14, 0x02).data(), 64, dd), DecodeError::BadLayout);

    const Report m = encodeSensorMap(SensorMap{identitySensorMap()});
    SensorMap dm;
    EXPECT_EQ(decodeSensorMap(resealed(m, 18, 17).data(), 64, dm), DecodeError::BadLayout);
    EXPECT_EQ(decodeSensorMap(resealed(m, 18, kUnassignedSegment).data(), 64, dm), DecodeError::None);

    const Report t = encodeTimeSync(TimeSync{5});
    TimeSync dt;
    EXPECT_EQ(decodeTimeSync(resealed(t, 1, 9).data(), 64, dt), DecodeError::BadVersion);
    bad = t;
    bad[62] ^= 0xFF;
    EXPECT_EQ(decodeTimeSync(bad.data(), 64, dt), DecodeError::BadCrc);

    const Report k = encodeCommand(DeviceCommand{DeviceCommand::IdentifySensor, 2});
    DeviceCommand dk;
    EXPECT_EQ(decodeCommand(resealed(k, 2, 3).data(), 64, dk), DecodeError::BadLayout);     // unknown command
    EXPECT_EQ(decodeCommand(resealed(k, 3, 17).data(), 64, dk), DecodeError::BadLayout);    // no sensor 17
    EXPECT_EQ(decodeCommand(resealed(k, 3, 0xFF).data(), 64, dk), DecodeError::BadLayout);  // identify all
}

TEST(SuitProtocol, KnownIds) {
    int known = 0;
    for (int id = 0; id < 256; ++id) known += isKnownReportId(static_cast<std::uint8_t>(id)) ? 1 : 0;
    EXPECT_EQ(known, 8);
    EXPECT_TRUE(isKnownReportId(0x15));
    EXPECT_FALSE(isKnownReportId(0x16));
}

}  // namespace
}  // namespace kinema::core::suit
