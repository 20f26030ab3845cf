#include "core/JointRoles.h"

#include "core/JointRoleShape.h"
#include "core/Translate.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace kinema::core {
namespace {

constexpr std::array<std::string_view, kRoleCount> kRoleNames = {
    "pelvis", "thorax", "head", "hip", "knee", "ankle", "toe", "clavicle", "shoulder", "elbow", "wrist"};

// ASCII only, without the locale (Qt sets one): names in other scripts pass through untouched.
bool isUpper(char c) {
    return c >= 'A' && c <= 'Z';
}
bool isLower(char c) {
    return c >= 'a' && c <= 'z';
}
bool isDigit(char c) {
    return c >= '0' && c <= '9';
}
bool isSeparator(char c) {
    return c == '_' || c == ' ' || c == '.' || c == '-';
}
char toLower(char c) {
    return isUpper(c) ? static_cast<char>(c - 'A' + 'a') : c;
}

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = toLower(c);
    return out;
}

// Lower-case letters and digits; other ASCII dropped, bytes of other scripts kept (so "左hip" is not "hip").
std::string baseOf(std::string_view s) {
    std::string out;
    for (char c : s)
        if (isUpper(c) || isLower(c) || isDigit(c) || static_cast<unsigned char>(c) >= 0x80)
            out += toLower(c);
    return out;
}

bool startsWith(std::string_view s, std::string_view prefix) {
    return s.substr(0, prefix.size()) == prefix;
}
bool endsWith(std::string_view s, std::string_view suffix) {
    return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}
bool isWordWithNumber(const std::string& s, std::string_view word) {  // "spine", "spine2", "spine03"
    return startsWith(s, word) && std::all_of(s.begin() + static_cast<long>(word.size()), s.end(), isDigit);
}

bool oneOf(const std::string& s, std::initializer_list<std::string_view> options) {
    return std::any_of(options.begin(), options.end(), [&s](std::string_view o) { return s == o; });
}

// What a base name means on a sided joint: a role, "shoulder" (clavicle or humerus, decided later), a known
// joint that plays no role ("buttock", CMU's "hipjoint"), or nothing known.
enum class Word : std::uint8_t { Unknown, Role, Shoulder, NoRole };
struct SidedWord {
    Word word = Word::Unknown;
    Role role = Role::Hip;
};

SidedWord sidedWord(const std::string& b) {
    auto is = [](Role r) { return SidedWord{Word::Role, r}; };
    if (oneOf(b, {"upleg", "upperleg", "thigh", "hip", "femur", "uleg", "thighbend"})) return is(Role::Hip);
    if (oneOf(b, {"leg", "knee", "lowerleg", "calf", "shin", "tibia", "shank", "lleg"}))
        return is(Role::Knee);
    if (oneOf(b, {"foot", "ankle"})) return is(Role::Ankle);
    if (oneOf(b, {"toes", "toebase", "ball", "toesend"}) || isWordWithNumber(b, "toe")) return is(Role::Toe);
    if (oneOf(b, {"collar", "clavicle", "collarbone"})) return is(Role::Clavicle);
    if (oneOf(b, {"arm", "upperarm", "uparm", "uarm", "humerus", "shldr", "shldrbend"}))
        return is(Role::Shoulder);
    if (oneOf(b, {"forearm", "lowerarm", "elbow", "farm", "radius", "ulna", "forearmbend"}))
        return is(Role::Elbow);
    if (oneOf(b, {"hand", "wrist"})) return is(Role::Wrist);
    if (b == "shoulder") return {Word::Shoulder, Role::Shoulder};
    if (oneOf(b, {"hipjoint", "buttock"})) return {Word::NoRole, Role::Hip};
    // MakeHuman numbers the parts of a bone ("upperleg01", "upperleg02"): the first part holds the joint.
    if (b.size() > 3 && endsWith(b, "01") && !isDigit(b[b.size() - 3]))
        return sidedWord(b.substr(0, b.size() - 2));
    return {};
}

