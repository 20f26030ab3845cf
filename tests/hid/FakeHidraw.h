#pragma once
// A stand-in for the kernel's /dev/hidrawN and for libudev, so that Debian's libhidapi-hidraw (0.13.1) runs
// its real code without hardware (docs/suit-protocol.md, "Testing the real hidapi code path").
//
// This executable defines open(), ioctl() and the udev_* functions the library imports; the dynamic linker
// binds the library's calls to these definitions (symbol interposition: an executable's symbols come first
// in the lookup order, no LD_PRELOAD). Each plugged node gets a fake sysfs tree (uevent, report_descriptor,
// the USB parents' attributes) and a device node path; opening that path makes a SOCK_SEQPACKET socketpair:
// the library reads, polls and writes its end as it would /dev/hidrawN (one report per datagram), the test
// plays the device on the other end, and closing the device end (unplug) reads as a disconnect. The
// feature-report ioctls are answered by the node's handlers. Every other path and descriptor goes to the
// C library's open() and ioctl() (found with dlsym(RTLD_NEXT)), so GoogleTest and the rest are unaffected.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace kinema::test::hid {

/// The functions of libhidapi-hidraw's import table that this fake defines.
const std::vector<std::string>& interposedFunctions();

/// One hidraw node as the kernel and udev would describe it.
struct FakeHidrawNode {
    std::uint16_t vendorId = 0, productId = 0;
    std::uint32_t busType = 0x03;  ///< BUS_USB
    std::string serial, manufacturer, product;
    std::uint16_t releaseNumber = 0x0100;  ///< bcdDevice
    int interfaceNumber = 0;
    std::vector<std::uint8_t> reportDescriptor;
    /// HIDIOCGFEATURE: data[0] is the report ID; fill up to `size` bytes and return how many (the ID
    /// included), or −1 to stall (the library then fails with EPIPE, "Broken pipe"). Null: every ID stalls.
    std::function<int(std::uint8_t* data, std::size_t size)> getFeature;
    /// HIDIOCSFEATURE: data[0] is the report ID; return the bytes taken or −1 to stall.
    std::function<int(const std::uint8_t* data, std::size_t size)> setFeature;
};

/// The fake kernel: nodes appear and disappear as a suit is plugged and unplugged. Thread-safe.
class FakeHidraw {
public:
    /// Adds a node (a new minor number each time, like the kernel) and returns its device path
    /// ("/dev/hidraw<N>"); enumeration sees it from now on.
    static std::string plug(FakeHidrawNode node);
    /// Removes the node: enumeration no longer sees it, the device end of an open connection is closed
    /// (the host's poll sees POLLHUP), its ioctls fail with ENODEV, opening the path fails with ENOENT.
    static void unplug(const std::string& devicePath);
    /// The device end of the socketpair made when the host opened `devicePath`; −1 when it is not open.
    /// Write one input report per send(); read what the host wrote. Owned by the fake (closed on unplug).
    static int deviceEnd(const std::string& devicePath);
    /// Removes every node (between tests).
    static void reset();
    /// How many times the host opened a fake device node, and how many ioctls it sent to one.
    static int openCount();
    static int ioctlCount();
};

}  // namespace kinema::test::hid
