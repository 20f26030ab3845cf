#include "core/JointRoleShape.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/Translate.h"

namespace kinema::core {
namespace {

struct PathPoint {
    glm::dvec3 position{0.0};
    int joint = -1;    ///< the first real joint at this point (-1: only the branch joint or End Sites)
    double arc = 0.0;  ///< distance along the path from the branch joint
};

struct Limb {
    int start = -1;                 ///< first joint of the limb, a child of the branch joint
    std::vector<PathPoint> points;  ///< the branch joint, then the limb's longest path to a leaf
    glm::dvec3 direction{0.0};      ///< unit vector from the branch joint to the path's end
};

double deviationDeg(const glm::dvec3& a, const glm::dvec3& b) {
    const double la = glm::length(a), lb = glm::length(b);
    if (la <= 0.0 || lb <= 0.0) return 0.0;
    return glm::degrees(std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0)));
}

// True when point i lies on the line through its neighbours: a twist joint (a straight knee is rarely exact).
bool straight(const std::vector<PathPoint>& pts, std::size_t i) {
    return i > 0 && i + 1 < pts.size() &&
           deviationDeg(pts[i].position - pts[i - 1].position, pts[i + 1].position - pts[i].position) < 0.5;
}

// The first joint after `from` at which the rest of the limb is at most `ratio` times the bone before it
// (a foot is shorter than a shank, a hand than a forearm; a roll joint halfway down a bone is not).
std::size_t distalJoint(const std::vector<PathPoint>& pts, std::size_t from, double ratio) {
    for (std::size_t i = from + 1; i < pts.size(); ++i)
        if (pts[i].joint >= 0 && pts.back().arc - pts[i].arc <= ratio * (pts[i].arc - pts[from].arc))
            return i;
    return 0;
}

class ShapeSearch {
public:
    ShapeSearch(const Skeleton& s, const glm::dvec3* p) : m_s(s), m_p(p) {}