// Pelvis names, best first; -1 if not one. Unreal's "root" (on the floor) loses to its "pelvis".
int pelvisRank(const std::string& b) {
    return b == "pelvis" ? 0 : b == "hips" ? 1 : b == "hip" ? 2 : b == "root" ? 3 : -1;
}

// Thorax names by class, best first; -1 if not a spine name. Within a class the joint nearest the shoulders
// wins (MakeHuman counts its spine from the top, Unreal and Axis Neuron from the bottom).
int thoraxClass(const std::string& b) {
    if (b == "thorax") return 0;
    if (oneOf(b, {"upperchest", "chestupper", "chest2"})) return 1;
    if (oneOf(b, {"chest", "chest1"})) return 2;
    if (isWordWithNumber(b, "spine") || (b.size() > 1 && isWordWithNumber(b, "t"))) return 3;
    if (oneOf(b, {"chestlower", "upperback", "abdomenupper", "abdomen", "abdomen2"})) return 4;
    return -1;
}

bool unsidedKnown(const std::string& b) {
    return pelvisRank(b) >= 0 || thoraxClass(b) >= 0 || b == "head" || isWordWithNumber(b, "neck") ||
           oneOf(b, {"lowerneck", "upperneck", "necklower", "neckupper"});
}

struct NameParts {
    std::optional<Side> side;
    std::string base;   ///< lower-case letters and digits without the side token
    bool weak = false;  ///< a reading that only counts when its base is a known word ("lhip")
    int stripped = 0;   ///< leading words dropped ("Bip01 ", "Character1_")
};

bool isKnown(const NameParts& p) {
    return p.side ? sidedWord(p.base).word != Word::Unknown : unsidedKnown(p.base);
}

// Readings of one name, most trusted first: side words and letters at either end ("LeftUpLeg", "HipLeft",
// "L Thigh", "LThigh", "lShldr", "thigh_l", "toe1-1.r"), then glued side letters ("lhip", "ThighL"), then
// no side.
std::vector<NameParts> readings(std::string_view n) {
    std::vector<NameParts> out;
    const std::string low = lower(n);
    const std::size_t len = n.size();
    auto add = [&](bool left, std::string_view rest, bool weak = false) {
        out.push_back({left ? Side::Left : Side::Right, baseOf(rest), weak});
    };
    if (startsWith(low, "left")) add(true, n.substr(4));
    if (startsWith(low, "right")) add(false, n.substr(5));
    if (len > 4 && endsWith(low, "left")) add(true, n.substr(0, len - 4));
    if (len > 5 && endsWith(low, "right")) add(false, n.substr(0, len - 5));
    if (len > 2) {
        const char first = low[0], last = low[len - 1];
        const bool sideFirst = first == 'l' || first == 'r', sideLast = last == 'l' || last == 'r';
        if (sideFirst && (isSeparator(n[1]) || isUpper(n[1])))
            add(first == 'l', n.substr(isSeparator(n[1]) ? 2 : 1));
        if (sideLast && isSeparator(n[len - 2])) add(last == 'l', n.substr(0, len - 2));
        if (sideFirst && isLower(n[1])) add(first == 'l', n.substr(1), true);
        if (sideLast && isUpper(n[len - 1]) && isLower(n[len - 2]))
            add(last == 'l', n.substr(0, len - 1), true);
    }
    out.push_back({std::nullopt, baseOf(n)});
    return out;
}

// The reading of a joint name: the first with a known base, dropping a namespace ("mixamorig:") and up to
// three leading words; else the plain reading of the whole name.
NameParts readName(std::string_view name) {
    if (const auto cut = name.find_last_of(":|"); cut != std::string_view::npos) name.remove_prefix(cut + 1);
    std::optional<NameParts> fallback;
    for (int stripped = 0; stripped < 4 && !name.empty(); ++stripped) {
        for (NameParts& p : readings(name)) {
            p.stripped = stripped;
            if (isKnown(p)) return p;
            if (!fallback && !p.weak) fallback = p;
        }
        const auto sep = name.find_first_of("_ .-");
        if (sep == std::string_view::npos) break;
        name.remove_prefix(sep + 1);
    }
    return fallback ? *fallback : NameParts{};
}

