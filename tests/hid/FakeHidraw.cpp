// The fake kernel and udev of tests/hid/FakeHidraw.h: definitions of open(), ioctl() and the udev_*
// functions that libhidapi-hidraw 0.13.1 imports (`nm -D --undefined-only` on the library; the guard test
// in HidImportTest.cpp checks that list). What the library does with them (linux/hid.c of hidapi 0.13.1):
// hid_enumerate walks udev's "hidraw" list, reads <syspath>/device/uevent (VID:PID) and
// <syspath>/device/report_descriptor (usage page and usage) with open() + read(), takes the serial and the
// product from the parent "hid" device's uevent and the USB parents' attributes; hid_open_path open()s the
// node and checks it with HIDIOCGRDESCSIZE; reads are poll() + read(), feature reports HIDIOCG/SFEATURE.

#include "hid/FakeHidraw.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <linux/hidraw.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/types.h>
#include <unistd.h>

#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>

namespace kinema::test::hid {
namespace {

constexpr const char* kSysRoot = "/sys/devices/kinema-fake-hid/usb1";
constexpr const char* kDevPrefix = "/dev/hidraw";
constexpr unsigned kFakeMajor = 240;  // a "local/experimental use" character major

enum class Level { Hidraw, Hid, UsbInterface, UsbDevice };
constexpr int kLevels = 4;

struct Node {
    FakeHidrawNode d;
    int minor = 0;
    dev_t devnum = 0;
    std::string devnode;
    std::string syspath[kLevels];
    std::map<std::string, std::string> attrs[kLevels];  // sysfs attributes per level (strings outlive calls)
    bool present = true;
    int hostFd = -1, deviceFd = -1;  // the open connection's ends
    ino_t hostInode = 0;             // to tell the host's descriptor from a later one with the same number
};

struct Registry {
    std::mutex m;
    std::vector<std::shared_ptr<Node>> nodes;  // plugged, in plug order
    std::map<int, std::shared_ptr<Node>> hostFds;
    int nextMinor = 0;
    int opens = 0, ioctls = 0;
};

// Never destroyed: open() may still be called while static objects are torn down at exit.
Registry& registry() {
    static Registry* r = new Registry;
    return *r;
}

using OpenFn = int (*)(const char*, int, ...);
using IoctlFn = int (*)(int, unsigned long, ...);

OpenFn realOpen() {
    static const auto fn = reinterpret_cast<OpenFn>(dlsym(RTLD_NEXT, "open"));
    return fn;
}
IoctlFn realIoctl() {
    static const auto fn = reinterpret_cast<IoctlFn>(dlsym(RTLD_NEXT, "ioctl"));
    return fn;
}

bool startsWith(const char* s, const char* prefix) { return std::strncmp(s, prefix, std::strlen(prefix)) == 0; }

std::string hex(unsigned value, int digits) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%0*X", digits, value);
    return buf;
}

// A read-only file in memory holding `bytes` (what the library read()s as a sysfs file).
int memoryFile(const void* bytes, std::size_t size) {
    const int fd = memfd_create("kinema-fake-sysfs", MFD_CLOEXEC);
    if (fd < 0) return -1;
    if (::write(fd, bytes, size) != static_cast<ssize_t>(size) || lseek(fd, 0, SEEK_SET) != 0) {
        close(fd);
        errno = EIO;
        return -1;
    }
    return fd;
}

// True when the host's descriptor of `n` is still the socket the fake handed out.
bool hostFdIsCurrent(const Node& n) {
    struct stat s {};
    return n.hostFd >= 0 && fstat(n.hostFd, &s) == 0 && S_ISSOCK(s.st_mode) && s.st_ino == n.hostInode;
}

void closeConnection(Registry& r, Node& n) {
    if (n.deviceFd >= 0) close(n.deviceFd);
    r.hostFds.erase(n.hostFd);
    n.deviceFd = n.hostFd = -1;
    n.hostInode = 0;
}

// open() of a path of the fake: true when the path is ours (then `result` is the descriptor or −1).
bool openFake(const char* path, int& result) {
    if (!startsWith(path, kDevPrefix) && !startsWith(path, kSysRoot)) return false;
    Registry& r = registry();
    const std::lock_guard<std::mutex> lock(r.m);
    for (const std::shared_ptr<Node>& n : r.nodes) {
        const std::string sys = n->syspath[static_cast<int>(Level::Hidraw)];
        if (path == sys + "/device/uevent") {
            const std::string& text = n->attrs[static_cast<int>(Level::Hid)]["uevent"];
            result = memoryFile(text.data(), text.size());
            return true;
        }
        if (path == sys + "/device/report_descriptor") {
            result = memoryFile(n->d.reportDescriptor.data(), n->d.reportDescriptor.size());
            return true;
        }
        if (path != n->devnode) continue;
        if (n->hostFd >= 0) {
            if (hostFdIsCurrent(*n)) {  // one open at a time is all these tests need
                errno = EBUSY;
                result = -1;
                return true;
            }
            closeConnection(r, *n);  // the host closed its end: a fresh connection
        }
        int sv[2];
        if (socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, sv) != 0) {
            result = -1;
            return true;
        }
        struct stat s {};
        fstat(sv[0], &s);
        n->hostFd = sv[0];
        n->deviceFd = sv[1];
        n->hostInode = s.st_ino;
        r.hostFds[sv[0]] = n;
        ++r.opens;
        result = sv[0];
        return true;
    }
    // A path of the fake's tree or a hidraw node that is not plugged: in this executable the fake is the
    // only kernel there is.
    errno = ENOENT;
    result = -1;
    return true;
}

