// libFuzzer target for the BVH reader (built by tools/fuzz.sh, not by CMake's test glob).
// Oracle: the reader either returns a document or throws a kinema::Error; nothing else (no crash,
// hang, sanitizer report). A document it returns must survive write -> read unchanged.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/Error.h"
#include "io/Bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    kinema::io::BvhDocument doc;
    try {
        doc = kinema::io::readBvhText(text, "fuzz.bvh");
    } catch (const kinema::Error&) {
        return 0;
    }
    try {
        kinema::io::BvhReadOptions options;
        options.hierarchyOnly = true;
        const kinema::io::BvhDocument quick = kinema::io::readBvhText(text, "fuzz.bvh", options);
        if (quick.motion.frameCount() != doc.motion.frameCount() || quick.skeleton != doc.skeleton)
            std::abort();
    } catch (const kinema::Error&) {
        std::abort();  // the full read succeeded, so the quick one must too
    }
    const std::string written = kinema::io::writeBvhText(doc.skeleton, doc.motion);
    try {
        const kinema::io::BvhDocument again = kinema::io::readBvhText(written, "rewritten.bvh");
        if (again.skeleton != doc.skeleton || again.motion != doc.motion) std::abort();
    } catch (const kinema::Error&) {
        std::abort();  // what the writer writes, the reader must read
    }
    return 0;
}
