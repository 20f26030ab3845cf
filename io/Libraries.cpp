#include "io/Libraries.h"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <OpenImageIO/imageio.h>

// fast_float has no version macro: io/CMakeLists.txt passes the one its CMake package gave.
#ifndef KINEMA_FAST_FLOAT_VERSION
#define KINEMA_FAST_FLOAT_VERSION "unknown"
#endif

namespace kinema::io {
namespace {

std::string dotted(int major, int minor, int patch) {
    return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

}  // namespace

std::vector<LibraryVersion> ioLibraryVersions() {
    // OpenImageIO reports the running library as major * 10000 + minor * 100 + patch.
    constexpr int kMajor = 10000, kMinor = 100;
    const int oiio = OIIO::openimageio_version();
    return {
        {"GLM", dotted(GLM_VERSION_MAJOR, GLM_VERSION_MINOR, GLM_VERSION_PATCH), "vectors and rotations"},
        {"nlohmann_json", dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH),
         "norm sets, curve sets and the other JSON files"},
        {"fast_float", KINEMA_FAST_FLOAT_VERSION, "numbers in BVH files"},
        {"OpenImageIO", dotted(oiio / kMajor, oiio % kMajor / kMinor, oiio % kMinor), "PNG, JPEG, TIFF and GIF images"},
    };
}

}  // namespace kinema::io
