// The suit over USB HID: hidapi's hidraw backend (docs/suit-protocol.md, "Transport"). The only file of
// Kinema that includes hidapi.h (tests/core/LayerRuleTest.cpp checks it). Its real code path is tested
// without hardware by tests/hid/, which stands in for the kernel's /dev/hidrawN and udev.

#include <hidapi.h>

#include <cwchar>
#include <mutex>
#include <string>
#include <utility>

#include "core/SuitProtocol.h"
#include "core/Translate.h"
#include "io/SuitTransport.h"

namespace kinema::io::suit {
namespace {

// hidapi keeps the error of its global calls (enumerate, open) in one static string, and hid_enumerate
// calls hid_init again each time: the global calls are serialised by this mutex, device calls are not (one
// device belongs to one thread, hidapi#532).
std::mutex& globalHidMutex() {
    static std::mutex m;
    return m;
}

// hid_init once per process, whichever thread gets there first. Returns false (and the reason) when it fails.
bool initHidapi(std::string* error) {
    static std::once_flag once;
    static int result = 0;
    std::call_once(once, [] { result = hid_init(); });
    if (result != 0 && error)
        *error =
            core::translate("kinema::io::SuitHid", "The USB HID library (hidapi) could not be initialised.");
    return result == 0;
}

// hidapi's wide strings (UTF-32 on Linux) as UTF-8.
std::string toUtf8(const wchar_t* w) {
    std::string s;
    if (!w) return s;
    for (; *w; ++w) {
        const auto c = static_cast<std::uint32_t>(*w);
        if (c < 0x80) {
            s += static_cast<char>(c);
        } else if (c < 0x800) {
            s += static_cast<char>(0xC0 | (c >> 6));
            s += static_cast<char>(0x80 | (c & 0x3F));
        } else if (c < 0x10000) {
            s += static_cast<char>(0xE0 | (c >> 12));
            s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
            s += static_cast<char>(0x80 | (c & 0x3F));
        } else {
            s += static_cast<char>(0xF0 | (c >> 18));
            s += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
            s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
            s += static_cast<char>(0x80 | (c & 0x3F));
        }
    }
    return s;
}

// The text of hidapi's last error (of `dev`, or of the last global call when null).
std::string hidErrorText(hid_device* dev) {
    const std::string text = toUtf8(hid_error(dev));
    return text.empty() ? core::translate("kinema::io::SuitHid", "unknown hidapi error") : text;
}

bool isSuit(const hid_device_info& d) {
    return d.vendor_id == core::suit::kVendorId && d.product_id == core::suit::kProductId &&
           d.usage_page == core::suit::kUsagePage && d.usage == core::suit::kUsage;
}

SuitDeviceInfo toInfo(const hid_device_info& d) {
    SuitDeviceInfo info;
    info.kind = SuitDeviceInfo::Kind::Hid;
    info.path = d.path ? d.path : "";
    info.serial = toUtf8(d.serial_number);
    info.manufacturer = toUtf8(d.manufacturer_string);
    info.product = toUtf8(d.product_string);
    info.vendorId = d.vendor_id;
    info.productId = d.product_id;
    info.usagePage = d.usage_page;
    info.usage = d.usage;
    info.releaseNumber = d.release_number;
    info.interfaceNumber = d.interface_number;
    return info;
}

// Call with globalHidMutex() held.
std::vector<SuitDeviceInfo> enumerateLocked(std::string* error) {
    std::vector<SuitDeviceInfo> suits;
    hid_device_info* all = hid_enumerate(core::suit::kVendorId, core::suit::kProductId);
    // One entry per top-level collection: a composite device lists its other interfaces too.
    for (const hid_device_info* d = all; d; d = d->next)
        if (isSuit(*d)) suits.push_back(toInfo(*d));
    const bool otherInterfaces = all != nullptr;
    hid_free_enumeration(all);
    if (suits.empty() && error) {
        const std::string hidapiSays = otherInterfaces ? std::string() : hidErrorText(nullptr);
        if (otherInterfaces)
            *error =
                core::translate("kinema::io::SuitHid",
                                "No suit is connected: a USB device 1209:5EED is, but none of its interfaces "
                                "is on the vendor usage page 0xFF00 (usage 0x01).");
        else if (hidapiSays.rfind("No HID devices", 0) == 0)  // hidapi's own words
            *error =
                core::translate("kinema::io::SuitHid",
                                "No suit is connected (looked for USB HID 1209:5EED on the vendor usage page "
                                "0xFF00).");
        else
            *error = core::format(
                core::translate("kinema::io::SuitHid",
                                "No suit was found: the HID devices could not be listed (hidapi: "
                                "%1)."),
                {hidapiSays});
    }
    return suits;
}

class HidTransport final : public SuitTransport {
public:
    HidTransport(hid_device* dev, SuitDeviceInfo info) : dev_(dev), info_(std::move(info)) {}
    ~HidTransport() override { hid_close(dev_); }
    HidTransport(const HidTransport&) = delete;
    HidTransport& operator=(const HidTransport&) = delete;