bool isAncestor(const Skeleton& s, int ancestor, int joint) {
    for (int j = joint; j >= 0; j = s.joint(j).parent)
        if (j == ancestor) return true;
    return false;
}

// Nearest joint that is an ancestor of both (or either itself); -1 when they share no root.
int commonAncestor(const Skeleton& s, int a, int b) {
    for (int j = a; j >= 0; j = s.joint(j).parent)
        if (isAncestor(s, j, b)) return j;
    return -1;
}

// A joint chosen for a role: fewest stripped words, then first in depth-first order.
struct Pick {
    int joint = -1;
    int stripped = 0;
    void offer(int j, int st) {
        if (joint < 0 || st < stripped) joint = j, stripped = st;
    }
};

struct NameSearch {
    JointRoleMap map;
    bool pelvisNamed = false;
};

// Thorax: among the ancestors of the clavicles (or shoulders, or the head), the best-named spine joint, else
// the nearest common ancestor of both sides.
void assignThorax(const Skeleton& s, const std::vector<NameParts>& parts, JointRoleMap& map) {
    map.set({Role::Thorax}, -1);
    auto top = [&](Side side) {
        return map.has(Role::Clavicle, side) ? map.joint(Role::Clavicle, side)
                                             : map.joint(Role::Shoulder, side);
    };
    int a = top(Side::Left), b = top(Side::Right);
    if (a < 0) a = b;
    if (b < 0) b = a;
    if (a < 0) a = b = map.joint(Role::Head);
    if (a < 0) return;
    const int common = commonAncestor(s, s.joint(a).parent, b);
    int best = -1, bestClass = 1000;
    for (int j = common; j >= 0; j = s.joint(j).parent) {
        const int c = thoraxClass(parts[static_cast<std::size_t>(j)].base);
        if (c >= 0 && c < bestClass) best = j, bestClass = c;
    }
    if (best < 0) best = common;
    if (best >= 0 && best != map.joint(Role::Pelvis)) map.set({Role::Thorax}, best);
}

// Chains must hang together: a knee below its hip, an ankle below its knee, ...; a role that does not is
// dropped.
void dropBrokenChains(const Skeleton& s, JointRoleMap& map) {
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
}

NameSearch searchNames(const Skeleton& s, const std::vector<NameParts>& parts) {
    NameSearch out;
    JointRoleMap& map = out.map;
    std::array<std::array<Pick, 2>, kRoleCount> sided{};
    std::array<Pick, 2> shoulderNamed{};
    Pick head;
    for (int j = 0; j < s.jointCount(); ++j) {
        if (s.joint(j).isEndSite) continue;
        const NameParts& p = parts[static_cast<std::size_t>(j)];
        if (!p.side) {
            if (p.base == "head") head.offer(j, p.stripped);
            continue;
        }
        const auto side = static_cast<std::size_t>(*p.side);
        const SidedWord w = sidedWord(p.base);
        if (w.word == Word::Shoulder) shoulderNamed[side].offer(j, p.stripped);
        if (w.word == Word::Role) sided[static_cast<std::size_t>(w.role)][side].offer(j, p.stripped);
    }
    for (int r = static_cast<int>(Role::Hip); r < kRoleCount; ++r)
        for (Side side : kBothSides)
            map.set({static_cast<Role>(r), side},
                    sided[static_cast<std::size_t>(r)][static_cast<std::size_t>(side)].joint);
    map.set({Role::Head}, head.joint);
    // "LeftShoulder" is the clavicle when an upper-arm joint exists (MotionBuilder), else the humerus (CMU).
    for (Side side : kBothSides) {
        const int named = shoulderNamed[static_cast<std::size_t>(side)].joint;
        if (named < 0) continue;
        if (map.has(Role::Shoulder, side) && !map.has(Role::Clavicle, side))
            map.set({Role::Clavicle, side}, named);
        else if (!map.has(Role::Shoulder, side))
            map.set({Role::Shoulder, side}, named);
    }
    dropBrokenChains(s, map);
    // Pelvis: a pelvis name, preferring one above both hips; else the hips' common ancestor, else the first
    // root.
    const int leftHip = map.joint(Role::Hip, Side::Left), rightHip = map.joint(Role::Hip, Side::Right);
    auto aboveHips = [&](int j) {
        return (leftHip < 0 || (leftHip != j && isAncestor(s, j, leftHip))) &&
               (rightHip < 0 || (rightHip != j && isAncestor(s, j, rightHip)));
    };
    std::tuple<bool, int, int, int> best{true, 1000, 0, 0};
    for (int j = 0; j < s.jointCount(); ++j) {
        const NameParts& p = parts[static_cast<std::size_t>(j)];
        const int rank = p.side || s.joint(j).isEndSite ? -1 : pelvisRank(p.base);
        if (rank < 0) continue;
        const std::tuple<bool, int, int, int> key{!aboveHips(j), rank, p.stripped, j};
        if (!out.pelvisNamed || key < best) best = key, out.pelvisNamed = true;
    }
    if (out.pelvisNamed)
        map.set({Role::Pelvis}, std::get<3>(best));
    else if (leftHip >= 0 && rightHip >= 0)
        map.set({Role::Pelvis}, commonAncestor(s, s.joint(leftHip).parent, rightHip));
    if (map.joint(Role::Pelvis) < 0 && !s.roots().empty()) map.set({Role::Pelvis}, s.roots().front());
    assignThorax(s, parts, map);
    return out;
}

