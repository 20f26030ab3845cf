// The real hidapi code path without hardware (docs/suit-protocol.md, "Testing the real hidapi code path"):
// Kinema's HID transport (io/SuitHid.cpp) over Debian's libhidapi-hidraw, whose open(), ioctl() and udev
// calls land in tests/hid/FakeHidraw.cpp, with a core::suit::SuitEmulator playing the suit on the device
// end of the socketpair that stands in for /dev/hidrawN. Everything the test does goes through
// io/SuitTransport.h: enumeration, opening, feature reports, reads, writes, unplug and re-plug.

#include <gtest/gtest.h>

#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <thread>

#include "core/SuitEmulator.h"
#include "core/SuitProtocol.h"
#include "io/SuitTransport.h"
#include "hid/FakeHidraw.h"
#include "support/TestData.h"

namespace {

using namespace kinema::core::suit;
using kinema::io::suit::SuitDeviceInfo;
using kinema::io::suit::SuitTransport;
using kinema::test::hid::FakeHidraw;
using kinema::test::hid::FakeHidrawNode;

// The suit's HID report descriptor (docs/suit-protocol.md, "Transport"): one application collection on the
// vendor page 0xFF00, usage 0x01; every report 63 bytes after its ID: inputs 0x01 and 0x02, features
// 0x10..0x15. hidapi takes the usage page and usage of the device from it.
const std::vector<std::uint8_t> kSuitReportDescriptor = {
    0x06, 0x00, 0xFF,                    // Usage Page (Vendor Defined 0xFF00)
    0x09, 0x01,                          // Usage (0x01)
    0xA1, 0x01,                          // Collection (Application)
    0x15, 0x00,                          //   Logical Minimum (0)
    0x26, 0xFF, 0x00,                    //   Logical Maximum (255)
    0x75, 0x08,                          //   Report Size (8)
    0x95, 0x3F,                          //   Report Count (63)
    0x85, 0x01, 0x09, 0x01, 0x81, 0x02,  //   Report ID 0x01, Usage 1, Input (Data, Var, Abs): frame chunk
    0x85, 0x02, 0x09, 0x02, 0x81, 0x02,  //   Report ID 0x02: status
    0x85, 0x10, 0x09, 0x10, 0xB1, 0x02,  //   Report ID 0x10, Feature (Data, Var, Abs): device info
    0x85, 0x11, 0x09, 0x11, 0xB1, 0x02,  //   0x11 stream control
    0x85, 0x12, 0x09, 0x12, 0xB1, 0x02,  //   0x12 device status
    0x85, 0x13, 0x09, 0x13, 0xB1, 0x02,  //   0x13 sensor map
    0x85, 0x14, 0x09, 0x14, 0xB1, 0x02,  //   0x14 time sync
    0x85, 0x15, 0x09, 0x15, 0xB1, 0x02,  //   0x15 command
    0xC0};                               // End Collection
// Consumer Control (page 0x0C, usage 0x01: the same usage number as the suit's, on another page): the
// media-key interface of a composite device with the suit's VID:PID, which is not the suit.
const std::vector<std::uint8_t> kMediaKeysReportDescriptor = {
    0x05, 0x0C, 0x09, 0x01, 0xA1, 0x01, 0x15, 0x00, 0x26, 0xFF, 0x03, 0x19, 0x00,
    0x2A, 0xFF, 0x03, 0x75, 0x10, 0x95, 0x01, 0x81, 0x00, 0xC0};

constexpr const char* kSerial = "KSUIT-0042";
constexpr int kReadTimeoutMs = 2000;   // never reached unless a report is missing
constexpr int kWriteTimeoutMs = 2000;  // the same for the device end waiting for room
constexpr std::uint64_t kStepUs = 1000;  // the device's clock advances 1 ms per step (simulated, no sleep)
constexpr std::uint8_t kUnknownReportId = 0x7E;

FakeHidrawNode hidNode(std::uint16_t vid, std::uint16_t pid, const std::string& serial, int interfaceNumber,
                       std::vector<std::uint8_t> descriptor) {
    FakeHidrawNode n;
    n.vendorId = vid;
    n.productId = pid;
    n.serial = serial;
    n.manufacturer = "Kinema";
    n.product = "Inertial Suit 17";
    n.releaseNumber = 0x0102;
    n.interfaceNumber = interfaceNumber;
    n.reportDescriptor = std::move(descriptor);
    return n;
}

// The suit on the device end: the emulator answers the feature-report ioctls (the host's thread) and
// produces the input reports (the device's thread), one mutex between them (the emulator is not
// thread-safe). Device time is simulated: pump() is told what time it is.
class SuitOnHidraw {
public:
    explicit SuitOnHidraw(EmulatorOptions options) : m_emulator(fullSuitTrack(1.0 / 120.0, {}), options) {}