    ShapeRoles run() {
        ShapeRoles out;
        const int n = m_s.jointCount();
        glm::dvec3 lo(1e300), hi(-1e300);
        for (int j = 0; j < n; ++j) {
            if (!std::isfinite(m_p[j].x) || !std::isfinite(m_p[j].y) || !std::isfinite(m_p[j].z))
                return fail(out, false,
                            core::translate("kinema::core::JointRoleShape",
                                            "its joint positions are not finite numbers"));
            lo = glm::min(lo, m_p[j]), hi = glm::max(hi, m_p[j]);
        }
        m_size = n > 0 ? std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}) : 0.0;
        if (m_size <= 0.0)
            return fail(out, false,
                        core::translate("kinema::core::JointRoleShape", "all its joints are at one point"));
        measure();
        // Limbs: long unbranched chains hanging off a branching joint; legs and arms come in pairs.
        std::vector<std::vector<Limb>> limbs(static_cast<std::size_t>(n));
        std::vector<int> nodes;
        for (int j = 0; j < n; ++j) {
            if (m_simple[idx(j)]) continue;
            for (int c : m_kids[idx(j)])
                if (isMajor(c) && m_simple[idx(c)]) limbs[idx(j)].push_back(limb(j, c));
            if (limbs[idx(j)].size() >= 2) nodes.push_back(j);
        }
        if (nodes.empty())
            return fail(out, false,
                        core::translate("kinema::core::JointRoleShape",
                                        "it has no pair of limbs branching off a trunk"));
        if (nodes.size() < 2)
            return fail(out, false,
                        core::translate("kinema::core::JointRoleShape",
                                        "it has only one pair of limbs (no arms, or no legs)"));
        // The pelvis has two legs of one length going down, away from the upper trunk (one may be lifted);
        // the upper trunk has two arms of one length (its longest pair, in any direction) and the head going
        // up.
        double bestScore = -1e300;
        int pelvis = -1, upper = -1;
        std::array<Limb, 2> legs, arms;
        for (int a : nodes)
            for (int b : nodes) {
                const double trunk = glm::length(m_p[b] - m_p[a]);
                if (a == b || trunk < 0.1 * m_size) continue;
                const glm::dvec3 up = (m_p[b] - m_p[a]) / trunk;
                const auto down = bestPair(limbs[idx(a)], [&up](const Limb& x, const Limb& y) {
                    const double dx = glm::dot(x.direction, up), dy = glm::dot(y.direction, up);
                    return std::max(dx, dy) > 0.3 || dx + dy > -0.6 ? -1e300 : -(dx + dy);
                });
                const auto top = bestPair(limbs[idx(b)], [](const Limb& x, const Limb& y) {
                    return x.points.back().arc + y.points.back().arc;
                });
                if (!down || !top) continue;
                if (headJoint(b, up, {top->first.start, top->second.start}) < 0) continue;
                const double score = down->score + trunk / m_size;
                if (score > bestScore)
                    bestScore = score, pelvis = a, upper = b, legs = {down->first, down->second},
                    arms = {top->first, top->second};
            }
        if (pelvis < 0) return fail(out, false, notHumanReason(limbs, nodes));
        const glm::dvec3 up = glm::normalize(m_p[upper] - m_p[pelvis]);
        std::array<std::array<int, 4>, 2> legRoles{}, armRoles{};
        for (std::size_t i = 0; i < 2; ++i)
            if (!legJoints(legs[i], legs[1 - i], legRoles[i]) ||
                !armJoints(arms[i], arms[1 - i], armRoles[i]))
                return fail(
                    out, false,
                    core::translate("kinema::core::JointRoleShape",
                                    "its limbs do not split into hip, knee and ankle, or shoulder, elbow "
                                    "and wrist"));
        // Forward from where the feet point (else from the knees), right = forward x up.
        auto flat = [&](const glm::dvec3& v) { return v - glm::dot(v, up) * up; };
        glm::dvec3 forward(0.0);
        for (std::size_t i = 0; i < 2; ++i)
            forward += flat(legs[i].points.back().position - pos(legRoles[i][2]));
        if (glm::length(forward) < 0.02 * m_size)
            for (std::size_t i = 0; i < 2; ++i)
                forward += flat(pos(legRoles[i][1]) - 0.5 * (pos(legRoles[i][0]) + pos(legRoles[i][2])));
        if (glm::length(forward) < 0.02 * m_size)
            return fail(
                out, true,
                core::translate("kinema::core::JointRoleShape",
                                "left and right cannot be told apart (the feet do not point forward)"));
        const glm::dvec3 right = glm::normalize(glm::cross(forward, up));
        // The limb lying toward +right is the right one: the legs by hip, knee and ankle together (a twisted
        // pelvis in a capture can swap the hips alone), the arms by their shoulders (hands may cross).
        auto firstIsRight = [&](const std::array<std::array<int, 4>, 2>& roles, std::size_t from,
                                std::size_t to) {
            double d = 0.0;
            for (std::size_t k = from; k < 4 && (k < to || std::abs(d) < 0.01 * m_size); ++k)
                if (roles[0][k] >= 0 && roles[1][k] >= 0)
                    d += glm::dot(pos(roles[0][k]) - pos(roles[1][k]), right);
            return d > 0.0;
        };
        const std::size_t legFlip = firstIsRight(legRoles, 0, 3) ? 1 : 0;
        const std::size_t armFlip = firstIsRight(armRoles, 1, 2) ? 1 : 0;
        for (std::size_t i = 0; i < 2; ++i) {
            out.legs[i ^ legFlip] = legRoles[i], out.legStart[i ^ legFlip] = legs[i].start;
            out.arms[i ^ armFlip] = armRoles[i], out.armStart[i ^ armFlip] = arms[i].start;
        }
        out.pelvis = pelvis;
        out.head = headJoint(upper, up, {arms[0].start, arms[1].start});
        out.found = true;
        return out;
    }

