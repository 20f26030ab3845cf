#pragma once
// Joint roles: which joint of a skeleton is the pelvis, the thorax, each hip, knee, ankle, shoulder, ...
// found from the joint names of common exporters (Biovision/CMU BVH and ASF, MotionBuilder/HumanIK,
// Mixamo "mixamorig:", Xsens, Axis Neuron, Rokoko, Unity, Unreal, DAZ/Poser, MakeHuman, OptiTrack,
// Bandai "UpperLeg_L", 3ds Max Biped "Bip01 L Thigh"), and from the skeleton's shape when names fail.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/Skeleton.h"

namespace kinema::core {

/// Body side.
enum class Side : std::uint8_t { Left = 0, Right = 1 };
inline constexpr std::array<Side, 2> kBothSides = {Side::Left, Side::Right};
/// "left" / "right".
std::string_view toString(Side side);

/// A role a joint can play. A sided role's joint is the one AT that anatomical joint: its rotation moves the
/// distal segment (Hip = the joint at the hip centre whose child is the knee, "LeftUpLeg"/"LeftHip").
enum class Role : std::uint8_t {
    Pelvis,
    Thorax,
    Head,
    Hip,
    Knee,
    Ankle,
    Toe,
    Clavicle,
    Shoulder,
    Elbow,
    Wrist,
};
inline constexpr int kRoleCount = 11;
/// True for roles that exist on each side (Hip .. Wrist).
inline bool isSided(Role role) {
    return role >= Role::Hip;
}
/// "pelvis", "thorax", "head", "hip", ... (without side).
std::string_view toString(Role role);

/// A role with its side ("left_knee"); the side is ignored for unsided roles.
struct RoleKey {
    Role role = Role::Pelvis;
    Side side = Side::Left;
};
/// "pelvis", "left_knee", "right_shoulder", ...
std::string roleKeyName(RoleKey key);
/// Parses roleKeyName's output (lower case, '_' or '-' or ' ' between side and role); nullopt if unknown.
std::optional<RoleKey> roleKeyFromName(std::string_view name);
/// Every role key: the 3 unsided roles then left and right of each sided role.
std::vector<RoleKey> allRoleKeys();

/// Joint indices per role; -1 where not found.
class JointRoleMap {
public:
    JointRoleMap() { m_joints.fill(-1); }
    /// Joint index of the role, or -1.
    int joint(RoleKey key) const { return m_joints[slot(key)]; }
    int joint(Role role, Side side = Side::Left) const { return joint(RoleKey{role, side}); }
    bool has(Role role, Side side = Side::Left) const { return joint(role, side) >= 0; }
    void set(RoleKey key, int jointIndex) { m_joints[slot(key)] = jointIndex; }
    /// Role keys without a joint, in allRoleKeys() order.
    std::vector<RoleKey> missing() const;

private:
    static std::size_t slot(RoleKey key) {
        return isSided(key.role)
                   ? 3 + 2 * (static_cast<std::size_t>(key.role) - 3) + static_cast<std::size_t>(key.side)
                   : static_cast<std::size_t>(key.role);
    }
    std::array<int, 3 + 2 * 8> m_joints{};
};

/// Finds roles from joint names (End Sites are never given a role). Never throws; unknown roles stay -1.
/// Side tokens: "Left"/"Right" or "L"/"R"/"l"/"r" at either end ("LeftUpLeg", "thigh_l", "lShldr", "lhip"
/// when the rest is a known word); leading words that hide a name ("Bip01 ", "Character1_") are dropped.
JointRoleMap findJointRoles(const Skeleton& skeleton);

/// Roles from names, completed from the skeleton's shape when names fail.
struct JointRoleSearch {
    JointRoleMap roles;
    bool fromShape = false;             ///< some roles were found from the shape, not the names
    bool standingHuman = true;          ///< false when the skeleton does not look like a standing human
    std::vector<std::string> messages;  ///< plain sentences for the user, e.g. "roles found from the ..."
};

/// Roles from names (findJointRoles); when the names do not give both legs (hip, knee, ankle) or both arms
/// (shoulder, elbow, wrist), the missing roles are found from the tree and one frame's geometry: two legs of
/// one length leaving the pelvis downward (away from the upper trunk), two arms of one length and a head at
/// the upper trunk, joints along each limb by bone proportions, right = forward (where the feet point) x up.
/// Named roles and their sides win over the shape. `worldPositions`: one frame's world joint positions
/// (skeleton.jointCount() entries, file units; any frame of the motion, not the zero-channel rest pose,
/// which need not stand; null = names only). Never throws.
JointRoleSearch searchJointRoles(const Skeleton& skeleton, const glm::dvec3* worldPositions);

/// A message naming the roles that are missing, e.g. "joint roles not found: left_knee, left_ankle
/// (name them in a mapping file, see docs/file-formats.md)"; empty when `keys` is empty.
std::string describeMissingRoles(const std::vector<RoleKey>& keys);

}  // namespace kinema::core