// ioctl() on a descriptor of the fake: true when it is ours (then `result` is what ioctl returns).
bool ioctlFake(int fd, unsigned long request, void* arg, int& result) {
    Registry& r = registry();
    std::shared_ptr<Node> n;
    {
        const std::lock_guard<std::mutex> lock(r.m);
        const auto it = r.hostFds.find(fd);
        if (it == r.hostFds.end()) return false;
        if (!hostFdIsCurrent(*it->second)) {  // closed by the host and the number reused
            r.hostFds.erase(it);
            return false;
        }
        n = it->second;
        ++r.ioctls;
        if (!n->present) {
            errno = ENODEV;
            result = -1;
            return true;
        }
    }
    auto fail = [&](int e) {
        errno = e;
        result = -1;
        return true;
    };
    if (_IOC_TYPE(request) != 'H') return fail(ENOTTY);
    const std::size_t len = _IOC_SIZE(request);
    const auto* descriptor = &n->d.reportDescriptor;
    switch (_IOC_NR(request)) {
    case _IOC_NR(HIDIOCGRDESCSIZE):
        *static_cast<int*>(arg) = static_cast<int>(descriptor->size());
        result = 0;
        return true;
    case _IOC_NR(HIDIOCGRDESC): {
        auto* out = static_cast<hidraw_report_descriptor*>(arg);
        if (out->size < descriptor->size() || out->size > HID_MAX_DESCRIPTOR_SIZE) return fail(EINVAL);
        std::memcpy(out->value, descriptor->data(), descriptor->size());
        result = 0;
        return true;
    }
    case _IOC_NR(HIDIOCGRAWINFO): {
        auto* out = static_cast<hidraw_devinfo*>(arg);
        out->bustype = n->d.busType;
        out->vendor = static_cast<__s16>(n->d.vendorId);
        out->product = static_cast<__s16>(n->d.productId);
        result = 0;
        return true;
    }
    case _IOC_NR(HIDIOCGFEATURE(0)): {
        if (len == 0) return fail(EINVAL);
        const int got = n->d.getFeature ? n->d.getFeature(static_cast<std::uint8_t*>(arg), len) : -1;
        if (got < 0) return fail(EPIPE);  // the device stalled the control transfer
        result = got;
        return true;
    }
    case _IOC_NR(HIDIOCSFEATURE(0)): {
        if (len == 0) return fail(EINVAL);
        const int took = n->d.setFeature ? n->d.setFeature(static_cast<const std::uint8_t*>(arg), len) : -1;
        if (took < 0) return fail(EPIPE);
        result = took;
        return true;
    }
    default:
        return fail(EINVAL);
    }
}

