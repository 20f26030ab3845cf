// libFuzzer target for the .cset reader (built by tools/fuzz.sh; its seeds also run as a CTest test in the
// normal build, tests/fuzz/FuzzSeedMain.cpp). Oracle: the reader either returns a curve set or throws a
// kinema::Error; nothing else (no exception of the JSON library, no crash, hang or sanitizer report). A
// set it returns is written and read back to the same text.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/Error.h"
#include "io/CurveSetFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    kinema::core::CurveSet set;
    try {
        set = kinema::io::parseCurveSet(text, "fuzz.cset");
    } catch (const kinema::Error&) {
        return 0;
    }
    try {
        const std::string written = kinema::io::serializeCurveSet(set);
        const std::string again = kinema::io::serializeCurveSet(kinema::io::parseCurveSet(written, "rewritten.cset"));
        if (again != written) std::abort();  // what the writer writes, the reader reads back unchanged
    } catch (const kinema::Error&) {
        std::abort();
    }
    return 0;
}
