// Joint roles from the skeleton's shape (one frame's world positions) when the names say nothing.

#include <gtest/gtest.h>

#include <map>

#include "core/ForwardKinematics.h"
#include "core/JointRoles.h"
#include "core/Motion.h"

using namespace kinema::core;

namespace {

// A body described by world positions of one frame (y up, facing +z, so its right is -x); joint names are
// meaningless unless given. Children of a joint with several children sit at its position (as CMU's
// "LHipJoint" does), so a skeleton can also be built with every bone along +X at rest.
struct Body {
    struct Point {
        std::string name;
        int parent = -1;
        glm::dvec3 world{0.0};
        bool endSite = false;
    };
    std::vector<Point> points;
    std::map<std::string, int> roles;  ///< role key name -> point index

    int add(int parent, glm::dvec3 world, const std::string& role = {}) {
        points.push_back({"j" + std::to_string(points.size()), parent, world, false});
        const int i = static_cast<int>(points.size()) - 1;
        if (!role.empty()) roles[role] = i;
        return i;
    }
    void end(int parent, glm::dvec3 world) {
        points.push_back({points[static_cast<std::size_t>(parent)].name + "/End", parent, world, true});
    }
    glm::dvec3 at(int i) const { return points[static_cast<std::size_t>(i)].world; }
};

enum class Pose { Standing, Walking, ArmsUp };

struct HumanOptions {
    Pose pose = Pose::Standing;
    bool rightFirst = false;  ///< list the right limbs before the left ones
    bool mirrored = false;    ///< swap the geometry: the chains built as "left" lie on the right
    bool twists = false;      ///< roll joints inside the chains and twist leaves beside them
};

// A standing human (height 176): pelvis, two legs with toes, spine, two arms with two fingers, neck and head.
Body human(const HumanOptions& o = {}) {
    Body b;
    const int pelvis = b.add(-1, {0, 100, 0}, "pelvis");
    const int spine = b.add(pelvis, {0, 100, 0});
    const int chest = b.add(b.add(spine, {0, 116, -1}), {0, 132, 0}, "thorax");
    const std::array<double, 2> order =
        o.rightFirst ? std::array<double, 2>{-1, 1} : std::array<double, 2>{1, -1};
    for (double built : order) {
        const double x = o.mirrored ? -built : built;  // +x is the body's left
        const std::string side = x > 0 ? "left_" : "right_";
        const bool forward = o.pose == Pose::Walking && x > 0;  // the left leg steps forward
        // Leg: a pelvis-side joint at the pelvis (not the hip), hip, knee, ankle, toe.
        const int hip = b.add(b.add(pelvis, {0, 100, 0}), {9 * x, 95, 0}, side + "hip");
        int upper = hip;
        if (o.twists) upper = b.add(hip, forward ? glm::dvec3(9 * x, 75, 7) : glm::dvec3(9 * x, 74, 1));
        const glm::dvec3 kneeAt = forward ? glm::dvec3(9 * x, 57, 15) : glm::dvec3(9 * x, 53, 2);
        const int knee = b.add(upper, kneeAt, side + "knee");
        if (o.twists) b.end(b.add(knee, kneeAt + glm::dvec3(0, -12, 0)), kneeAt + glm::dvec3(0, -14, 0));
        const glm::dvec3 ankleAt = forward ? glm::dvec3(9 * x, 16, 17) : glm::dvec3(9 * x, 10, 0);
        const int ankle = b.add(knee, ankleAt, side + "ankle");
        const int toe = b.add(ankle, ankleAt + glm::dvec3(0, -8, 12), side + "toe");
        b.end(toe, ankleAt + glm::dvec3(0, -9, 18));
        // Arm: clavicle at the chest, shoulder, elbow, wrist, two fingers.
        const bool up = o.pose == Pose::ArmsUp;
        const int clavicle = b.add(chest, {0, 132, 0}, side + "clavicle");
        const int shoulder = b.add(clavicle, {17 * x, 144, -1}, side + "shoulder");
        const glm::dvec3 elbowAt = up ? glm::dvec3(20 * x, 172, 0) : glm::dvec3(19 * x, 115, -3);
        const glm::dvec3 wristAt = up ? glm::dvec3(22 * x, 196, 1) : glm::dvec3(20 * x, 90, 0);
        const glm::dvec3 down = up ? glm::dvec3(0, 1, 0) : glm::dvec3(0, -1, 0);
        upper = shoulder;
        if (o.twists) upper = b.add(shoulder, 0.5 * (b.at(shoulder) + elbowAt));
        const int elbow = b.add(upper, elbowAt, side + "elbow");
        if (o.twists) b.end(b.add(elbow, 0.7 * elbowAt + 0.3 * wristAt), 0.6 * elbowAt + 0.4 * wristAt);
        const int wrist = b.add(elbow, wristAt, side + "wrist");
        const int finger = b.add(b.add(wrist, wristAt), wristAt + 8.0 * down + glm::dvec3(0, 0, 2));
        b.end(finger, wristAt + 14.0 * down + glm::dvec3(0, 0, 3));
        const int thumb = b.add(b.add(wrist, wristAt), wristAt + 5.0 * down + glm::dvec3(-2 * x, 0, 4));
        b.end(thumb, wristAt + 9.0 * down + glm::dvec3(-3 * x, 0, 5));
    }
    const int neck = b.add(b.add(chest, {0, 132, 0}), {0, 150, 0});
    const int head = b.add(neck, {0, 158, 1}, "head");
    b.end(head, {0, 176, 1});
    return b;
}

// A dog: hind legs and a tail at the pelvis, front legs and the neck at the shoulders, trunk along z.
Body quadruped() {
    Body b;
    const int pelvis = b.add(-1, {0, 60, -40});
    int withers = b.add(b.add(b.add(pelvis, {0, 60, -40}), {0, 62, -10}), {0, 62, 20});
    withers = b.add(withers, {0, 62, 40});
    for (double x : {1.0, -1.0})
        for (const auto& [node, z] : {std::pair{pelvis, -40.0}, std::pair{withers, 40.0}}) {
            const int hip = b.add(b.add(node, b.at(node)), {10 * x, 58, z});
            const int ankle = b.add(b.add(hip, {10 * x, 35, z + 4}), {10 * x, 12, z - 2});
            b.end(b.add(ankle, {10 * x, 2, z + 4}), {10 * x, 0, z + 9});
        }
    b.end(b.add(b.add(b.add(withers, b.at(withers)), {0, 75, 55}), {0, 85, 65}), {0, 85, 80});
    b.end(b.add(b.add(pelvis, b.at(pelvis)), {0, 50, -70}), {0, 40, -80});
    return b;
}

Joint joint(const Body::Point& p, glm::dvec3 offset, bool root) {
    Joint j;
    j.name = p.name;
    j.parent = p.parent;
    j.offset = offset;
    j.isEndSite = p.endSite;
    if (root) j.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
    if (!p.endSite)
        for (Channel c : {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation})
            j.channels.push_back(c);
    return j;
}

// The body as a skeleton whose rest pose is the described frame.
Skeleton restStanding(const Body& b) {
    std::vector<Joint> js;
    for (const Body::Point& p : b.points)
        js.push_back(joint(p, p.parent < 0 ? p.world : p.world - b.at(p.parent), p.parent < 0));
    return Skeleton(std::move(js));
}

// The body as a skeleton with every bone along +X at rest (zero channels), and the frame row that poses it.
Skeleton restAlongX(const Body& b, std::vector<double>& row) {
    std::vector<Joint> js;
    for (const Body::Point& p : b.points)
        js.push_back(
            joint(p, {p.parent < 0 ? 0.0 : glm::length(p.world - b.at(p.parent)), 0, 0}, p.parent < 0));
    Skeleton s(std::move(js));
    row.assign(static_cast<std::size_t>(s.channelCount()), 0.0);
    std::vector<glm::dmat3> world(b.points.size(), glm::dmat3(1.0));
    for (int j = 0; j < s.jointCount(); ++j) {
        const Joint& jt = s.joint(j);
        if (jt.isEndSite) continue;
        const glm::dmat3 parent =
            jt.parent < 0 ? glm::dmat3(1.0) : world[static_cast<std::size_t>(jt.parent)];
        world[static_cast<std::size_t>(j)] = parent;
        if (const auto kids = s.children(j); kids.size() == 1) {
            // Turn +X onto the direction of the only child (several children sit at the joint itself).
            if (const glm::dvec3 to = b.at(kids[0]) - b.at(j); glm::length(to) > 0.0) {
                const glm::dvec3 d = glm::normalize(to);
                const glm::dvec3 axis = glm::cross(glm::dvec3(1, 0, 0), d);
                const double angle = std::atan2(glm::length(axis), d.x);
                const glm::dvec3 unit =
                    glm::length(axis) > 1e-12 ? glm::normalize(axis) : glm::dvec3(0, 1, 0);
                world[static_cast<std::size_t>(j)] = glm::dmat3(glm::angleAxis(angle, unit));
            }
        }
        const glm::dvec3 deg =
            matrixToEuler(RotationOrder::ZXY, glm::transpose(parent) * world[static_cast<std::size_t>(j)]);
        for (int k = 0; k < 3; ++k)
            row[static_cast<std::size_t>(jt.rotationColumn[static_cast<std::size_t>(k)])] = deg[k];
        if (jt.parent < 0)
            for (int k = 0; k < 3; ++k)
                row[static_cast<std::size_t>(jt.positionColumn[static_cast<std::size_t>(k)])] = b.at(j)[k];
    }
    return s;
}

std::vector<glm::dvec3> pose(const Skeleton& s, const double* row) {
    std::vector<glm::dvec3> p(static_cast<std::size_t>(s.jointCount()));
    std::vector<glm::dquat> r(p.size());
    computeWorldPose(s, row, p.data(), r.data());
    return p;
}

void expectBodyRoles(const Body& b, const JointRoleSearch& r) {
    for (const auto& [key, joint] : b.roles) EXPECT_EQ(r.roles.joint(*roleKeyFromName(key)), joint) << key;
    for (const RoleKey& k : allRoleKeys())
        if (!b.roles.count(roleKeyName(k))) ADD_FAILURE() << "the test body lacks " << roleKeyName(k);
}

bool mentions(const JointRoleSearch& r, const std::string& text) {
    for (const std::string& m : r.messages)
        if (m.find(text) != std::string::npos) return true;
    return false;
}

}  // namespace