    std::string plug() {
        FakeHidrawNode n = hidNode(kVendorId, kProductId, kSerial, 0, kSuitReportDescriptor);
        n.getFeature = [this](std::uint8_t* data, std::size_t size) {
            const std::lock_guard<std::mutex> lock(m_mutex);
            Report r{};
            const int got = m_emulator.getFeature(data[0], r);
            if (got < 0) return -1;
            const std::size_t bytes = std::min(size, static_cast<std::size_t>(got));
            std::memcpy(data, r.data(), bytes);
            return static_cast<int>(bytes);
        };
        n.setFeature = [this](const std::uint8_t* data, std::size_t size) {
            const std::lock_guard<std::mutex> lock(m_mutex);
            return m_emulator.setFeature(data, size);
        };
        m_path = FakeHidraw::plug(std::move(n));
        return m_path;
    }
    void unplug() { FakeHidraw::unplug(m_path); }
    void reconnect() {
        const std::lock_guard<std::mutex> lock(m_mutex);
        m_emulator.reconnect();
    }

    // Sends the reports due up to device time `nowUs` over the open connection, each once there is room
    // for it (POLLOUT: the device is paced by the host, nothing is dropped unless the host stops reading),
    // at most `limit` in all. Appends what it sent to `sent`; false once the emulator has disconnected.
    bool pump(std::uint64_t nowUs, std::vector<Report>& sent, std::size_t limit = SIZE_MAX) {
        std::vector<Report> due;
        bool connected = false;
        {
            const std::lock_guard<std::mutex> lock(m_mutex);
            connected = m_emulator.poll(nowUs, due);
        }
        const int fd = FakeHidraw::deviceEnd(m_path);
        for (const Report& r : due) {
            if (sent.size() >= limit) break;
            pollfd p{fd, POLLOUT, 0};
            if (fd < 0 || ::poll(&p, 1, kWriteTimeoutMs) != 1 ||
                ::send(fd, r.data(), r.size(), MSG_DONTWAIT | MSG_NOSIGNAL) != static_cast<ssize_t>(r.size())) {
                ++m_dropped;
                continue;
            }
            sent.push_back(r);
        }
        return connected;
    }
    std::uint64_t dropped() const { return m_dropped; }
    const std::string& path() const { return m_path; }

private:
    std::mutex m_mutex;
    SuitEmulator m_emulator;
    std::string m_path;
    std::atomic<std::uint64_t> m_dropped{0};
};

EmulatorOptions suitOptions() {
    EmulatorOptions o;
    o.serial = kSerial;
    o.rateHz = 120;
    o.startStreaming = false;  // the host starts it with STREAM_CONTROL, as Kinema does
    return o;
}

int startStreaming(SuitTransport& t, int rateHz) {
    const Report start = encodeStreamControl({StreamCommand::Start, rateHz, false});
    return t.sendFeature(start.data(), start.size());
}

// Reads what is already queued (timeout 0), appending it.
void drain(SuitTransport& t, std::vector<Report>& got) {
    Report buf{};
    while (t.read(buf.data(), buf.size(), 0) == static_cast<int>(kReportSize)) got.push_back(buf);
}

class HidTransport : public ::testing::Test {
protected:
    void SetUp() override { FakeHidraw::reset(); }
    void TearDown() override { FakeHidraw::reset(); }
};

TEST_F(HidTransport, EnumerationFindsTheSuitByVidPidSerialAndUsagePage) {
    std::string error;
    EXPECT_TRUE(kinema::io::suit::enumerateHidSuits(&error).empty());
    EXPECT_NE(error.find("No suit is connected"), std::string::npos) << error;
    // Not suits: the media-key interface of the same device, and a device of another vendor on the same page.
    FakeHidraw::plug(hidNode(kVendorId, kProductId, kSerial, 1, kMediaKeysReportDescriptor));
    EXPECT_TRUE(kinema::io::suit::enumerateHidSuits(&error).empty());
    EXPECT_NE(error.find("none of its interfaces is on the vendor usage page 0xFF00"), std::string::npos) << error;

    SuitOnHidraw suit(suitOptions());
    const std::string path = suit.plug();
    FakeHidraw::plug(hidNode(0x046D, 0xC52B, "OTHER-1", 0, kSuitReportDescriptor));

    const int opensBefore = FakeHidraw::openCount();
    const std::vector<SuitDeviceInfo> suits = kinema::io::suit::enumerateHidSuits();
    ASSERT_EQ(suits.size(), 1u);
    const SuitDeviceInfo& s = suits[0];
    EXPECT_EQ(s.kind, SuitDeviceInfo::Kind::Hid);
    EXPECT_EQ(s.path, path);
    EXPECT_EQ(s.serial, kSerial);
    EXPECT_EQ(s.vendorId, 0x1209);
    EXPECT_EQ(s.productId, 0x5EED);
    EXPECT_EQ(s.usagePage, 0xFF00);
    EXPECT_EQ(s.usage, 0x01);
    EXPECT_EQ(s.manufacturer, "Kinema");
    EXPECT_EQ(s.product, "Inertial Suit 17");
    EXPECT_EQ(s.releaseNumber, 0x0102);
    EXPECT_EQ(s.interfaceNumber, 0);
    EXPECT_EQ(FakeHidraw::openCount(), opensBefore) << "enumeration reads sysfs; it opens no device";
}

TEST_F(HidTransport, OpensBySerialOrPathAndRefusesWhatIsNoSuit) {
    SuitOnHidraw suit(suitOptions());
    const std::string path = suit.plug();
    const std::string mediaKeys = FakeHidraw::plug(hidNode(kVendorId, kProductId, kSerial, 1, kMediaKeysReportDescriptor));

    std::string error;
    auto bySerial = kinema::io::suit::openHidSuit(kSerial, &error);
    ASSERT_TRUE(bySerial) << error;
    EXPECT_EQ(bySerial->info().path, path);
    EXPECT_EQ(bySerial->info().serial, kSerial);
    bySerial.reset();  // one open at a time on the fake node

    auto byPath = kinema::io::suit::openHidSuit(path, &error);
    ASSERT_TRUE(byPath) << error;
    EXPECT_EQ(byPath->info().serial, kSerial);
    byPath.reset();

    EXPECT_FALSE(kinema::io::suit::openHidSuit("KSUIT-9999", &error));
    EXPECT_NE(error.find("KSUIT-9999"), std::string::npos) << error;
    EXPECT_NE(error.find(std::string(kSerial) + " at " + path), std::string::npos) << "names what is connected: " << error;
    EXPECT_FALSE(kinema::io::suit::openHidSuit(mediaKeys, &error)) << "the media-key interface is not the suit";
}

TEST_F(HidTransport, FeatureReportsIncludingAStalledUnknownId) {
    SuitOnHidraw suit(suitOptions());
    suit.plug();
    std::string error;
    auto t = kinema::io::suit::openHidSuit(kSerial, &error);
    ASSERT_TRUE(t) << error;

    Report buf{};
    ASSERT_EQ(t->getFeature(static_cast<std::uint8_t>(ReportId::DeviceInfo), buf.data(), buf.size()), 64) << t->lastError();
    DeviceInfo info;
    ASSERT_EQ(decodeDeviceInfo(buf.data(), buf.size(), info), DecodeError::None);
    EXPECT_EQ(info.serial, kSerial);
    EXPECT_EQ(info.sensorCount, kSensorCount);

    EXPECT_EQ(startStreaming(*t, 240), 64) << t->lastError();
    ASSERT_EQ(t->getFeature(static_cast<std::uint8_t>(ReportId::StreamControl), buf.data(), buf.size()), 64);
    StreamControl control;
    ASSERT_EQ(decodeStreamControl(buf.data(), buf.size(), control), DecodeError::None);
    EXPECT_EQ(control.command, StreamCommand::Start);
    EXPECT_EQ(control.rateHz, 240);

    // The device stalls what it does not know; hidapi says "Broken pipe" and the device stays usable.
    EXPECT_EQ(t->getFeature(kUnknownReportId, buf.data(), buf.size()), -1);
    EXPECT_NE(t->lastError().find("0x7E"), std::string::npos) << t->lastError();
    EXPECT_NE(t->lastError().find("Broken pipe"), std::string::npos) << t->lastError();
    Report unknown{};
    unknown[0] = kUnknownReportId;
    sealReport(unknown);
    EXPECT_EQ(t->sendFeature(unknown.data(), unknown.size()), -1);
    EXPECT_NE(t->lastError().find("Broken pipe"), std::string::npos) << t->lastError();
    ASSERT_EQ(t->getFeature(static_cast<std::uint8_t>(ReportId::DeviceStatus), buf.data(), buf.size()), 64)
        << t->lastError();
    DeviceStatus status;
    ASSERT_EQ(decodeDeviceStatus(buf.data(), buf.size(), status), DecodeError::None);
    EXPECT_TRUE(status.streaming);
    EXPECT_EQ(status.rateHz, 240);
}

TEST_F(HidTransport, AnOutputReportReachesTheDevice) {
    SuitOnHidraw suit(suitOptions());
    suit.plug();
    auto t = kinema::io::suit::openHidSuit(kSerial);
    ASSERT_TRUE(t);
    Report out = encodeCommand({DeviceCommand::IdentifySensor, 5});
    ASSERT_EQ(t->write(out.data(), out.size()), 64) << t->lastError();
    Report got{};
    ASSERT_EQ(::recv(FakeHidraw::deviceEnd(suit.path()), got.data(), got.size(), MSG_DONTWAIT), 64);
    EXPECT_EQ(got, out);
    Report nothing{};
    EXPECT_EQ(t->read(nothing.data(), nothing.size(), 0), 0) << "a timeout reads as 0";
}

TEST_F(HidTransport, TenThousandReportsArriveInOrderAndNoneIsLost) {
    constexpr std::size_t kReports = 10000;
    SuitOnHidraw suit(suitOptions());
    suit.plug();
    auto t = kinema::io::suit::openHidSuit(kSerial);
    ASSERT_TRUE(t);
    ASSERT_EQ(startStreaming(*t, 1000), 64) << t->lastError();

    std::vector<Report> sent;
    sent.reserve(kReports);
    std::atomic<bool> stop{false};
    std::thread device([&] {
        for (std::uint64_t now = 0; sent.size() < kReports && !stop; now += kStepUs)
            if (!suit.pump(now, sent, kReports)) break;
    });
    std::vector<Report> got;
    got.reserve(kReports);
    Report buf{};
    while (got.size() < kReports) {
        const int n = t->read(buf.data(), buf.size(), kReadTimeoutMs);
        if (n != static_cast<int>(kReportSize)) {
            ADD_FAILURE() << "read " << n << " after " << got.size() << " reports: " << t->lastError();
            break;
        }
        got.push_back(buf);
    }
    stop = true;
    device.join();

    EXPECT_EQ(suit.dropped(), 0u);
    ASSERT_EQ(sent.size(), kReports);
    ASSERT_EQ(got.size(), kReports);
    const auto mismatch = std::mismatch(sent.begin(), sent.end(), got.begin());
    EXPECT_TRUE(mismatch.first == sent.end()) << "report " << (mismatch.first - sent.begin()) << " differs";

    // And the stream is the suit's: consecutive chunks of consecutive frames, a status report each second.
    std::size_t chunks = 0, statuses = 0;
    int expectedChunk = 0;
    std::uint16_t expectedSequence = 0;
    for (const Report& r : got) {
        FrameChunk c;
        StatusReport s;
        if (decodeChunk(r.data(), r.size(), c) == DecodeError::None) {
            if (chunks == 0) expectedSequence = c.sequence;
            ASSERT_EQ(c.chunkIndex, expectedChunk) << "chunk " << chunks;
            ASSERT_EQ(c.sequence, expectedSequence) << "chunk " << chunks;
            if (++expectedChunk == kChunksPerFrame) {
                expectedChunk = 0;
                ++expectedSequence;
            }
            ++chunks;
        } else {
            ASSERT_EQ(decodeStatus(r.data(), r.size(), s), DecodeError::None) << "report neither chunk nor status";
            ++statuses;
        }
    }
    EXPECT_EQ(chunks + statuses, kReports);
    EXPECT_GE(chunks, kReports - kReports / 100);  // 1000 frames/s against one status report a second
    EXPECT_GE(statuses, 1u);
}

TEST_F(HidTransport, AnUnplugIsDetectedAndTheSameSerialIsFoundAfterARePlug) {
    EmulatorOptions options = suitOptions();
    options.impairments.disconnectAfterSeconds = 0.25;  // the suit itself goes away (cable pulled)
    options.firstSequence = 0xFFF0;
    SuitOnHidraw suit(options);
    const std::string firstPath = suit.plug();
    auto t = kinema::io::suit::openHidSuit(kSerial);
    ASSERT_TRUE(t);
    ASSERT_EQ(startStreaming(*t, 120), 64);

    std::vector<Report> sent, got;
    std::uint64_t now = 0;
    for (; suit.pump(now, sent); now += kStepUs) drain(*t, got);  // the host keeps up, step by step
    drain(*t, got);
    ASSERT_FALSE(sent.empty());
    EXPECT_EQ(got, sent) << "everything sent before the unplug was read";
    suit.unplug();

    Report buf{};
    EXPECT_EQ(t->read(buf.data(), buf.size(), kReadTimeoutMs), -1);
    EXPECT_NE(t->lastError().find("disconnected"), std::string::npos) << t->lastError();
    EXPECT_NE(t->lastError().find(kSerial), std::string::npos) << t->lastError();
    EXPECT_EQ(t->read(buf.data(), buf.size(), 0), -1) << "stays gone";
    EXPECT_EQ(t->getFeature(static_cast<std::uint8_t>(ReportId::DeviceInfo), buf.data(), buf.size()), -1);
    EXPECT_TRUE(kinema::io::suit::enumerateHidSuits().empty());
    EXPECT_FALSE(kinema::io::suit::openHidSuit(kSerial));
    t.reset();

    // Re-plugged: the kernel gives it a new node; enumeration finds the same serial there.
    suit.reconnect();
    const std::string secondPath = suit.plug();
    EXPECT_NE(secondPath, firstPath);
    const auto suits = kinema::io::suit::enumerateHidSuits();
    ASSERT_EQ(suits.size(), 1u);
    EXPECT_EQ(suits[0].serial, kSerial);
    EXPECT_EQ(suits[0].path, secondPath);
    std::string error;
    t = kinema::io::suit::openHidSuit(kSerial, &error);
    ASSERT_TRUE(t) << error;
    ASSERT_EQ(startStreaming(*t, 120), 64) << t->lastError();
    // Pumped until the first frame chunk is out (a status report may come first), then read back.
    const auto isChunk = [](const Report& r) {
        FrameChunk c;
        return decodeChunk(r.data(), r.size(), c) == DecodeError::None;
    };
    std::vector<Report> again, gotAgain;
    for (now += kStepUs; std::none_of(again.begin(), again.end(), isChunk); now += kStepUs)
        ASSERT_TRUE(suit.pump(now, again));
    drain(*t, gotAgain);
    EXPECT_EQ(gotAgain, again);
    const Report& firstChunk = *std::find_if(again.begin(), again.end(), isChunk);
    FrameChunk first;
    ASSERT_EQ(decodeChunk(firstChunk.data(), firstChunk.size(), first), DecodeError::None);
    EXPECT_EQ(first.sequence, options.firstSequence) << "a new epoch starts at the first sequence";
    EXPECT_EQ(first.chunkIndex, 0);
    EXPECT_EQ(suit.dropped(), 0u);
}

// The udev rule that lets a user open the suit without root names the same VID:PID as the protocol.
TEST(HidUdevRule, GrantsTheSuitsHidrawNodesToTheUserAtTheSeat) {
    std::ifstream in(kinema::test::sourceDir() / "resources" / "udev" / "70-kinema-suit.rules");
    ASSERT_TRUE(in) << "resources/udev/70-kinema-suit.rules is missing";
    char usb[64], anyBus[64];
    std::snprintf(usb, sizeof usb, "ATTRS{idVendor}==\"%04x\", ATTRS{idProduct}==\"%04x\"", kVendorId, kProductId);
    std::snprintf(anyBus, sizeof anyBus, "KERNELS==\"*:%04X:%04X.*\"", kVendorId, kProductId);
    int rules = 0, usbRules = 0, anyBusRules = 0;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        ++rules;
        EXPECT_NE(line.find("SUBSYSTEM==\"hidraw\""), std::string::npos) << line;
        EXPECT_NE(line.find("TAG+=\"uaccess\""), std::string::npos) << line;
        EXPECT_NE(line.find("MODE=\"0660\""), std::string::npos) << line;
        usbRules += line.find(usb) != std::string::npos;
        anyBusRules += line.find(anyBus) != std::string::npos;
    }
    EXPECT_EQ(rules, 2);
    EXPECT_EQ(usbRules, 1) << usb;
    EXPECT_EQ(anyBusRules, 1) << anyBus;
}

}  // namespace
