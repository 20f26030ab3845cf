// Clinical angles on synthetic skeletons posed with known anatomical motions, and the inverse mapping.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/ClinicalAngles.h"
#include "core/Error.h"
#include "core/ForwardKinematics.h"

using namespace kinema::core;

namespace {

// BVH-style body: Y up, facing +Z, the character's left at +X. Body axes: forward +Z, up +Y, right -X.
const glm::dmat3 kBody(glm::dvec3(0, 0, 1), glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0));

Joint makeJoint(const std::string& name, int parent, glm::dvec3 offset, RotationOrder order,
                bool root = false) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    if (root) j.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
    for (Axis a : axesOf(order)) j.channels.push_back(static_cast<Channel>(3 + static_cast<int>(a)));
    return j;
}

// T-pose (armAngleDeg 0) or A-pose (arms armAngleDeg below horizontal) with every joint in `order`.
Skeleton makeBody(RotationOrder order, double armAngleDeg, bool legs = true) {
    std::vector<Joint> js;
    js.push_back(makeJoint("Hips", -1, {0, 100, 0}, order, true));
    if (legs)
        for (int s = 0; s < 2; ++s) {
            const double x = s == 0 ? 10 : -10;
            const std::string side = s == 0 ? "Left" : "Right";
            const int hip = static_cast<int>(js.size());
            js.push_back(makeJoint(side + "UpLeg", 0, {x, -5, 0}, order));
            js.push_back(makeJoint(side + "Leg", hip, {0, -45, 0}, order));
            js.push_back(makeJoint(side + "Foot", hip + 1, {0, -45, 0}, order));
            js.push_back(makeJoint(side + "ToeBase", hip + 2, {0, -5, 12}, order));
            Joint end;
            end.name = side + "ToeBase/End";
            end.parent = hip + 3;
            end.offset = {0, 0, 5};
            end.isEndSite = true;
            js.push_back(end);
        }
    const int spine = static_cast<int>(js.size());
    js.push_back(makeJoint("Spine", 0, {0, 10, 0}, order));
    js.push_back(makeJoint("Spine2", spine, {0, 30, 0}, order));
    const double c = std::cos(glm::radians(armAngleDeg)), sn = std::sin(glm::radians(armAngleDeg));
    for (int s = 0; s < 2; ++s) {
        const double x = s == 0 ? 1 : -1;
        const std::string side = s == 0 ? "Left" : "Right";
        const int cl = static_cast<int>(js.size());
        js.push_back(makeJoint(side + "Shoulder", spine + 1, {x * 5, 10, 0}, order));
        js.push_back(makeJoint(side + "Arm", cl, {x * 12, 0, 0}, order));
        js.push_back(makeJoint(side + "ForeArm", cl + 1, {x * 28 * c, -28 * sn, 0}, order));
        js.push_back(makeJoint(side + "Hand", cl + 2, {x * 25 * c, -25 * sn, 0}, order));
    }
    return Skeleton(std::move(js));
}

glm::dmat3 relative(ClinicalJoint joint, Side side, glm::dvec3 clinical) {
    glm::dvec3 cardan;
    for (int k = 0; k < 3; ++k) cardan[k] = clinicalSign(joint, side, k) * clinical[k];
    return eulerToMatrix(RotationOrder::ZXY, cardan);
}

// Minimal rotation from up to `dir` (the test's own construction of the upper-arm frame).
glm::dmat3 swingFromUp(glm::dvec3 dir) {
    const glm::dvec3 up(0, 1, 0);
    dir = glm::normalize(dir);
    const glm::dvec3 axis = glm::cross(up, dir);
    const double angle = std::acos(glm::clamp(glm::dot(up, dir), -1.0, 1.0));
    if (glm::length(axis) < 1e-12) return glm::dmat3(1.0);
    return glm::mat3_cast(glm::angleAxis(angle, glm::normalize(axis)));
}

struct Poser {
    const Skeleton& s;
    std::vector<double> row;
    explicit Poser(const Skeleton& sk) : s(sk), row(static_cast<std::size_t>(sk.channelCount()), 0.0) {}
    glm::dmat3 world(int j) const {
        glm::dmat3 m(1.0);
        for (int k = j; k >= 0; k = s.joint(k).parent)
            m = glm::mat3_cast(localRotation(s.joint(k), row.data())) * m;
        return m;
    }
    void setWorld(int j, const glm::dmat3& w) {
        const Joint& joint = s.joint(j);
        const glm::dmat3 parent = joint.parent >= 0 ? world(joint.parent) : glm::dmat3(1.0);
        const glm::dvec3 e = matrixToEuler(*joint.rotationOrder, glm::transpose(parent) * w);
        for (int k = 0; k < 3; ++k)
            row[static_cast<std::size_t>(joint.rotationColumn[static_cast<std::size_t>(k)])] = e[k];
    }
};