TEST(JointRolesShape, MeaninglessNamesStandingFrame) {
    const Body b = human();
    const Skeleton s = restStanding(b);
    const JointRoleSearch r = searchJointRoles(s, pose(s, nullptr).data());
    expectBodyRoles(b, r);
    EXPECT_TRUE(r.fromShape);
    EXPECT_TRUE(r.standingHuman);
    EXPECT_TRUE(mentions(r, "roles found from the skeleton's shape")) << r.messages.size();
}

TEST(JointRolesShape, TheFrameCountsNotTheRestPose) {
    // Every bone lies along +X at rest, as an exporter with other rest orientations may write it; the
    // motion's frame walks. The rest pose is no standing human; the frame is.
    const Body b = human({Pose::Walking});
    std::vector<double> row;
    const Skeleton s = restAlongX(b, row);
    const std::vector<glm::dvec3> frame = pose(s, row.data());
    for (int j = 0; j < s.jointCount(); ++j)
        ASSERT_LT(glm::length(frame[static_cast<std::size_t>(j)] - b.at(j)), 1e-9) << "joint " << j;
    const JointRoleSearch rest = searchJointRoles(s, pose(s, nullptr).data());
    EXPECT_FALSE(rest.standingHuman);
    EXPECT_LT(rest.roles.joint(Role::Hip, Side::Left), 0);
    EXPECT_TRUE(mentions(rest, "the skeleton does not look like a standing human"));
    const JointRoleSearch walking = searchJointRoles(s, frame.data());
    expectBodyRoles(b, walking);
    EXPECT_TRUE(walking.fromShape);
}