    int read(std::uint8_t* buffer, std::size_t size, int timeoutMs) override {
        if (disconnected_) return -1;
        const int n = hid_read_timeout(dev_, buffer, size, timeoutMs);
        if (n < 0) {
            // hidraw reports an unplugged device as a poll error; hidapi then says "device disconnected".
            disconnected_ = true;
            lastError_ = core::format(core::translate("kinema::io::SuitHid", "The suit %1 (%2) is gone: %3"),
                                      {info_.serial, info_.path, hidErrorText(dev_)});
            return -1;
        }
        return n;
    }

    int getFeature(std::uint8_t id, std::uint8_t* buffer, std::size_t size) override {
        if (size == 0)
            return fail(core::format(
                core::translate("kinema::io::SuitHid", "feature report 0x%1: the buffer is empty."),
                {hex(id)}));
        buffer[0] = id;
        const int n = hid_get_feature_report(dev_, buffer, size);
        // A stalled (unknown) report: "ioctl (GFEATURE): Broken pipe"; the device stays usable.
        if (n < 0)
            return fail(
                core::format(core::translate("kinema::io::SuitHid", "Reading feature report 0x%1 failed: %2"),
                             {hex(id), hidErrorText(dev_)}));
        return n;
    }

    int sendFeature(const std::uint8_t* data, std::size_t size) override {
        if (size == 0)
            return fail(
                core::translate("kinema::io::SuitHid", "Sending a feature report failed: it is empty."));
        const int n = hid_send_feature_report(dev_, data, size);
        if (n < 0)
            return fail(
                core::format(core::translate("kinema::io::SuitHid", "Sending feature report 0x%1 failed: %2"),
                             {hex(data[0]), hidErrorText(dev_)}));
        return n;
    }

    int write(const std::uint8_t* data, std::size_t size) override {
        if (size == 0)
            return fail(
                core::translate("kinema::io::SuitHid", "Sending an output report failed: it is empty."));
        const int n = hid_write(dev_, data, size);
        if (n < 0)
            return fail(
                core::format(core::translate("kinema::io::SuitHid", "Sending output report 0x%1 failed: %2"),
                             {hex(data[0]), hidErrorText(dev_)}));
        return n;
    }

    std::string lastError() const override { return lastError_; }
    SuitDeviceInfo info() const override { return info_; }

private:
    static std::string hex(std::uint8_t v) {
        static const char digits[] = "0123456789ABCDEF";
        return {digits[v >> 4], digits[v & 0xF]};
    }
    int fail(std::string message) {
        lastError_ = std::move(message);
        return -1;
    }

    hid_device* dev_;
    SuitDeviceInfo info_;
    std::string lastError_;
    bool disconnected_ = false;
};

}  // namespace

std::vector<SuitDeviceInfo> enumerateHidSuits(std::string* error) {
    if (!initHidapi(error)) return {};
    const std::lock_guard<std::mutex> lock(globalHidMutex());
    return enumerateLocked(error);
}

std::unique_ptr<SuitTransport> openHidSuit(const std::string& serialOrPath, std::string* error) {
    if (!initHidapi(error)) return nullptr;
    const std::lock_guard<std::mutex> lock(globalHidMutex());
    std::string why;
    const std::vector<SuitDeviceInfo> suits = enumerateLocked(&why);
    // By serial first (what reconnection looks for), then by hidraw path. Opened by path, not with
    // hid_open(VID, PID, serial): that would take the first interface of the device, whatever its usage page.
    const SuitDeviceInfo* found = nullptr;
    for (const SuitDeviceInfo& s : suits)
        if (!found && s.serial == serialOrPath) found = &s;
    for (const SuitDeviceInfo& s : suits)
        if (!found && s.path == serialOrPath) found = &s;
    if (!found) {
        if (error) {
            if (suits.empty()) {
                *error =
                    core::format(core::translate("kinema::io::SuitHid",
                                                 "No suit with serial number or path '%1' is connected. %2"),
                                 {serialOrPath, why});
            } else {
                std::string connected;  // " SERIAL at PATH" for each
                for (const SuitDeviceInfo& s : suits)
                    connected +=
                        " " + core::format(core::translate("kinema::io::SuitHid", "%1 at %2",
                                                           "a connected suit: its serial at its path"),
                                           {s.serial, s.path});
                *error = core::format(core::translate("kinema::io::SuitHid",
                                                      "No suit with serial number or path '%1' is connected "
                                                      "(connected:%2)."),
                                      {serialOrPath, connected});
            }
        }
        return nullptr;
    }
    hid_device* dev = hid_open_path(found->path.c_str());
    if (!dev) {
        // Most often the permissions of /dev/hidrawN: resources/udev/70-kinema-suit.rules grants them.
        if (error)
            *error = core::format(
                core::translate("kinema::io::SuitHid",
                                "The suit %1 at %2 could not be opened: %3 (without root, install "
                                "resources/udev/70-kinema-suit.rules)."),
                {found->serial, found->path, hidErrorText(nullptr)});
        return nullptr;
    }
    return std::make_unique<HidTransport>(dev, *found);
}

}  // namespace kinema::io::suit
