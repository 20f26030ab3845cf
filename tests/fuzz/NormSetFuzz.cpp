// libFuzzer target for the norm-set reader (built by tools/fuzz.sh; its seeds also run as a CTest test in
// the normal build, tests/fuzz/FuzzSeedMain.cpp). Oracle: the reader either returns a norm set or throws a
// kinema::Error; nothing else. A set it returns is written and read back to the same text.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/Error.h"
#include "io/NormSetFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    kinema::core::NormSet norms;
    try {
        norms = kinema::io::parseNormSetJson(text, "fuzz.json");
    } catch (const kinema::Error&) {
        return 0;
    }
    try {
        const std::string written = kinema::io::normSetToJson(norms);
        const std::string again = kinema::io::normSetToJson(kinema::io::parseNormSetJson(written, "fuzz.json"));
        if (again != written) std::abort();
    } catch (const kinema::Error&) {
        std::abort();
    }
    return 0;
}