TEST(JointRolesShape, RightIsForwardCrossUpWhateverTheOrder) {
    // Right-first and left-first listings, and the same chains mirrored: the right roles go to the chains on
    // the body's right (-x here) every time.
    for (bool rightFirst : {false, true})
        for (bool mirrored : {false, true}) {
            const Body b = human({Pose::Standing, rightFirst, mirrored});
            const Skeleton s = restStanding(b);
            const std::vector<glm::dvec3> frame = pose(s, nullptr);
            const JointRoleSearch r = searchJointRoles(s, frame.data());
            expectBodyRoles(b, r);
            for (Role role : {Role::Hip, Role::Knee, Role::Ankle, Role::Shoulder, Role::Elbow, Role::Wrist})
                EXPECT_LT(frame[static_cast<std::size_t>(r.roles.joint(role, Side::Right))].x, 0.0)
                    << toString(role) << " rightFirst " << rightFirst << " mirrored " << mirrored;
        }
}

TEST(JointRolesShape, ArmsOverheadAndTwistJoints) {
    const Body up = human({Pose::ArmsUp});
    const Skeleton s = restStanding(up);
    expectBodyRoles(up, searchJointRoles(s, pose(s, nullptr).data()));
    // Roll joints halfway down the thigh and the upper arm, twist leaves beside the shank and the forearm.
    const Body twisted = human({Pose::Standing, false, false, true});
    const Skeleton t = restStanding(twisted);
    expectBodyRoles(twisted, searchJointRoles(t, pose(t, nullptr).data()));
}

TEST(JointRolesShape, AQuadrupedIsNotAStandingHuman) {
    const Body b = quadruped();
    const Skeleton s = restStanding(b);
    const JointRoleSearch r = searchJointRoles(s, pose(s, nullptr).data());
    EXPECT_FALSE(r.standingHuman);
    EXPECT_FALSE(r.fromShape);
    EXPECT_TRUE(mentions(r, "the skeleton does not look like a standing human: 4 limbs point the same way"));
    for (const RoleKey& k : allRoleKeys()) EXPECT_LT(r.roles.joint(k), 0) << roleKeyName(k);
}

