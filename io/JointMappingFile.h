#pragma once
// Joint mapping JSON files (docs/file-formats.md, "Joint mapping JSON"): which joint plays which role,
// overriding or completing core::findJointRoles.

#include <filesystem>
#include <string>

#include "core/JointRoles.h"
#include "core/Skeleton.h"

namespace kinema::io {

/// Applies a mapping `{"roles": {"left_hip": "LeftUpLeg", "pelvis": "Hips", "left_toe": null}}` to `roles`
/// (null removes a role). `path` names the file in messages. Throws ParseError naming the role for bad
/// JSON, an unknown role or a joint name the skeleton does not have.
void applyJointMappingJson(const std::string& text, const std::string& path, const core::Skeleton& skeleton,
                           core::JointRoleMap& roles);
/// Reads a mapping file and applies it. Throws IoError when unreadable, else as applyJointMappingJson.
void applyJointMappingFile(const std::filesystem::path& path, const core::Skeleton& skeleton,
                           core::JointRoleMap& roles);
/// The JSON text of a role map (every found role), e.g. to start a mapping file from.
std::string jointMappingToJson(const core::Skeleton& skeleton, const core::JointRoleMap& roles);

}  // namespace kinema::io