// Poses (joint, side) so that its anatomical rotation is `clinical`, from the convention as documented:
// distal anatomical frame = proximal anatomical frame * Rzxy(signs * clinical); rest anatomical frames are
// the body frame (legs, thorax) or the body frame swung onto the arm (upper arm, forearm).
void pose(Poser& p, ClinicalJoint joint, Side side, glm::dvec3 clinical, double armAngleDeg) {
    const std::string sideName = side == Side::Left ? "Left" : "Right";
    const double x = side == Side::Left ? 1 : -1;
    const glm::dmat3 arm =
        swingFromUp({-x * std::cos(glm::radians(armAngleDeg)), std::sin(glm::radians(armAngleDeg)), 0}) *
        kBody;
    std::string prox, dist;
    glm::dmat3 proxRest = kBody, distRest = kBody;
    switch (joint) {
        case ClinicalJoint::Hip:
            prox = "Hips", dist = sideName + "UpLeg";
            break;
        case ClinicalJoint::Knee:
            prox = sideName + "UpLeg", dist = sideName + "Leg";
            break;
        case ClinicalJoint::Ankle:
            prox = sideName + "Leg", dist = sideName + "Foot";
            break;
        case ClinicalJoint::Shoulder:
            prox = "Spine2", dist = sideName + "Arm", distRest = arm;
            break;
        case ClinicalJoint::Elbow:
            prox = sideName + "Arm", dist = sideName + "ForeArm", proxRest = distRest = arm;
            break;
    }
    const glm::dmat3 proxAnat = p.world(p.s.find(prox)) * proxRest;
    p.setWorld(p.s.find(dist), proxAnat * relative(joint, side, clinical) * glm::transpose(distRest));
}

std::array<double, kAngleColumnCount> anglesOf(const Skeleton& s, const SegmentCalibration& cal,
                                               const double* row) {
    std::vector<glm::dvec3> pos(static_cast<std::size_t>(s.jointCount()));
    std::vector<glm::dquat> rot(pos.size());
    computeWorldPose(s, row, pos.data(), rot.data());
    std::array<double, kAngleColumnCount> out{};
    computeClinicalAngles(cal, rot.data(), nullptr, out.data());
    return out;
}

}  // namespace

TEST(ClinicalAngles, NamesAreStable) {
    EXPECT_EQ(columnName({ClinicalJoint::Knee, Side::Left, 0}), "knee_left_flexion");
    EXPECT_EQ(columnName({ClinicalJoint::Hip, Side::Right, 1}), "hip_right_abduction");
    EXPECT_EQ(columnName({ClinicalJoint::Shoulder, Side::Left, 2}), "shoulder_left_internal_rotation");
    EXPECT_EQ(columnName({ClinicalJoint::Ankle, Side::Right, 0}), "ankle_right_dorsiflexion");
    EXPECT_EQ(columnName({ClinicalJoint::Ankle, Side::Right, 1}), "ankle_right_inversion");
    EXPECT_EQ(columnName({ClinicalJoint::Elbow, Side::Left, 2}), "elbow_left_pronation");
    for (int c = 0; c < kAngleColumnCount; ++c) EXPECT_EQ(dofOfColumn(c).column(), c);
}

TEST(ClinicalAngles, RestPoseReadsZeroExceptShoulderElevation) {
    for (double armAngle : {0.0, 45.0}) {
        const Skeleton s = makeBody(RotationOrder::ZXY, armAngle);
        const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
        const std::vector<double> row(static_cast<std::size_t>(s.channelCount()), 0.0);
        const auto a = anglesOf(s, cal, row.data());
        for (int c = 0; c < kAngleColumnCount; ++c) {
            const DofId d = dofOfColumn(c);
            const double expected =
                (d.joint == ClinicalJoint::Shoulder && d.slot == 1) ? 90.0 - armAngle : 0.0;
            EXPECT_NEAR(a[static_cast<std::size_t>(c)], expected, 1e-9)
                << columnName(d) << " arm " << armAngle;
        }
    }
}