TEST(JointRolesShape, AChainIsNotAStandingHuman) {
    Body b;
    int j = b.add(-1, {0, 0, 0});
    for (int i = 1; i < 6; ++i) j = b.add(j, {0, 20.0 * i, 0});
    const Skeleton s = restStanding(b);
    const JointRoleSearch r = searchJointRoles(s, pose(s, nullptr).data());
    EXPECT_FALSE(r.standingHuman);
    EXPECT_TRUE(mentions(r, "the skeleton does not look like a standing human"));
}

TEST(JointRolesShape, NamesInOtherScriptsGoToTheShape) {
    Body b = human();
    const std::vector<std::string> chinese = {"骨盆",   "脊柱",   "腰",   "胸",    "左髋",
                                              "左大腿", "左小腿", "左脚", "左脚趾"};
    for (std::size_t i = 0; i < b.points.size(); ++i)
        if (!b.points[i].endSite)
            b.points[i].name = i < chinese.size() ? chinese[i] : "关节" + std::to_string(i);
    const Skeleton s = restStanding(b);
    EXPECT_EQ(s.joint(5).name, "左大腿");
    const JointRoleSearch r = searchJointRoles(s, pose(s, nullptr).data());
    expectBodyRoles(b, r);
    EXPECT_TRUE(r.fromShape);
}

TEST(JointRolesShape, NamesWinAndOnlyMissingLimbsComeFromTheShape) {
    Body b = human();
    // Name the legs (MotionBuilder style); the arms keep meaningless names.
    const std::map<std::string, std::string> names = {
        {"pelvis", "Hips"},           {"left_hip", "LeftUpLeg"},   {"left_knee", "LeftLeg"},
        {"left_ankle", "LeftFoot"},   {"right_hip", "RightUpLeg"}, {"right_knee", "RightLeg"},
        {"right_ankle", "RightFoot"}, {"left_toe", "LeftToeBase"}, {"right_toe", "RightToeBase"}};
    for (const auto& [role, name] : names) b.points[static_cast<std::size_t>(b.roles[role])].name = name;
    const Skeleton s = restStanding(b);
    const JointRoleSearch r = searchJointRoles(s, pose(s, nullptr).data());
    expectBodyRoles(b, r);
    EXPECT_TRUE(r.fromShape);
    EXPECT_TRUE(mentions(r, "for the arms"));
    // Fully named: the shape is not consulted and nothing is said.
    for (const auto& [role, name] : std::map<std::string, std::string>{{"left_shoulder", "LeftArm"},
                                                                       {"left_elbow", "LeftForeArm"},
                                                                       {"left_wrist", "LeftHand"},
                                                                       {"right_shoulder", "RightArm"},
                                                                       {"right_elbow", "RightForeArm"},
                                                                       {"right_wrist", "RightHand"}})
        b.points[static_cast<std::size_t>(b.roles[role])].name = name;
    const Skeleton named = restStanding(b);
    const JointRoleSearch n = searchJointRoles(named, pose(named, nullptr).data());
    EXPECT_FALSE(n.fromShape);
    EXPECT_TRUE(n.messages.empty());
    EXPECT_EQ(n.roles.joint(Role::Shoulder, Side::Left), b.roles["left_shoulder"]);
}

TEST(JointRolesShape, WithoutAFrameOnlyNamesAreUsed) {
    const Skeleton s = restStanding(human());
    const JointRoleSearch r = searchJointRoles(s, nullptr);
    EXPECT_FALSE(r.fromShape);
    EXPECT_LT(r.roles.joint(Role::Hip, Side::Left), 0);
    EXPECT_TRUE(mentions(r, "no frame was given"));
    const JointRoleSearch empty = searchJointRoles(Skeleton(), nullptr);
    EXPECT_LT(empty.roles.joint(Role::Pelvis), 0);
}

TEST(JointRolesShape, PartialNamesAreKeptAndTheirSidesWin) {
    // Only the hips are named, and named the other way round from the geometry (a mirrored capture): the
    // names keep their joints and their sides, the shape completes both legs and the arms on the same sides.
    Body b = human();
    b.points[static_cast<std::size_t>(b.roles["left_hip"])].name = "RightUpLeg";
    b.points[static_cast<std::size_t>(b.roles["right_hip"])].name = "LeftUpLeg";
    const Skeleton s = restStanding(b);
    const JointRoleSearch r = searchJointRoles(s, pose(s, nullptr).data());
    EXPECT_TRUE(r.fromShape);
    for (const std::string role : {"hip", "knee", "ankle", "toe", "clavicle", "shoulder", "elbow", "wrist"}) {
        EXPECT_EQ(r.roles.joint(*roleKeyFromName("right_" + role)), b.roles["left_" + role]) << role;
        EXPECT_EQ(r.roles.joint(*roleKeyFromName("left_" + role)), b.roles["right_" + role]) << role;
    }
}