std::shared_ptr<Node> nodeBySyspath(const char* syspath) {
    Registry& r = registry();
    const std::lock_guard<std::mutex> lock(r.m);
    for (const std::shared_ptr<Node>& n : r.nodes)
        if (n->syspath[static_cast<int>(Level::Hidraw)] == syspath) return n;
    return nullptr;
}

}  // namespace

const std::vector<std::string>& interposedFunctions() {
    static const std::vector<std::string> names = {
        "open", "ioctl", "udev_new", "udev_unref", "udev_enumerate_new", "udev_enumerate_unref",
        "udev_enumerate_add_match_subsystem", "udev_enumerate_scan_devices", "udev_enumerate_get_list_entry",
        "udev_list_entry_get_next", "udev_list_entry_get_name", "udev_device_new_from_syspath",
        "udev_device_new_from_devnum", "udev_device_get_parent_with_subsystem_devtype",
        "udev_device_get_syspath", "udev_device_get_devnode", "udev_device_get_sysattr_value",
        "udev_device_unref"};
    return names;
}

std::string FakeHidraw::plug(FakeHidrawNode node) {
    Registry& r = registry();
    const std::lock_guard<std::mutex> lock(r.m);
    auto n = std::make_shared<Node>();
    n->minor = r.nextMinor++;
    n->devnum = makedev(kFakeMajor, static_cast<unsigned>(n->minor));
    n->devnode = kDevPrefix + std::to_string(n->minor);
    const std::string port = "1-" + std::to_string(n->minor + 1);
    const std::string usb = std::string(kSysRoot) + "/" + port;
    const std::string intf = usb + "/" + port + ":1." + std::to_string(node.interfaceNumber);
    const std::string hid = intf + "/" + hex(node.busType, 4) + ":" + hex(node.vendorId, 4) + ":" +
                            hex(node.productId, 4) + "." + hex(static_cast<unsigned>(n->minor + 1), 4);
    n->syspath[static_cast<int>(Level::UsbDevice)] = usb;
    n->syspath[static_cast<int>(Level::UsbInterface)] = intf;
    n->syspath[static_cast<int>(Level::Hid)] = hid;
    n->syspath[static_cast<int>(Level::Hidraw)] = hid + "/hidraw/hidraw" + std::to_string(n->minor);
    // The kernel's uevent of the HID device (drivers/hid/hid-core.c: hid_uevent).
    n->attrs[static_cast<int>(Level::Hid)]["uevent"] =
        "DRIVER=hid-generic\nHID_ID=" + hex(node.busType, 4) + ":" + hex(node.vendorId, 8) + ":" +
        hex(node.productId, 8) + "\nHID_NAME=" + node.manufacturer + " " + node.product + "\nHID_PHYS=usb-fake-" +
        port + "/input" + std::to_string(node.interfaceNumber) + "\nHID_UNIQ=" + node.serial + "\n";
    n->attrs[static_cast<int>(Level::Hidraw)]["dev"] =
        std::to_string(kFakeMajor) + ":" + std::to_string(n->minor);
    n->attrs[static_cast<int>(Level::UsbInterface)]["bInterfaceNumber"] =
        hex(static_cast<unsigned>(node.interfaceNumber), 2);
    auto& usbAttrs = n->attrs[static_cast<int>(Level::UsbDevice)];
    usbAttrs["manufacturer"] = node.manufacturer;
    usbAttrs["product"] = node.product;
    usbAttrs["serial"] = node.serial;
    usbAttrs["idVendor"] = hex(node.vendorId, 4);
    usbAttrs["idProduct"] = hex(node.productId, 4);
    usbAttrs["bcdDevice"] = hex(node.releaseNumber, 4);
    n->d = std::move(node);
    r.nodes.push_back(n);
    return n->devnode;
}