TEST(ClinicalAngles, KnownMotionsComeBackForEveryOrderAndRestPose) {
    struct Case {
        ClinicalJoint joint;
        glm::dvec3 clinical;
    };
    const std::vector<Case> cases = {
        {ClinicalJoint::Knee, {30, 0, 0}},       {ClinicalJoint::Hip, {0, 20, 0}},
        {ClinicalJoint::Hip, {0, 0, 15}},        {ClinicalJoint::Hip, {30, 20, 15}},
        {ClinicalJoint::Hip, {-15, -10, -25}},   {ClinicalJoint::Knee, {60, 5, -10}},
        {ClinicalJoint::Ankle, {15, 0, 0}},      {ClinicalJoint::Ankle, {-30, 12, 8}},
        {ClinicalJoint::Shoulder, {0, 0, 0}},    {ClinicalJoint::Shoulder, {40, 0, 0}},
        {ClinicalJoint::Shoulder, {30, 45, 20}}, {ClinicalJoint::Shoulder, {-30, 10, -40}},
        {ClinicalJoint::Elbow, {90, 0, 0}},      {ClinicalJoint::Elbow, {45, 0, 60}},
        {ClinicalJoint::Elbow, {120, 3, -70}},
    };
    for (RotationOrder order : kAllRotationOrders)
        for (double armAngle : {0.0, 45.0}) {
            const Skeleton s = makeBody(order, armAngle);
            const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
            for (Side side : kBothSides)
                for (const Case& c : cases) {
                    Poser p(s);
                    // Move the parents too, so the chain is exercised.
                    pose(p, ClinicalJoint::Hip, side, {10, 5, 3}, armAngle);
                    pose(p, ClinicalJoint::Shoulder, side, {20, 30, 10}, armAngle);
                    pose(p, c.joint, side, c.clinical, armAngle);
                    const auto a = anglesOf(s, cal, p.row.data());
                    for (int k = 0; k < 3; ++k)
                        EXPECT_NEAR(a[static_cast<std::size_t>(angleColumn(c.joint, side, k))], c.clinical[k],
                                    0.01)
                            << toString(c.joint) << " " << toString(side) << " slot " << k << " order "
                            << toString(order) << " arm " << armAngle;
                }
        }
}

TEST(ClinicalAngles, KneeFlexionMovesTheAnkleBackwards) {
    const Skeleton s = makeBody(RotationOrder::ZYX, 0);
    const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
    std::vector<double> row(static_cast<std::size_t>(s.channelCount()), 0.0);
    setClinicalAngles(s, cal, row.data(), ClinicalJoint::Knee, Side::Right, {30, 0, 0});
    std::vector<glm::dvec3> pos(static_cast<std::size_t>(s.jointCount()));
    std::vector<glm::dquat> rot(pos.size());
    computeWorldPose(s, row.data(), pos.data(), rot.data());
    const glm::dvec3 shank = pos[static_cast<std::size_t>(s.find("RightFoot"))] -
                             pos[static_cast<std::size_t>(s.find("RightLeg"))];
    EXPECT_LT(shank.z, 0.0);  // behind (forward is +Z)
    EXPECT_NEAR(glm::degrees(std::atan2(-shank.z, -shank.y)), 30.0, 1e-9);
}

TEST(ClinicalAngles, MirroredMotionGivesIdenticalLeftAndRight) {
    for (RotationOrder order : kAllRotationOrders) {
        const Skeleton s = makeBody(order, 0);
        const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(-40, 40);
        Poser p(s);
        const glm::dmat3 mirror(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1));
        for (const char* name : {"Hips", "Spine", "Spine2"}) {
            // Symmetric trunk: rotations about the sagittal-plane axis X only.
            p.setWorld(s.find(name),
                       p.world(s.joint(s.find(name)).parent < 0 ? 0 : s.joint(s.find(name)).parent) *
                           axisRotation(Axis::X, u(rng)));
        }
        for (const char* part : {"UpLeg", "Leg", "Foot", "Shoulder", "Arm", "ForeArm"}) {
            const int r = s.find(std::string("Right") + part), l = s.find(std::string("Left") + part);
            const glm::dmat3 w =
                p.world(s.joint(r).parent) * eulerToMatrix(RotationOrder::XYZ, {u(rng), u(rng), u(rng)});
            p.setWorld(r, w);
            p.setWorld(l, mirror * w * mirror);
        }
        const auto a = anglesOf(s, cal, p.row.data());
        for (ClinicalJoint j : kAllClinicalJoints)
            for (int k = 0; k < 3; ++k)
                EXPECT_NEAR(a[static_cast<std::size_t>(angleColumn(j, Side::Left, k))],
                            a[static_cast<std::size_t>(angleColumn(j, Side::Right, k))], 1e-9)
                    << toString(j) << " slot " << k << " " << toString(order);
    }
}

