#include "core/JointRoles.h"

#include <algorithm>
#include <cctype>

namespace kinema::core {
namespace {

constexpr std::array<std::string_view, kRoleCount> kRoleNames = {
    "pelvis", "thorax", "head", "hip", "knee", "ankle", "toe", "clavicle", "shoulder", "elbow", "wrist"};

std::string lower(std::string_view s) {
    std::string out;
    for (char c : s) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::string alnumLower(std::string_view s) {
    std::string out;
    for (char c : s)
        if (std::isalnum(static_cast<unsigned char>(c)))
            out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool isSeparator(char c) {
    return c == '_' || c == ' ' || c == '.' || c == '-';
}
bool isUpper(char c) {
    return std::isupper(static_cast<unsigned char>(c)) != 0;
}

struct SidedName {
    std::optional<Side> side;
    std::string base;  ///< lower-case letters and digits without the side token
};

// Splits "mixamorig:LeftUpLeg", "UpperLeg_L", "Bip01 L Thigh", "LThigh", "thigh_l", "HipLeft" into side +
// base.
SidedName splitSide(std::string_view name) {
    if (auto colon = name.rfind(':'); colon != std::string_view::npos) name.remove_prefix(colon + 1);
    std::string low = lower(name);
    for (std::string_view prefix : {"bip001", "bip01"})
        if (low.rfind(prefix, 0) == 0 && low.size() > prefix.size() && isSeparator(low[prefix.size()])) {
            name.remove_prefix(prefix.size() + 1);
            low = lower(name);
            break;
        }
    SidedName out;
    auto take = [&](Side s, std::string_view rest) {
        out.side = s;
        out.base = alnumLower(rest);
        return out;
    };
    if (low.rfind("left", 0) == 0) return take(Side::Left, name.substr(4));
    if (low.rfind("right", 0) == 0) return take(Side::Right, name.substr(5));
    const std::size_t n = name.size();
    if (n > 2) {
        const char first = low[0];
        if ((first == 'l' || first == 'r') &&
            (isSeparator(name[1]) || ((name[0] == 'L' || name[0] == 'R') && isUpper(name[1]))))
            return take(first == 'l' ? Side::Left : Side::Right, name.substr(isSeparator(name[1]) ? 2 : 1));
        const char last = low[n - 1];
        if ((last == 'l' || last == 'r') && isSeparator(name[n - 2]))
            return take(last == 'l' ? Side::Left : Side::Right, name.substr(0, n - 2));
    }
    if (n > 4 && low.compare(n - 4, 4, "left") == 0) return take(Side::Left, name.substr(0, n - 4));
    if (n > 5 && low.compare(n - 5, 5, "right") == 0) return take(Side::Right, name.substr(0, n - 5));
    out.base = alnumLower(name);
    return out;
}

bool oneOf(const std::string& s, std::initializer_list<std::string_view> options) {
    return std::any_of(options.begin(), options.end(), [&s](std::string_view o) { return s == o; });
}

// The sided role a base name denotes. "shoulder" is decided later (clavicle or humerus).
std::optional<Role> sidedRoleOf(const std::string& base) {
    if (oneOf(base, {"upleg", "upperleg", "thigh", "hip", "femur", "uleg", "hipjoint"}))
        return base == "hipjoint" ? std::nullopt : std::optional<Role>(Role::Hip);
    if (oneOf(base, {"leg", "knee", "lowerleg", "calf", "shin", "tibia", "shank", "lleg"})) return Role::Knee;
    if (oneOf(base, {"foot", "ankle"})) return Role::Ankle;
    if (oneOf(base, {"toe", "toes", "toebase", "toe0", "ball", "toesend"})) return Role::Toe;
    if (oneOf(base, {"collar", "clavicle", "collarbone"})) return Role::Clavicle;
    if (oneOf(base, {"arm", "upperarm", "uparm", "uarm", "humerus"})) return Role::Shoulder;
    if (oneOf(base, {"forearm", "lowerarm", "elbow", "farm", "radius", "ulna"})) return Role::Elbow;
    if (oneOf(base, {"hand", "wrist"})) return Role::Wrist;
    return std::nullopt;
}

int thoraxRank(const std::string& base) {
    static const std::array<std::string_view, 10> kOrder = {
        "thorax", "upperchest", "chest2", "chest", "spine3", "t8", "spine2", "spine03", "spine1", "spine"};
    for (std::size_t i = 0; i < kOrder.size(); ++i)
        if (base == kOrder[i]) return static_cast<int>(i);
    return -1;
}

bool isAncestor(const Skeleton& s, int ancestor, int joint) {
    for (int j = joint; j >= 0; j = s.joint(j).parent)
        if (j == ancestor) return true;
    return false;
}

}  // namespace

std::string_view toString(Side side) {
    return side == Side::Left ? "left" : "right";
}

std::string_view toString(Role role) {
    return kRoleNames[static_cast<std::size_t>(role)];
}

std::string roleKeyName(RoleKey key) {
    if (!isSided(key.role)) return std::string(toString(key.role));
    return std::string(toString(key.side)) + "_" + std::string(toString(key.role));
}

std::optional<RoleKey> roleKeyFromName(std::string_view name) {
    std::string n = lower(name);
    for (char& c : n)
        if (c == '-' || c == ' ') c = '_';
    for (const RoleKey& k : allRoleKeys())
        if (roleKeyName(k) == n) return k;
    return std::nullopt;
}

std::vector<RoleKey> allRoleKeys() {
    std::vector<RoleKey> keys;
    for (int r = 0; r < kRoleCount; ++r) {
        const auto role = static_cast<Role>(r);
        if (!isSided(role))
            keys.push_back({role, Side::Left});
        else
            for (Side s : kBothSides) keys.push_back({role, s});
    }
    return keys;
}

std::vector<RoleKey> JointRoleMap::missing() const {
    std::vector<RoleKey> out;
    for (const RoleKey& k : allRoleKeys())
        if (joint(k) < 0) out.push_back(k);
    return out;
}

JointRoleMap findJointRoles(const Skeleton& s) {
    JointRoleMap map;
    // Sided roles: first joint (depth-first) whose base name matches.
    std::array<std::array<int, 2>, 2> shoulderNamed{{{-1, -1}, {-1, -1}}};  // [side][0]: "shoulder" joint
    for (int j = 0; j < s.jointCount(); ++j) {
        const Joint& joint = s.joint(j);
        if (joint.isEndSite) continue;
        const SidedName sn = splitSide(joint.name);
        if (!sn.side) {
            if (map.joint(Role::Pelvis) < 0 && oneOf(sn.base, {"hips", "pelvis", "hip", "root"}))
                map.set({Role::Pelvis}, j);
            if (map.joint(Role::Head) < 0 && sn.base == "head") map.set({Role::Head}, j);
            continue;
        }
        const auto sideIndex = static_cast<std::size_t>(*sn.side);
        if (sn.base == "shoulder") {
            if (shoulderNamed[sideIndex][0] < 0) shoulderNamed[sideIndex][0] = j;
            continue;
        }
        if (const auto role = sidedRoleOf(sn.base); role && map.joint(*role, *sn.side) < 0)
            map.set({*role, *sn.side}, j);
    }
    // "LeftShoulder" is the clavicle when an upper-arm joint exists (MotionBuilder), else the humerus (CMU).
    for (Side side : kBothSides) {
        const int named = shoulderNamed[static_cast<std::size_t>(side)][0];
        if (named < 0) continue;
        if (map.has(Role::Shoulder, side) && !map.has(Role::Clavicle, side))
            map.set({Role::Clavicle, side}, named);
        else if (!map.has(Role::Shoulder, side))
            map.set({Role::Shoulder, side}, named);
    }
    // Chains must hang together: a knee below its hip, an ankle below its knee, ...
    const std::array<std::pair<Role, Role>, 7> chain = {{{Role::Hip, Role::Knee},
                                                         {Role::Knee, Role::Ankle},
                                                         {Role::Ankle, Role::Toe},
                                                         {Role::Clavicle, Role::Shoulder},
                                                         {Role::Shoulder, Role::Elbow},
                                                         {Role::Elbow, Role::Wrist},
                                                         {Role::Hip, Role::Ankle}}};
    for (Side side : kBothSides)
        for (const auto& [up, down] : chain)
            if (map.has(up, side) && map.has(down, side) &&
                !isAncestor(s, map.joint(up, side), map.joint(down, side)))
                map.set({down, side}, -1);
    // Pelvis fallback: the common ancestor of both hips, or the first root.
    if (map.joint(Role::Pelvis) < 0 && !s.roots().empty()) map.set({Role::Pelvis}, s.roots().front());
    // Thorax: among the ancestors of the shoulders (or the head), the best-named spine joint, else the
    // nearest common ancestor of both shoulders.
    int a = map.joint(Role::Clavicle, Side::Left) >= 0 ? map.joint(Role::Clavicle, Side::Left)
                                                       : map.joint(Role::Shoulder, Side::Left);
    int b = map.joint(Role::Clavicle, Side::Right) >= 0 ? map.joint(Role::Clavicle, Side::Right)
                                                        : map.joint(Role::Shoulder, Side::Right);
    if (a < 0) a = b;
    if (b < 0) b = a;
    if (a < 0) a = b = map.joint(Role::Head);
    if (a >= 0) {
        int common = -1;
        for (int j = s.joint(a).parent; j >= 0; j = s.joint(j).parent)
            if (isAncestor(s, j, b)) {
                common = j;
                break;
            }
        int best = -1, bestRank = 1000;
        for (int j = common; j >= 0; j = s.joint(j).parent) {
            const int rank = thoraxRank(splitSide(s.joint(j).name).base);
            if (rank >= 0 && rank < bestRank) best = j, bestRank = rank;
        }
        if (best < 0) best = common;
        if (best >= 0 && best != map.joint(Role::Pelvis)) map.set({Role::Thorax}, best);
    }
    return map;
}

std::string describeMissingRoles(const std::vector<RoleKey>& keys) {
    if (keys.empty()) return {};
    std::string text = "joint roles not found: ";
    for (std::size_t i = 0; i < keys.size(); ++i) text += (i ? ", " : "") + roleKeyName(keys[i]);
    return text + " (name them in a joint mapping file, see docs/file-formats.md)";
}

}  // namespace kinema::core
