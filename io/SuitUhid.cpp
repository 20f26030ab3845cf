// The software suit as a uhid device (io/SuitUhid.h). /dev/uhid is read and written through stdio, unbuffered,
// one whole struct uhid_event per write, as the kernel expects.

#include "io/SuitUhid.h"

#include <linux/uhid.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>
#include <vector>

#include "core/Error.h"
#include "core/Translate.h"

namespace kinema::io::suit {
namespace {

namespace cs = core::suit;
constexpr char kUhidPath[] = "/dev/uhid";
constexpr std::uint16_t kBusUsb = 0x03;  // BUS_USB of <linux/input.h>
constexpr std::uint8_t kPayloadBytes = 63;

std::vector<std::uint8_t> reportDescriptor() {
    std::vector<std::uint8_t> d = {0x06, 0x00, 0xFF,  // Usage Page (vendor 0xFF00)
                                   0x09, 0x01,        // Usage (1)
                                   0xA1, 0x01,        // Collection (Application)
                                   0x15, 0x00,        //   Logical Minimum (0)
                                   0x26, 0xFF, 0x00,  //   Logical Maximum (255)
                                   0x75, 0x08,        //   Report Size (8)
                                   0x95, kPayloadBytes};  // Report Count (63)
    for (std::uint8_t id : {std::uint8_t{0x01}, std::uint8_t{0x02}})
        d.insert(d.end(), {0x85, id, 0x09, 0x01, 0x81, 0x02});  // Report ID, Usage, Input (Data, Var, Abs)
    for (std::uint8_t id = 0x10; id <= 0x15; ++id)
        d.insert(d.end(), {0x85, id, 0x09, 0x01, 0xB1, 0x02});  // Report ID, Usage, Feature (Data, Var, Abs)
    d.push_back(0xC0);  // End Collection
    return d;
}

void send(std::FILE* f, const uhid_event& ev) {
    if (std::fwrite(&ev, sizeof ev, 1, f) != 1) {
        const int e = errno;  // before the look-up, which may set errno
        throw IoError(core::format(core::translate("kinema::io::SuitUhid", "%1: cannot write: %2"),
                                   {kUhidPath, std::strerror(e)}));
    }
}

}  // namespace

bool uhidAvailable() {
    std::error_code ec;
    return std::filesystem::exists(kUhidPath, ec);
}

std::uint64_t runUhidSuit(cs::SuitEmulator emulator, double seconds, const std::function<bool()>& keepGoing) {
    std::FILE* f = std::fopen(kUhidPath, "r+b");
    if (!f) {
        const int e = errno;  // before the look-up, which may set errno
        throw IoError(core::format(core::translate("kinema::io::SuitUhid", "%1: cannot open: %2"),
                                   {kUhidPath, std::strerror(e)}));
    }
    std::setvbuf(f, nullptr, _IONBF, 0);
    std::uint64_t written = 0;
    try {
        cs::Report infoReport{};
        cs::DeviceInfo info;
        std::string serial = "KEMU";
        if (emulator.getFeature(static_cast<std::uint8_t>(cs::ReportId::DeviceInfo), infoReport) > 0 &&
            cs::decodeDeviceInfo(infoReport.data(), infoReport.size(), info) == cs::DecodeError::None)
            serial = info.serial;
        uhid_event create{};
        create.type = UHID_CREATE2;
        std::snprintf(reinterpret_cast<char*>(create.u.create2.name), sizeof create.u.create2.name, "%s",
                      "Kinema emulated inertial suit");
        std::snprintf(reinterpret_cast<char*>(create.u.create2.uniq), sizeof create.u.create2.uniq, "%s", serial.c_str());
        const std::vector<std::uint8_t> rd = reportDescriptor();
        std::memcpy(create.u.create2.rd_data, rd.data(), rd.size());
        create.u.create2.rd_size = static_cast<std::uint16_t>(rd.size());
        create.u.create2.bus = kBusUsb;
        create.u.create2.vendor = cs::kVendorId;
        create.u.create2.product = cs::kProductId;
        create.u.create2.version = cs::kEmulatorFirmwareMajor << 8 | cs::kEmulatorFirmwareMinor;
        send(f, create);

        const auto start = std::chrono::steady_clock::now();
        std::vector<cs::Report> due;
        for (;;) {
            const auto elapsed = std::chrono::steady_clock::now() - start;
            const double s = std::chrono::duration<double>(elapsed).count();
            if (s >= seconds || (keepGoing && !keepGoing())) break;
            due.clear();
            const bool connected = emulator.poll(
                static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(elapsed).count()), due);
            for (const cs::Report& r : due) {
                uhid_event in{};
                in.type = UHID_INPUT2;
                in.u.input2.size = static_cast<std::uint16_t>(r.size());
                std::memcpy(in.u.input2.data, r.data(), r.size());
                send(f, in);
                ++written;
            }
            if (!connected) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        uhid_event destroy{};
        destroy.type = UHID_DESTROY;
        send(f, destroy);
    } catch (...) {
        std::fclose(f);
        throw;
    }
    std::fclose(f);
    return written;
}

}  // namespace kinema::io::suit
