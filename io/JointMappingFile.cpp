#include "io/JointMappingFile.h"

#include <nlohmann/json.hpp>

#include "core/Error.h"
#include "core/Translate.h"
#include "io/AtomicFile.h"
#include "io/JsonText.h"

namespace kinema::io {

namespace {

// The content of the file; its errors get their positions in applyJointMappingJson().
void applyMapping(const std::string& text, const std::string& path, const core::Skeleton& skeleton,
                  core::JointRoleMap& roles) {
    const nlohmann::json j = parseJsonText(text, path);
    const auto it = j.is_object() ? j.find("roles") : j.end();
    if (it == j.end() || !it->is_object())
        failJsonField(
            path, "roles",
            core::translate("kinema::io::JointMappingFile", "missing field (an object role -> joint name)"));
    for (const auto& [roleName, value] : it->items()) {
        const auto key = core::roleKeyFromName(roleName);
        if (!key)
            failJsonField(path, "roles." + roleName,
                          core::translate("kinema::io::JointMappingFile",
                                          "unknown role (e.g. pelvis, thorax, left_hip, right_knee)"));
        if (value.is_null()) {
            roles.set(*key, -1);
            continue;
        }
        if (!value.is_string())
            failJsonField(path, "roles." + roleName,
                          core::translate("kinema::io::JointMappingFile", "expected a joint name or null"));
        const int joint = skeleton.find(value.get<std::string>());
        if (joint < 0)
            failJsonField(path, "roles." + roleName,
                          core::format(core::translate("kinema::io::JointMappingFile",
                                                       "the skeleton has no joint '%1'"),
                                       {value.get<std::string>()}));
        roles.set(*key, joint);
    }
}

}  // namespace

void applyJointMappingJson(const std::string& text, const std::string& path, const core::Skeleton& skeleton,
                           core::JointRoleMap& roles) {
    // Applied to a copy, so that a file with an error leaves `roles` as it was.
    core::JointRoleMap mapped = roles;
    readJsonContent(text, path, [&] { applyMapping(text, path, skeleton, mapped); });
    roles = mapped;
}

void applyJointMappingFile(const std::filesystem::path& path, const core::Skeleton& skeleton,
                           core::JointRoleMap& roles) {
    applyJointMappingJson(readWholeFile(path), path.string(), skeleton, roles);
}

std::string jointMappingToJson(const core::Skeleton& skeleton, const core::JointRoleMap& roles) {
    nlohmann::ordered_json r = nlohmann::ordered_json::object();
    for (const core::RoleKey& k : core::allRoleKeys()) {
        const int j = roles.joint(k);
        r[core::roleKeyName(k)] =
            j >= 0 ? nlohmann::ordered_json(skeleton.joint(j).name) : nlohmann::ordered_json(nullptr);
    }
    nlohmann::ordered_json out;
    out["roles"] = r;
    return out.dump(2) + "\n";
}

}  // namespace kinema::io