private:
    std::size_t idx(int j) const { return static_cast<std::size_t>(j); }
    glm::dvec3 pos(int j) const { return m_p[j]; }
    bool isMajor(int c) const { return m_length[idx(c)] + m_reach[idx(c)] >= 0.2 * m_size; }

    struct LimbPair {
        Limb first, second;
        double score = 0.0;
    };

    // The pair of limbs of one length (within 15%) that `score` rates highest; `score` refuses with -1e300.
    template <class Score>
    static std::optional<LimbPair> bestPair(const std::vector<Limb>& limbs, Score score) {
        std::optional<LimbPair> best;
        for (std::size_t i = 0; i < limbs.size(); ++i)
            for (std::size_t j = i + 1; j < limbs.size(); ++j) {
                const double li = limbs[i].points.back().arc, lj = limbs[j].points.back().arc;
                const double value =
                    std::min(li, lj) < 0.85 * std::max(li, lj) ? -1e300 : score(limbs[i], limbs[j]);
                if (value > -1e300 && (!best || value > best->score))
                    best = LimbPair{limbs[i], limbs[j], value};
            }
        return best;
    }

    static ShapeRoles& fail(ShapeRoles& out, bool human, std::string reason) {
        out.human = human;
        out.reason = std::move(reason);
        return out;
    }

    // Children, bone lengths, the longest path to a leaf, and which subtrees are unbranched (no joint in them
    // has two long branches: twist bones, fingers and toes are short).
    void measure() {
        const auto n = idx(m_s.jointCount());
        m_kids.assign(n, {});
        m_length.assign(n, 0.0);
        m_reach.assign(n, 0.0);
        m_simple.assign(n, true);
        for (int j = 0; j < m_s.jointCount(); ++j)
            if (const int parent = m_s.joint(j).parent; parent >= 0) {
                m_kids[idx(parent)].push_back(j);
                m_length[idx(j)] = glm::length(m_p[j] - m_p[parent]);
            }
        for (int j = m_s.jointCount() - 1; j >= 0; --j) {
            int major = 0;
            for (int c : m_kids[idx(j)]) {
                m_reach[idx(j)] = std::max(m_reach[idx(j)], m_length[idx(c)] + m_reach[idx(c)]);
                major += isMajor(c) ? 1 : 0;
                if (!m_simple[idx(c)]) m_simple[idx(j)] = false;
            }
            if (major >= 2) m_simple[idx(j)] = false;
        }
    }

    // The branch joint, then the longest path through `start`; joints at one place merge into one point.
    Limb limb(int branch, int start) const {
        Limb l;
        l.start = start;
        l.points.push_back({m_p[branch], -1, 0.0});
        for (int j = start; j >= 0;) {
            PathPoint& last = l.points.back();
            const double step = glm::length(m_p[j] - last.position);
            const int real = m_s.joint(j).isEndSite ? -1 : j;
            if (step >= 0.01 * m_size)
                l.points.push_back({m_p[j], real, last.arc + step});
            else if (last.joint < 0)
                last.joint = real;
            int next = -1;
            for (int c : m_kids[idx(j)])
                if (next < 0 || m_length[idx(c)] + m_reach[idx(c)] > m_length[idx(next)] + m_reach[idx(next)])
                    next = c;
            j = next;
        }
        const glm::dvec3 d = l.points.back().position - m_p[branch];
        if (glm::length(d) > 0.0) l.direction = glm::normalize(d);
        return l;
    }

    // Hip and knee by bone proportions, which hold in any pose: thigh ~ shank (a roll joint halfway down the
    // thigh, or the pelvis-to-hip bone, breaks that), and the hips lie apart; the ankle is where the foot
    // begins, the toe after it.
    bool legJoints(const Limb& l, const Limb& other, std::array<int, 4>& roles) const {
        const auto& pts = l.points;
        double best = 1e300;
        roles.fill(-1);
        for (std::size_t h = 0; h < pts.size(); ++h)
            for (std::size_t k = h + 1; k < pts.size(); ++k) {
                const std::size_t a = distalJoint(pts, k, 0.8);
                if (pts[h].joint < 0 || pts[k].joint < 0 || a == 0) continue;
                const double span =
                    (pts[a].arc - pts[h].arc) / pts.back().arc;  // the leg is most of the limb
                const double cost =
                    std::abs(std::log((pts[k].arc - pts[h].arc) / (pts[a].arc - pts[k].arc))) +
                    3.0 * std::max(0.0, 0.5 - span) + 10.0 * std::max(0.0, 0.06 - apart(l, other, h)) +
                    0.3 * (straight(pts, h) + straight(pts, k));
                if (cost >= best) continue;
                best = cost, roles = {pts[h].joint, pts[k].joint, pts[a].joint, -1};
                for (std::size_t t = a + 1; t < pts.size() && roles[3] < 0; ++t) roles[3] = pts[t].joint;
            }
        return roles[0] >= 0;
    }

    // Distance between the i-th points of two limbs, in units of the frame's size (1 when one is shorter).
    double apart(const Limb& a, const Limb& b, std::size_t i) const {
        return i < b.points.size() ? glm::length(a.points[i].position - b.points[i].position) / m_size : 1.0;
    }

    // Shoulder and elbow by proportions (upper arm ~ 1.2 forearm) and by the shoulders lying apart (the
    // clavicles start near each other); the wrist is where the hand begins, the clavicle the joint before
    // the shoulder.
    bool armJoints(const Limb& l, const Limb& other, std::array<int, 4>& roles) const {
        const auto& pts = l.points;
        double best = 1e300;
        roles.fill(-1);
        for (std::size_t sh = 0; sh < pts.size(); ++sh) {
            for (std::size_t e = sh + 1; e < pts.size(); ++e) {
                const std::size_t w = distalJoint(pts, e, 0.9);
                if (pts[sh].joint < 0 || pts[e].joint < 0 || w == 0) continue;
                const double ratio = (pts[e].arc - pts[sh].arc) / (pts[w].arc - pts[e].arc);
                const double span = (pts[w].arc - pts[sh].arc) / pts.back().arc;  // not a finger
                const double cost = std::abs(std::log(ratio) - 0.18) + 3.0 * std::max(0.0, 0.45 - span) +
                                    10.0 * std::max(0.0, 0.16 - apart(l, other, sh)) +
                                    0.3 * (straight(pts, sh) + straight(pts, e));
                if (cost < best)
                    best = cost,
                    roles = {sh > 0 ? pts[sh - 1].joint : -1, pts[sh].joint, pts[e].joint, pts[w].joint};
            }
        }
        return roles[1] >= 0;
    }

    // The head: up the longest upward branch of the upper trunk that is not an arm, the last joint with the
    // head's top still ahead of it (or a short bone below it: not a joint at the crown). -1 if nothing goes
    // up.
    int headJoint(int upper, const glm::dvec3& up, const std::array<int, 2>& armStarts) const {
        std::optional<Limb> best;
        for (int c : m_kids[idx(upper)]) {
            if (c == armStarts[0] || c == armStarts[1]) continue;
            Limb l = limb(upper, c);
            if (glm::dot(l.direction, up) > 0.2 && (!best || l.points.back().arc > best->points.back().arc))
                best = std::move(l);
        }
        if (!best) return -1;
        const auto& pts = best->points;
        int head = -1;
        for (std::size_t i = 1; i < pts.size(); ++i)
            if (pts[i].joint >= 0 && (pts.back().arc - pts[i].arc >= 0.03 * m_size ||  // the top is ahead
                                      pts[i].arc - pts[i - 1].arc < 0.08 * m_size))    // or not a crown joint
                head = pts[i].joint;
        return head;
    }

    // Why no pelvis with two legs down and an upper trunk with two arms was found. `nodes` are the joints
    // with two limbs or more: for four legs, the limbs of both ends point the same way, across the trunk.
    std::string notHumanReason(const std::vector<std::vector<Limb>>& limbs,
                               const std::vector<int>& nodes) const {
        std::vector<glm::dvec3> dirs;
        for (int j : nodes)
            for (const Limb& l : limbs[idx(j)]) dirs.push_back(l.direction);
        std::size_t same = 0;
        glm::dvec3 common(0.0);
        for (const glm::dvec3& a : dirs) {
            glm::dvec3 sum(0.0);
            for (const glm::dvec3& b : dirs) sum += glm::dot(a, b) > 0.8 ? b : glm::dvec3(0.0);
            const auto count = static_cast<std::size_t>(std::count_if(
                dirs.begin(), dirs.end(), [&a](const glm::dvec3& b) { return glm::dot(a, b) > 0.8; }));
            if (count > same) same = count, common = sum;
        }
        const glm::dvec3 trunk = m_p[nodes.back()] - m_p[nodes.front()];
        const double along = glm::length(trunk) > 0.0 && glm::length(common) > 0.0
                                 ? std::abs(glm::dot(glm::normalize(common), glm::normalize(trunk)))
                                 : 0.0;
        if (same >= 4 && along < 0.5)
            return core::format(
                core::translate("kinema::core::JointRoleShape",
                                "%1 limbs point the same way, across its trunk (an animal on four "
                                "legs?)"),
                {std::to_string(same)});
        if (same >= 4)
            return core::format(
                core::translate("kinema::core::JointRoleShape",
                                "%1 limbs point the same way, along its trunk (a rest pose that "
                                "does not stand?)"),
                {std::to_string(same)});
        return core::translate(
            "kinema::core::JointRoleShape",
            "no two legs leave one end of its trunk downward, with two arms and a head at the "
            "other end");
    }

    const Skeleton& m_s;
    const glm::dvec3* m_p;
    double m_size = 0.0;  ///< largest extent of the frame, file units
    std::vector<std::vector<int>> m_kids;
    std::vector<double> m_length, m_reach;
    std::vector<bool> m_simple;
};

}  // namespace

ShapeRoles findRolesFromShape(const Skeleton& skeleton, const glm::dvec3* worldPositions) {
    return ShapeSearch(skeleton, worldPositions).run();
}

}  // namespace kinema::core