void FakeHidraw::unplug(const std::string& devicePath) {
    Registry& r = registry();
    const std::lock_guard<std::mutex> lock(r.m);
    for (auto it = r.nodes.begin(); it != r.nodes.end(); ++it) {
        if ((*it)->devnode != devicePath) continue;
        Node& n = **it;
        n.present = false;
        // The host keeps its descriptor until it closes it: the mapping stays so that its ioctls see ENODEV.
        if (n.deviceFd >= 0) close(n.deviceFd);
        n.deviceFd = -1;
        r.nodes.erase(it);
        return;
    }
}

int FakeHidraw::deviceEnd(const std::string& devicePath) {
    Registry& r = registry();
    const std::lock_guard<std::mutex> lock(r.m);
    for (const std::shared_ptr<Node>& n : r.nodes)
        if (n->devnode == devicePath) return n->deviceFd;
    return -1;
}

void FakeHidraw::reset() {
    std::vector<std::string> paths;
    {
        const std::lock_guard<std::mutex> lock(registry().m);
        for (const std::shared_ptr<Node>& n : registry().nodes) paths.push_back(n->devnode);
    }
    for (const std::string& p : paths) unplug(p);
}

int FakeHidraw::openCount() {
    const std::lock_guard<std::mutex> lock(registry().m);
    return registry().opens;
}

int FakeHidraw::ioctlCount() {
    const std::lock_guard<std::mutex> lock(registry().m);
    return registry().ioctls;
}

}  // namespace kinema::test::hid

using kinema::test::hid::Level;
using kinema::test::hid::Node;

// libudev's opaque types, as this fake defines them.
struct udev {};
struct udev_list_entry {
    std::string name;
    udev_list_entry* next = nullptr;
};
struct udev_enumerate {
    bool hidraw = false;
    std::vector<udev_list_entry> entries;
};
struct udev_device {
    std::shared_ptr<Node> node;
    Level level = Level::Hidraw;
    std::unique_ptr<udev_device> parents[kinema::test::hid::kLevels];  // owned by the child, as in libudev
};

