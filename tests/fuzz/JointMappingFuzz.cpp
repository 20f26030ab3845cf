// libFuzzer target for the joint-mapping reader (built by tools/fuzz.sh; its seeds also run as a CTest test
// in the normal build, tests/fuzz/FuzzSeedMain.cpp), applied to a small skeleton with the usual joint
// names. Oracle: the reader either applies the mapping or throws a kinema::Error (leaving the roles as they
// were); nothing else. The roles it gives, written as a mapping and read back, are the same.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/Error.h"
#include "io/Bvh.h"
#include "io/JointMappingFile.h"

namespace {

const kinema::core::Skeleton& skeleton() {
    static const kinema::core::Skeleton s =
        kinema::io::readBvhText("HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n"
                                " JOINT LeftUpLeg\n {\n  OFFSET 10 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
                                "  JOINT LeftLeg\n  {\n   OFFSET 0 -40 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n"
                                "   End Site\n   {\n    OFFSET 0 -40 0\n   }\n  }\n }\n}\n"
                                "MOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0 0 0 0 0 0 0\n",
                                "fuzz.bvh")
            .skeleton;
    return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const kinema::core::JointRoleMap found = kinema::core::findJointRoles(skeleton());
    kinema::core::JointRoleMap roles = found;
    try {
        kinema::io::applyJointMappingJson(text, "fuzz.json", skeleton(), roles);
    } catch (const kinema::Error&) {
        if (kinema::io::jointMappingToJson(skeleton(), roles) != kinema::io::jointMappingToJson(skeleton(), found))
            std::abort();  // a file with an error changes nothing
        return 0;
    }
    try {
        const std::string written = kinema::io::jointMappingToJson(skeleton(), roles);
        kinema::core::JointRoleMap again;
        kinema::io::applyJointMappingJson(written, "rewritten.json", skeleton(), again);
        if (kinema::io::jointMappingToJson(skeleton(), again) != written) std::abort();
    } catch (const kinema::Error&) {
        std::abort();
    }
    return 0;
}