TEST(ClinicalAngles, InverseGivesTheDesiredAnglesBackForEveryOrder) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> channel(-35, 35), angle(-60, 60), frontal(-40, 40);
    for (RotationOrder order : kAllRotationOrders) {
        const Skeleton s = makeBody(order, 30);
        const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
        for (int trial = 0; trial < 20; ++trial) {
            std::vector<double> row(static_cast<std::size_t>(s.channelCount()));
            for (double& v : row) v = channel(rng);
            for (ClinicalJoint j : kAllClinicalJoints)
                for (Side side : kBothSides) {
                    const glm::dvec3 want(angle(rng), frontal(rng), angle(rng));
                    std::vector<double> edited = row;
                    setClinicalAngles(s, cal, edited.data(), j, side, want);
                    const auto a = anglesOf(s, cal, edited.data());
                    for (int k = 0; k < 3; ++k)
                        EXPECT_NEAR(a[static_cast<std::size_t>(angleColumn(j, side, k))], want[k], 1e-6)
                            << toString(j) << " " << k;
                    const Joint& cj = s.joint(channelJoint(cal, j, side));
                    for (std::size_t c = 0; c < row.size(); ++c) {
                        const bool own = std::find(cj.rotationColumn.begin(), cj.rotationColumn.end(),
                                                   static_cast<int>(c)) != cj.rotationColumn.end();
                        if (!own) {
                            EXPECT_EQ(edited[c], row[c]) << "column " << c << " changed";
                        }
                    }
                }
        }
    }
}

TEST(ClinicalAngles, BatchInverseMatchesSingleFrames) {
    const Skeleton s = makeBody(RotationOrder::YXZ, 0);
    const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
    Motion m(50, static_cast<std::size_t>(s.channelCount()), 0.01);
    std::vector<glm::dvec3> want(50);
    for (std::size_t f = 0; f < 50; ++f) want[f] = {static_cast<double>(f) * 2.0, 10.0, -5.0};
    setClinicalAngles(s, cal, m, 0, 50, ClinicalJoint::Knee, Side::Left, want.data());
    const ClinicalAngleSeries series = computeClinicalAngleSeries(cal, PoseCache(s, m), m.frameTimeSeconds());
    for (std::size_t f = 0; f < 50; ++f)
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(series.value(f, angleColumn(ClinicalJoint::Knee, Side::Left, k)), want[f][k], 1e-6);
    EXPECT_THROW(setClinicalAngles(s, cal, m, 40, 20, ClinicalJoint::Knee, Side::Left, want.data()),
                 kinema::Error);
}

TEST(ClinicalAngles, RotationIsUnwrappedOverTime) {
    const Skeleton s = makeBody(RotationOrder::ZXY, 0);
    const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
    Motion m(41, static_cast<std::size_t>(s.channelCount()), 0.01);
    for (std::size_t f = 0; f < 41; ++f) {
        const glm::dvec3 want(0.0, 0.0,
                              160.0 + static_cast<double>(f));  // 160 .. 200 degrees internal rotation
        setClinicalAngles(s, cal, m.frame(f), ClinicalJoint::Hip, Side::Right, want);
    }
    const ClinicalAngleSeries series = computeClinicalAngleSeries(cal, PoseCache(s, m), m.frameTimeSeconds());
    for (std::size_t f = 0; f < 41; ++f)
        EXPECT_NEAR(series.value(f, angleColumn(ClinicalJoint::Hip, Side::Right, 2)),
                    160.0 + static_cast<double>(f), 1e-6);
}

TEST(ClinicalAngles, ReferenceFrameBecomesZero) {
    const Skeleton s = makeBody(RotationOrder::XYZ, 0);
    Poser p(s);
    pose(p, ClinicalJoint::Knee, Side::Left, {20, 0, 0}, 0);
    const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s), p.row.data(), 3);
    ASSERT_TRUE(cal.referenceFrame);
    EXPECT_EQ(*cal.referenceFrame, 3u);
    const auto a = anglesOf(s, cal, p.row.data());
    EXPECT_NEAR(a[static_cast<std::size_t>(angleColumn(ClinicalJoint::Knee, Side::Left, 0))], 0.0, 1e-9);
    EXPECT_NEAR(a[static_cast<std::size_t>(angleColumn(ClinicalJoint::Shoulder, Side::Left, 1))], 90.0, 1e-9);
}