extern "C" {

int open(const char* path, int flags, ...) {
    mode_t mode = 0;
    if ((flags & O_CREAT) != 0 || (flags & O_TMPFILE) == O_TMPFILE) {
        va_list ap;
        va_start(ap, flags);
        mode = static_cast<mode_t>(va_arg(ap, int));
        va_end(ap);
    }
    int fd = -1;
    if (kinema::test::hid::openFake(path, fd)) return fd;
    return kinema::test::hid::realOpen()(path, flags, mode);
}

int ioctl(int fd, unsigned long request, ...) noexcept {
    va_list ap;
    va_start(ap, request);
    void* arg = va_arg(ap, void*);
    va_end(ap);
    int result = -1;
    if (kinema::test::hid::ioctlFake(fd, request, arg, result)) return result;
    return kinema::test::hid::realIoctl()(fd, request, arg);
}

udev* udev_new(void) { return new udev; }
udev* udev_unref(udev* u) {
    delete u;
    return nullptr;
}

udev_enumerate* udev_enumerate_new(udev*) { return new udev_enumerate; }
udev_enumerate* udev_enumerate_unref(udev_enumerate* e) {
    delete e;
    return nullptr;
}
int udev_enumerate_add_match_subsystem(udev_enumerate* e, const char* subsystem) {
    if (!e || !subsystem) return -EINVAL;
    e->hidraw = std::strcmp(subsystem, "hidraw") == 0;
    return 0;
}
int udev_enumerate_scan_devices(udev_enumerate* e) {
    if (!e) return -EINVAL;
    e->entries.clear();
    if (!e->hidraw) return 0;
    {
        auto& r = kinema::test::hid::registry();
        const std::lock_guard<std::mutex> lock(r.m);
        for (const std::shared_ptr<Node>& n : r.nodes)
            e->entries.push_back({n->syspath[static_cast<int>(Level::Hidraw)], nullptr});
    }
    for (std::size_t i = 0; i + 1 < e->entries.size(); ++i) e->entries[i].next = &e->entries[i + 1];
    return 0;
}
udev_list_entry* udev_enumerate_get_list_entry(udev_enumerate* e) {
    return e && !e->entries.empty() ? &e->entries.front() : nullptr;
}
udev_list_entry* udev_list_entry_get_next(udev_list_entry* entry) { return entry ? entry->next : nullptr; }
const char* udev_list_entry_get_name(udev_list_entry* entry) { return entry ? entry->name.c_str() : nullptr; }

udev_device* udev_device_new_from_syspath(udev*, const char* syspath) {
    std::shared_ptr<Node> n = syspath ? kinema::test::hid::nodeBySyspath(syspath) : nullptr;
    if (!n) {
        errno = ENODEV;
        return nullptr;
    }
    auto* d = new udev_device;
    d->node = std::move(n);
    return d;
}
// A socket has no device number (fstat gives st_rdev 0): then the one node the host has open is meant.
udev_device* udev_device_new_from_devnum(udev*, char type, dev_t devnum) {
    auto& r = kinema::test::hid::registry();
    std::shared_ptr<Node> found;
    {
        const std::lock_guard<std::mutex> lock(r.m);
        int openNodes = 0;
        for (const std::shared_ptr<Node>& n : r.nodes) {
            if (type == 'c' && devnum != 0 && n->devnum == devnum) found = n;
            if (devnum == 0 && n->hostFd >= 0 && ++openNodes == 1) found = n;
        }
        if (devnum == 0 && openNodes != 1) found = nullptr;
    }
    if (!found) {
        errno = ENODEV;
        return nullptr;
    }
    auto* d = new udev_device;
    d->node = std::move(found);
    return d;
}
udev_device* udev_device_get_parent_with_subsystem_devtype(udev_device* d, const char* subsystem,
                                                           const char* devtype) {
    if (!d || !subsystem) return nullptr;
    Level want;
    if (std::strcmp(subsystem, "hid") == 0) want = Level::Hid;
    else if (std::strcmp(subsystem, "usb") == 0 && devtype && std::strcmp(devtype, "usb_device") == 0)
        want = Level::UsbDevice;
    else if (std::strcmp(subsystem, "usb") == 0) want = Level::UsbInterface;  // the nearest USB parent
    else return nullptr;
    if (static_cast<int>(want) <= static_cast<int>(d->level)) return nullptr;
    auto& slot = d->parents[static_cast<int>(want)];
    if (!slot) {
        slot = std::make_unique<udev_device>();
        slot->node = d->node;
        slot->level = want;
    }
    return slot.get();
}
const char* udev_device_get_syspath(udev_device* d) {
    return d ? d->node->syspath[static_cast<int>(d->level)].c_str() : nullptr;
}
const char* udev_device_get_devnode(udev_device* d) {
    return d && d->level == Level::Hidraw ? d->node->devnode.c_str() : nullptr;
}
const char* udev_device_get_sysattr_value(udev_device* d, const char* name) {
    if (!d || !name) return nullptr;
    const auto& attrs = d->node->attrs[static_cast<int>(d->level)];
    const auto it = attrs.find(name);
    return it == attrs.end() ? nullptr : it->second.c_str();
}
udev_device* udev_device_unref(udev_device* d) {
    delete d;
    return nullptr;
}

}  // extern "C"