std::vector<NameParts> readNames(const Skeleton& s) {
    std::vector<NameParts> parts;
    parts.reserve(static_cast<std::size_t>(s.jointCount()));
    for (const Joint& j : s.joints()) parts.push_back(j.isEndSite ? NameParts{} : readName(j.name));
    return parts;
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
    return searchNames(s, readNames(s)).map;
}

JointRoleSearch searchJointRoles(const Skeleton& s, const glm::dvec3* worldPositions) {
    JointRoleSearch out;
    const std::vector<NameParts> parts = readNames(s);
    const NameSearch names = searchNames(s, parts);
    out.roles = names.map;
    auto named = [&](std::initializer_list<Role> roles) {
        for (Side side : kBothSides)
            for (Role r : roles)
                if (!names.map.has(r, side)) return false;
        return true;
    };
    const bool legsNamed = named({Role::Hip, Role::Knee, Role::Ankle});
    const bool armsNamed = named({Role::Shoulder, Role::Elbow, Role::Wrist});
    if (legsNamed && armsNamed) return out;
    // One sentence per case (legs and arms, legs, arms), so that each reads whole in a translation.
    const int limbs = !legsNamed && !armsNamed ? 0 : !legsNamed ? 1 : 2;
    if (!worldPositions || s.jointCount() == 0) {
        out.messages.push_back(
            limbs == 0
                ? core::translate("kinema::core::JointRoles",
                                  "the joint names do not say which joints are the legs and arms, and no "
                                  "frame was given to find them from the skeleton's shape")
            : limbs == 1
                ? core::translate("kinema::core::JointRoles",
                                  "the joint names do not say which joints are the legs, and no frame was "
                                  "given to find them from the skeleton's shape")
                : core::translate("kinema::core::JointRoles",
                                  "the joint names do not say which joints are the arms, and no frame was "
                                  "given to find them from the skeleton's shape"));
        return out;
    }
    ShapeRoles shape = findRolesFromShape(s, worldPositions);
    if (!shape.found) {
        if (!shape.human && !legsNamed && !armsNamed) {
            out.standingHuman = false;
            out.messages.push_back(
                core::format(core::translate("kinema::core::JointRoles",
                                             "the skeleton does not look like a standing human: "
                                             "%1; no joint roles were guessed from its shape"),
                             {shape.reason}));
            if (!names.pelvisNamed) out.roles.set({Role::Pelvis}, -1);
        } else {
            out.messages.push_back(core::format(
                limbs == 0   ? core::translate("kinema::core::JointRoles",
                                               "the legs and arms were not found from the skeleton's shape: %1")
                : limbs == 1 ? core::translate("kinema::core::JointRoles",
                                               "the legs were not found from the skeleton's shape: %1")
                             : core::translate("kinema::core::JointRoles",
                                               "the arms were not found from the skeleton's shape: %1"),
                {shape.reason}));
        }
        return out;
    }
    // Names win over the shape's left and right: flip the shape's sides when named joints say so.
    int agree = 0, disagree = 0;
    for (const RoleKey& k : allRoleKeys()) {
        const int j = names.map.joint(k);
        if (!isSided(k.role) || j < 0) continue;
        for (Side side : kBothSides) {
            const auto i = static_cast<std::size_t>(side);
            if ((shape.legStart[i] >= 0 && isAncestor(s, shape.legStart[i], j)) ||
                (shape.armStart[i] >= 0 && isAncestor(s, shape.armStart[i], j)))
                ++(side == k.side ? agree : disagree);
        }
    }
    if (disagree > agree) std::swap(shape.legs[0], shape.legs[1]), std::swap(shape.arms[0], shape.arms[1]);
    // Complete the limbs the names left unfinished, never giving one joint two roles.
    std::vector<bool> used(static_cast<std::size_t>(s.jointCount()), false);
    for (const RoleKey& k : allRoleKeys())
        if (out.roles.joint(k) >= 0) used[static_cast<std::size_t>(out.roles.joint(k))] = true;
    for (Side side : kBothSides)
        for (std::size_t r = 0; r < 4; ++r)
            for (const auto& [named, first, joints] : {std::tuple{legsNamed, Role::Hip, shape.legs},
                                                       std::tuple{armsNamed, Role::Clavicle, shape.arms}}) {
                const RoleKey key{static_cast<Role>(static_cast<int>(first) + static_cast<int>(r)), side};
                const int j = joints[static_cast<std::size_t>(side)][r];
                if (named || out.roles.has(key.role, side) || j < 0 || used[static_cast<std::size_t>(j)])
                    continue;
                out.roles.set(key, j);
                used[static_cast<std::size_t>(j)] = true;
            }
    dropBrokenChains(s, out.roles);
    // The pelvis is where the legs branch off, unless a pelvis name above the hips says otherwise ("root" on
    // the floor does not).
    const int namedPelvis = names.map.joint(Role::Pelvis);
    const bool keepPelvis =
        names.pelvisNamed &&
        (legsNamed || (pelvisRank(parts[static_cast<std::size_t>(namedPelvis)].base) < 3 &&
                       isAncestor(s, namedPelvis, out.roles.joint(Role::Hip, Side::Left)) &&
                       isAncestor(s, namedPelvis, out.roles.joint(Role::Hip, Side::Right))));
    if (!keepPelvis) out.roles.set({Role::Pelvis}, shape.pelvis);
    if (!out.roles.has(Role::Head)) out.roles.set({Role::Head}, shape.head);
    assignThorax(s, parts, out.roles);
    out.fromShape = true;
    out.messages.push_back(
        limbs == 0 ? core::translate(
                         "kinema::core::JointRoles",
                         "roles found from the skeleton's shape for the legs and arms (their joint names "
                         "were not recognised): check them, or name them in a joint mapping file (see "
                         "docs/file-formats.md)")
        : limbs == 1
            ? core::translate("kinema::core::JointRoles",
                              "roles found from the skeleton's shape for the legs (their joint names were "
                              "not recognised): check them, or name them in a joint mapping file (see "
                              "docs/file-formats.md)")
            : core::translate("kinema::core::JointRoles",
                              "roles found from the skeleton's shape for the arms (their joint names were "
                              "not recognised): check them, or name them in a joint mapping file (see "
                              "docs/file-formats.md)"));
    return out;
}

std::string describeMissingRoles(const std::vector<RoleKey>& keys) {
    if (keys.empty()) return {};
    std::string names;
    for (std::size_t i = 0; i < keys.size(); ++i) names += (i ? ", " : "") + roleKeyName(keys[i]);
    return core::format(core::translate("kinema::core::JointRoles",
                                        "joint roles not found: %1 (name them in a joint mapping file, see "
                                        "docs/file-formats.md)"),
                        {names});
}

}  // namespace kinema::core