TEST(ClinicalAngles, SkeletonWithoutLegsStillHasArmsAndSaysLegsAreMissing) {
    const Skeleton s = makeBody(RotationOrder::ZXY, 0, false);
    const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
    EXPECT_TRUE(cal.isAvailable(ClinicalJoint::Shoulder, Side::Left));
    EXPECT_TRUE(cal.isAvailable(ClinicalJoint::Elbow, Side::Right));
    EXPECT_FALSE(cal.isAvailable(ClinicalJoint::Knee, Side::Left));
    std::string all;
    for (const auto& m : cal.messages) all += m + "\n";
    EXPECT_NE(all.find("left_hip"), std::string::npos) << all;
    EXPECT_NE(all.find("right_knee"), std::string::npos) << all;
    EXPECT_NE(all.find("no clinical angles for: hip left"), std::string::npos) << all;
    const std::vector<double> row(static_cast<std::size_t>(s.channelCount()), 0.0);
    const auto a = anglesOf(s, cal, row.data());
    EXPECT_TRUE(std::isnan(a[static_cast<std::size_t>(angleColumn(ClinicalJoint::Knee, Side::Left, 0))]));
    EXPECT_NEAR(a[static_cast<std::size_t>(angleColumn(ClinicalJoint::Shoulder, Side::Right, 1))], 90.0,
                1e-9);
    std::vector<double> edited = row;
    EXPECT_THROW(setClinicalAngles(s, cal, edited.data(), ClinicalJoint::Hip, Side::Left, {1, 2, 3}),
                 kinema::Error);
}

TEST(ClinicalAngles, SegmentTableMatchesProximalAndDistalSegments) {
    // computeClinicalAngles uses a table; it must agree with the public functions (checked via a pose in
    // which every joint-side reads its own distinct value).
    const Skeleton s = makeBody(RotationOrder::ZXY, 0);
    const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
    for (ClinicalJoint j : kAllClinicalJoints)
        for (Side side : kBothSides) {
            EXPECT_GE(cal.segment(proximalSegment(j, side)).joint, 0);
            EXPECT_EQ(channelJoint(cal, j, side), cal.segment(distalSegment(j, side)).joint);
        }
    Poser p(s);
    double v = 5;
    for (ClinicalJoint j : kAllClinicalJoints)
        for (Side side : kBothSides) pose(p, j, side, {v += 3, 2, 1}, 0);
    const auto a = anglesOf(s, cal, p.row.data());
    v = 5;
    for (ClinicalJoint j : kAllClinicalJoints)
        for (Side side : kBothSides)
            EXPECT_NEAR(a[static_cast<std::size_t>(angleColumn(j, side, 0))], v += 3, 1e-9) << toString(j);
}

// Regression: an arm raised sideways past 90 degrees read as a half-turn of flexion and rotation
// (flexion 160, abduction 80, rotation 140 instead of -20, 100, -40), and the series stayed on that branch
// after the arm came down (CMU 131_01's right shoulder read -224 degrees flexion).
TEST(ClinicalAngles, ArmRaisedPastNinetyReadsAbductionAndComesBackDown) {
    const Skeleton s = makeBody(RotationOrder::ZXY, 0);
    const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
    constexpr std::size_t kFrames = 31;
    Motion m(kFrames, static_cast<std::size_t>(s.channelCount()), 0.01);
    auto wanted = [](std::size_t f) { return glm::dvec3(-20.0, 100.0 - 3.0 * static_cast<double>(f), -40.0); };
    for (std::size_t f = 0; f < kFrames; ++f)
        for (Side side : {Side::Left, Side::Right})
            setClinicalAngles(s, cal, m.frame(f), ClinicalJoint::Shoulder, side, wanted(f));
    const ClinicalAngleSeries series = computeClinicalAngleSeries(cal, PoseCache(s, m), m.frameTimeSeconds());
    for (std::size_t f = 0; f < kFrames; ++f)
        for (Side side : {Side::Left, Side::Right})
            for (int k = 0; k < 3; ++k)
                EXPECT_NEAR(series.value(f, angleColumn(ClinicalJoint::Shoulder, side, k)), wanted(f)[k], 1e-6)
                    << "frame " << f << " slot " << k;
}
