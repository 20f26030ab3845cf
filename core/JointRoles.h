#pragma once
// Joint roles: which joint of a skeleton is the pelvis, the thorax, each hip, knee, ankle, shoulder, ...
// found from the joint names of common exporters (CMU/cgspeed, MotionBuilder, Xsens, Axis Neuron,
// OptiTrack, Rokoko/Mixamo "mixamorig:", Bandai "UpperLeg_L", 3ds Max Biped "Bip01 L Thigh", Unreal).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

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
JointRoleMap findJointRoles(const Skeleton& skeleton);

/// A message naming the roles that are missing, e.g. "joint roles not found: left_knee, left_ankle
/// (name them in a mapping file, see docs/file-formats.md)"; empty when `keys` is empty.
std::string describeMissingRoles(const std::vector<RoleKey>& keys);

}  // namespace kinema::core
