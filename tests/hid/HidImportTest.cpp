// The guard of tests/hid/: the fake kernel of FakeHidraw.cpp works only while libhidapi-hidraw reaches the
// system through exactly the functions the fake defines. A new hidapi that calls openat(), or a udev
// function the fake lacks, would reach the real system instead (and the other tests would fail in ways
// that do not say why): this test reads the import table of the library actually loaded and says so.
// And the fake must not get in the way of the rest of the program: other paths and descriptors go to the
// C library.

#include <gtest/gtest.h>

#include <dlfcn.h>
#include <elf.h>
#include <fcntl.h>
#include <linux/hidraw.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "hid/FakeHidraw.h"

namespace {

// Functions a hidraw backend could reach the system with besides those the fake defines: each would
// bypass it. (read, write, poll, close and fstat act on the descriptors the fake hands out, and need no
// fake of their own.)
const std::vector<std::string> kBypasses = {"open64", "openat", "openat64", "__open_2", "__open64_2",
                                            "__openat_2", "fopen", "fopen64", "opendir", "syscall",
                                            "readlink", "realpath", "stat", "lstat", "access"};

// The library that defines hid_enumerate in this process (the one the dynamic linker loaded).
std::string loadedHidapiLibrary() {
    void* sym = dlsym(RTLD_DEFAULT, "hid_enumerate");
    Dl_info info{};
    if (!sym || dladdr(sym, &info) == 0 || !info.dli_fname) return {};
    return info.dli_fname;
}

// The undefined (imported) symbols of a 64-bit ELF shared object's dynamic symbol table, or an empty set
// and `error` when the file cannot be read as one.
std::set<std::string> importedSymbols(const std::string& path, std::string& error) {
    std::ifstream in(path, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    Elf64_Ehdr eh{};
    if (bytes.size() < sizeof eh) return error = path + " is too short for an ELF file", std::set<std::string>{};
    std::memcpy(&eh, bytes.data(), sizeof eh);
    if (std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0 || eh.e_ident[EI_CLASS] != ELFCLASS64)
        return error = path + " is not a 64-bit ELF file", std::set<std::string>{};
    auto section = [&](std::size_t i) {
        Elf64_Shdr sh{};
        std::memcpy(&sh, bytes.data() + eh.e_shoff + i * eh.e_shentsize, sizeof sh);
        return sh;
    };
    if (eh.e_shoff + std::size_t{eh.e_shnum} * eh.e_shentsize > bytes.size())
        return error = path + ": the section headers are cut off", std::set<std::string>{};
    std::set<std::string> names;
    for (std::size_t i = 0; i < eh.e_shnum; ++i) {
        const Elf64_Shdr dynsym = section(i);
        if (dynsym.sh_type != SHT_DYNSYM || dynsym.sh_link >= eh.e_shnum) continue;
        const Elf64_Shdr strtab = section(dynsym.sh_link);
        if (dynsym.sh_offset + dynsym.sh_size > bytes.size() || strtab.sh_offset + strtab.sh_size > bytes.size())
            return error = path + ": the dynamic symbol table is cut off", std::set<std::string>{};
        for (std::size_t off = 0; off + sizeof(Elf64_Sym) <= dynsym.sh_size; off += sizeof(Elf64_Sym)) {
            Elf64_Sym sym{};
            std::memcpy(&sym, bytes.data() + dynsym.sh_offset + off, sizeof sym);
            if (sym.st_shndx != SHN_UNDEF || sym.st_name == 0 || sym.st_name >= strtab.sh_size) continue;
            const char* name = bytes.data() + strtab.sh_offset + sym.st_name;
            names.insert(std::string(name, strnlen(name, strtab.sh_size - sym.st_name)));
        }
    }
    if (names.empty()) error = path + " has no dynamic symbol table with imports";
    return names;
}

std::string hidapiVersion() {
    using VersionFn = const char* (*)();
    const auto fn = reinterpret_cast<VersionFn>(dlsym(RTLD_DEFAULT, "hid_version_str"));
    return fn ? fn() : "unknown";
}

TEST(HidImport, TheLibraryImportsExactlyTheFunctionsTheFakeDefines) {
    const std::string lib = loadedHidapiLibrary();
    ASSERT_FALSE(lib.empty()) << "hid_enumerate is not in a shared library of this process: the fake expects "
                                 "libhidapi-hidraw.so linked dynamically (pkg-config hidapi-hidraw)";
    std::string error;
    const std::set<std::string> imports = importedSymbols(lib, error);
    ASSERT_FALSE(imports.empty()) << error;
    const std::string where = " (" + lib + ", hidapi " + hidapiVersion() +
                              "): hidapi changed; update tests/hid/FakeHidraw.cpp to what linux/hid.c now calls";
    for (const std::string& f : kinema::test::hid::interposedFunctions())
        EXPECT_EQ(imports.count(f), 1u) << "the library no longer imports " << f << where;
    const std::vector<std::string>& faked = kinema::test::hid::interposedFunctions();
    for (const std::string& f : imports) {
        const bool udev = f.rfind("udev_", 0) == 0;
        const bool bypass = std::find(kBypasses.begin(), kBypasses.end(), f) != kBypasses.end();
        if ((udev || bypass) && std::find(faked.begin(), faked.end(), f) == faked.end())
            ADD_FAILURE() << "the library now imports " << f << ", which the fake does not define" << where;
    }
}

// The library's calls bind to the executable's definitions only if the executable exports them and comes
// first in the lookup order.
TEST(HidImport, TheFakesDefinitionsAreTheOnesTheLinkerFinds) {
    Dl_info self{};
    ASSERT_NE(dladdr(reinterpret_cast<void*>(&kinema::test::hid::interposedFunctions), &self), 0);
    for (const std::string& f : kinema::test::hid::interposedFunctions()) {
        void* sym = dlsym(RTLD_DEFAULT, f.c_str());
        Dl_info info{};
        ASSERT_TRUE(sym && dladdr(sym, &info) != 0) << f << " is not found at all";
        EXPECT_EQ(info.dli_fbase, self.dli_fbase)
            << f << " resolves to " << (info.dli_fname ? info.dli_fname : "?") << ", not to this test executable";
    }
}

TEST(HidImport, OtherPathsAndDescriptorsReachTheCLibrary) {
    const int fd = ::open("/proc/self/exe", O_RDONLY | O_CLOEXEC);
    ASSERT_GE(fd, 0) << "open() of an ordinary path must reach the C library";
    char magic[SELFMAG] = {};
    EXPECT_EQ(::read(fd, magic, sizeof magic), static_cast<ssize_t>(sizeof magic));
    EXPECT_EQ(std::memcmp(magic, ELFMAG, SELFMAG), 0);
    ::close(fd);
    int pipeFds[2];
    ASSERT_EQ(::pipe(pipeFds), 0);
    ASSERT_EQ(::write(pipeFds[1], "abc", 3), 3);
    int queued = 0;
    EXPECT_EQ(::ioctl(pipeFds[0], FIONREAD, &queued), 0) << "ioctl() of another descriptor reaches the kernel";
    EXPECT_EQ(queued, 3);
    ::close(pipeFds[0]);
    ::close(pipeFds[1]);
    EXPECT_EQ(::open("/dev/hidraw-not-plugged", O_RDWR), -1) << "no real hidraw node is reachable from here";
    EXPECT_EQ(errno, ENOENT);
}

// What hidapi 0.13.1 does not ask (it reads the descriptor from sysfs) but a newer one or a tool may: the
// fake node answers the descriptor and info ioctls as the kernel's hidraw does, and an unplug as it does.
TEST(FakeHidrawNode, AnswersTheDescriptorAndInfoIoctlsAndSeesAnUnplug) {
    using kinema::test::hid::FakeHidraw;
    FakeHidraw::reset();
    kinema::test::hid::FakeHidrawNode node;
    node.vendorId = 0x1209;
    node.productId = 0x5EED;
    node.reportDescriptor = {0x06, 0x00, 0xFF, 0x09, 0x01, 0xA1, 0x01, 0xC0};
    const std::string path = FakeHidraw::plug(node);
    const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
    ASSERT_GE(fd, 0) << path;
    int size = 0;
    ASSERT_EQ(::ioctl(fd, HIDIOCGRDESCSIZE, &size), 0);
    EXPECT_EQ(size, static_cast<int>(node.reportDescriptor.size()));
    hidraw_report_descriptor desc{};
    desc.size = static_cast<__u32>(size);
    ASSERT_EQ(::ioctl(fd, HIDIOCGRDESC, &desc), 0);
    EXPECT_TRUE(std::equal(node.reportDescriptor.begin(), node.reportDescriptor.end(), desc.value));
    hidraw_devinfo info{};
    ASSERT_EQ(::ioctl(fd, HIDIOCGRAWINFO, &info), 0);
    EXPECT_EQ(info.bustype, 0x03u);
    EXPECT_EQ(static_cast<std::uint16_t>(info.vendor), 0x1209);
    EXPECT_EQ(static_cast<std::uint16_t>(info.product), 0x5EED);
    unsigned char feature[64] = {0x10};
    EXPECT_EQ(::ioctl(fd, HIDIOCGFEATURE(sizeof feature), feature), -1) << "no handler: every feature stalls";
    EXPECT_EQ(errno, EPIPE);

    FakeHidraw::unplug(path);
    pollfd p{fd, POLLIN, 0};
    ASSERT_EQ(::poll(&p, 1, 0), 1);
    EXPECT_NE(p.revents & POLLHUP, 0) << "the host end hangs up, as /dev/hidrawN does on an unplug";
    EXPECT_EQ(::ioctl(fd, HIDIOCGRDESCSIZE, &size), -1);
    EXPECT_EQ(errno, ENODEV);
    ::close(fd);
    EXPECT_EQ(::open(path.c_str(), O_RDWR), -1);
    EXPECT_EQ(errno, ENOENT);
}

}  // namespace
