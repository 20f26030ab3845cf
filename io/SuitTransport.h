#pragma once
// How Kinema talks to an inertial suit (docs/suit-protocol.md): one device behind one interface, whether it
// is a real suit over USB HID (hidapi's hidraw backend, io/SuitHid.cpp, the only file that includes
// hidapi.h), the software suit of core/SuitEmulator.h in this process, or a raw report log played back.
// A transport is not thread-safe: every call on one device comes from one thread (hidapi#532), the
// acquisition thread of io/SuitAcquisition.h.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/SuitEmulator.h"

namespace kinema::io::suit {

/// A suit that can be opened, as enumeration finds it.
struct SuitDeviceInfo {
    enum class Kind : std::uint8_t { Hid, Emulator, Replay };
    Kind kind = Kind::Hid;
    std::string path;          ///< hidraw node ("/dev/hidraw3"), "emulator", or the log's path
    std::string serial;        ///< the USB serial number (reconnection looks for it again)
    std::string manufacturer;
    std::string product;
    std::uint16_t vendorId = 0, productId = 0, usagePage = 0, usage = 0;
    std::uint16_t releaseNumber = 0;
    int interfaceNumber = -1;
};

/// One open device. read() returns the bytes of one input report (ID first), 0 when `timeoutMs` passed
/// without one, −1 when the device is gone (unplugged, closed); then lastError() says why.
class SuitTransport {
public:
    virtual ~SuitTransport() = default;
    virtual int read(std::uint8_t* buffer, std::size_t size, int timeoutMs) = 0;
    /// Feature report `id` into buffer (buffer[0] = id on return); bytes read, −1 when the device stalls
    /// the request (an unknown id: hidapi's "Broken pipe") or fails.
    virtual int getFeature(std::uint8_t id, std::uint8_t* buffer, std::size_t size) = 0;
    /// Sends a feature report (data[0] is its id); bytes written or −1.
    virtual int sendFeature(const std::uint8_t* data, std::size_t size) = 0;
    /// Sends an output report; bytes written or −1 (the suit defines none yet; kept for the test path).
    virtual int write(const std::uint8_t* data, std::size_t size) = 0;
    virtual std::string lastError() const = 0;
    virtual SuitDeviceInfo info() const = 0;
};

/// Suits on USB: hidapi enumeration filtered by VID:PID 1209:5EED and the vendor usage page 0xFF00.
/// Never throws; an empty list when hidapi cannot enumerate (then `error`, when given, says why).
std::vector<SuitDeviceInfo> enumerateHidSuits(std::string* error = nullptr);
/// Opens the suit with this serial number (or hidraw path). Null when absent; `error` says why.
std::unique_ptr<SuitTransport> openHidSuit(const std::string& serialOrPath, std::string* error = nullptr);

/// The software suit in this process. realTime: reports become readable when the emulator's clock (the
/// host's steady clock since opening) reaches them; false: as fast as they are read (tests, benchmarks).
std::unique_ptr<SuitTransport> openEmulatedSuit(core::suit::SuitEmulator emulator, bool realTime = true);

/// A raw report log (io/SuitRawLog.h) played back with its recorded timing (realTime) or at once.
/// Throws kinema::Error naming the file when it is not a log.
std::unique_ptr<SuitTransport> openReplay(const std::filesystem::path& rawLog, bool realTime = true);

}  // namespace kinema::io::suit
