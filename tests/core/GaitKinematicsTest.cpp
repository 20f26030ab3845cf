// The gait variables' Plug-in Gait signs on both sides, for any walking direction and any world up axis:
// Kinema's default skeleton is posed by hand (the root's rotation from the physical meaning of each pelvis
// angle; hip, knee and ankle through the clinical inverse) and the variables must read what was set.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/ClinicalAngles.h"
#include "core/CurveBake.h"
#include "core/DefaultSkeleton.h"
#include "core/Error.h"
#include "core/GaitKinematics.h"
#include "core/Rotation.h"

using namespace kinema;
using core::ClinicalJoint;
using core::GaitVariable;
using core::Side;

namespace {

// Kinema's default skeleton: Y up, facing +Z, the figure's left on +X.
const glm::dvec3 kForward(0.0, 0.0, 1.0), kUp(0.0, 1.0, 0.0), kLeft(1.0, 0.0, 0.0);

glm::dmat3 rotationAbout(const glm::dvec3& axis, double deg) {
    return glm::mat3_cast(glm::angleAxis(glm::radians(deg), glm::normalize(axis)));
}

// The pelvis of the default skeleton turned as Plug-in Gait describes it, in the file's axes: anterior tilt
// about the left axis (the front goes down), then the left side raised about the forward axis, then the
// left side moved forward about the pelvis's own up axis (a turn to the right, so about -up).
glm::dmat3 pelvisPose(double tiltDeg, double leftUpDeg, double leftForwardDeg) {
    return rotationAbout(kLeft, tiltDeg) * rotationAbout(kForward, leftUpDeg) *
           rotationAbout(kUp, -leftForwardDeg);
}

// Writes a world rotation into the root's rotation channels (its own order) and checks it took.
void setRootRotation(const core::Skeleton& s, double* row, const glm::dmat3& world) {
    const core::Joint& root = s.joint(0);
    ASSERT_TRUE(root.rotationOrder.has_value());
    const glm::dvec3 e = core::matrixToEuler(*root.rotationOrder, world);
    for (int k = 0; k < 3; ++k) row[root.rotationColumn[static_cast<std::size_t>(k)]] = e[k];
    const glm::dmat3 back = glm::mat3_cast(core::localRotation(root, row));
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) ASSERT_NEAR(back[c][r], world[c][r], 1e-12);
}

void setRootPosition(const core::Skeleton& s, double* row, const glm::dvec3& p) {
    for (int a = 0; a < 3; ++a) row[s.joint(0).positionColumn[static_cast<std::size_t>(a)]] = p[a];
}

// A world frame: the walk seen with another up axis and heading. `world` maps the skeleton's file axes
// to the world's.
struct World {
    std::string name;
    glm::dmat3 world;
};
std::vector<World> worlds() {
    std::vector<World> out;
    const std::vector<std::pair<std::string, glm::dmat3>> ups = {
        {"Y up", glm::dmat3(1.0)},
        {"Z up", rotationAbout(glm::dvec3(1, 0, 0), 90.0)},
        {"X up", rotationAbout(glm::dvec3(0, 0, 1), -90.0)},
        {"-Y up", rotationAbout(glm::dvec3(1, 0, 0), 180.0)}};
    for (const auto& [upName, upRot] : ups)
        for (double heading : {0.0, 37.0, 180.0, -115.0})
            out.push_back({upName + ", heading " + std::to_string(static_cast<int>(heading)),
                           upRot * rotationAbout(kUp, heading)});
    return out;
}

// The default skeleton's pelvis frame leans back at its rest pose: its up runs from the mid-hips to the
// thorax joint, which is 1 cm behind them (31 cm above), so the rest pose reads a posterior pelvic tilt of
// atan(1/31) = 1.85 degrees and, the thighs being vertical, as much hip extension. The root turned forward
// by this much is the pelvis's neutral.
double restPelvisLeanDeg(const core::SegmentCalibration& cal) {
    return glm::degrees(std::atan2(-cal.up.z, cal.up.y));
}

struct Posed {
    core::Skeleton skeleton = core::makeDefaultSkeleton();
    core::SegmentCalibration cal = core::calibrateSegments(skeleton, core::findJointRoles(skeleton));
    std::vector<double> row = core::restPoseRow(skeleton);
    glm::dmat3 world{1.0};

    explicit Posed(const glm::dmat3& w, const glm::dmat3& pelvis = glm::dmat3(1.0), bool neutralPelvis = true)
        : world(w) {
        cal.neutral.vertical = w * kUp;
        const glm::dmat3 neutral = rotationAbout(kLeft, neutralPelvis ? restPelvisLeanDeg(cal) : 0.0);
        setRootRotation(skeleton, row.data(), w * pelvis * neutral);
        setRootPosition(skeleton, row.data(), w * glm::dvec3(0.0, 93.1, 0.0));
    }
    void set(ClinicalJoint joint, Side side, const glm::dvec3& deg) {
        core::setClinicalAngles(skeleton, cal, row.data(), joint, side, deg);
    }
    // Hip flexion 0 on both sides: legs along the pelvis's up, feet flat when the pelvis is level.
    Posed& uprightLegs() {
        for (Side s : core::kBothSides) set(ClinicalJoint::Hip, s, {0.0, 0.0, 0.0});
        return *this;
    }
    // The variables of this one pose, walking along `heading` (file axes; default: the figure's forward).
    core::GaitVariableSeries read(const glm::dvec3& heading = kForward) const {
        core::Motion m(1, static_cast<std::size_t>(skeleton.channelCount()), 1.0 / 60.0);
        std::copy(row.begin(), row.end(), m.frame(0));
        const core::PoseCache poses(skeleton, m);
        const core::ClinicalAngleSeries a = core::computeClinicalAngleSeries(cal, poses, 1.0 / 60.0);
        return core::computeGaitVariables(a, poses, cal, {world * heading});
    }
};

std::string label(GaitVariable v, Side s) {
    return "variable " + std::to_string(static_cast<int>(v)) + (s == Side::Left ? " left" : " right");
}

// Kinema's hip flexion of the rest pose (the thigh against the leaning pelvis frame), from the clinical
// angles themselves.
double restHipFlexion() {
    const Posed p(glm::dmat3(1.0), glm::dmat3(1.0), false);
    core::Motion m(1, static_cast<std::size_t>(p.skeleton.channelCount()), 1.0 / 60.0);
    std::copy(p.row.begin(), p.row.end(), m.frame(0));
    const core::PoseCache poses(p.skeleton, m);
    return core::computeClinicalAngleSeries(p.cal, poses, 1.0 / 60.0)
        .value(0, core::angleColumn(ClinicalJoint::Hip, Side::Left, 0));
}

// Expects every variable of both sides to read `expected` (default: as at the rest pose with a neutral
// pelvis, i.e. 0 except hip flexion) within `tol`.
void expectVariables(const core::GaitVariableSeries& g,
                     const std::vector<std::tuple<GaitVariable, Side, double>>& expected, double tol = 1e-9) {
    static const double hip = restHipFlexion();
    for (GaitVariable v : core::kAllGaitVariables)
        for (Side s : core::kBothSides) {
            double want = v == GaitVariable::HipFlexion ? hip : 0.0;
            for (const auto& [ev, es, value] : expected)
                if (ev == v && es == s) want = value;
            EXPECT_NEAR(g.value(0, v, s), want, tol) << label(v, s);
        }
}

Side other(Side s) {
    return s == Side::Left ? Side::Right : Side::Left;
}

}  // namespace

TEST(GaitKinematics, PelvisAnglesOfHandBuiltRotations) {
    // Progression frame: anterior +X, up +Y, right +Z (X x Y).
    const glm::dvec3 d(1, 0, 0), up(0, 1, 0);
    EXPECT_NEAR(core::pelvisAnglesLeft(rotationAbout({0, 0, 1}, -10.0), d, up)[0], 10.0,
                1e-12);                                                                        // front down
    EXPECT_NEAR(core::pelvisAnglesLeft(rotationAbout({1, 0, 0}, 6.0), d, up)[1], 6.0, 1e-12);  // right down
    EXPECT_NEAR(core::pelvisAnglesLeft(rotationAbout({0, 1, 0}, -7.0), d, up)[2], 7.0,
                1e-12);  // left forward
    EXPECT_TRUE(std::isnan(core::pelvisAnglesLeft(glm::dmat3(1.0), up, up)[0]));
}

TEST(GaitKinematics, FootProgressionIsInternalTowardTheMidline) {
    const glm::dvec3 d(0, 0, 1), up(0, 1, 0);  // Kinema's skeleton: left is +X, right -X
    // A foot frame (anterior, superior, right) turned 11 degrees toward the left about the vertical.
    const glm::dmat3 flat(d, up, glm::cross(d, up));
    const glm::dmat3 turned = rotationAbout(up, 11.0) * flat;
    EXPECT_NEAR(core::footProgression(turned, d, up, Side::Right), 11.0, 1e-12);
    EXPECT_NEAR(core::footProgression(turned, d, up, Side::Left), -11.0, 1e-12);
    // Flat, it is the angle of the long axis on the floor.
    EXPECT_NEAR(std::atan2(glm::dot(up, glm::cross(d, turned[0])), glm::dot(d, turned[0])) * 180 / M_PI, 11.0,
                1e-12);
    // Pitched toe-down by 60 degrees (push-off), then turned 11 degrees about its own vertical: the Cardan
    // sequence (tilt first) reads the 11, where the floor projection of the long axis would read
    // atan(tan 11 / cos 60) = 21.2.
    const glm::dmat3 pushOff = flat * rotationAbout({0, 0, 1}, -60.0) * rotationAbout({0, 1, 0}, 11.0);
    EXPECT_NEAR(core::progressionCardan(pushOff, d, up)[0], -60.0, 1e-9);
    EXPECT_NEAR(core::footProgression(pushOff, d, up, Side::Right), 11.0, 1e-9);
    EXPECT_NEAR(std::atan2(glm::dot(up, glm::cross(d, pushOff[0])), glm::dot(d, pushOff[0])) * 180 / M_PI,
                21.2, 0.05);
    EXPECT_TRUE(std::isnan(core::footProgression(flat, up, up, Side::Left)));
}

TEST(GaitKinematics, MappingOfClinicalDofs) {
    const std::vector<std::tuple<GaitVariable, ClinicalJoint, int, double>> expected = {
        {GaitVariable::HipFlexion, ClinicalJoint::Hip, 0, 1},
        {GaitVariable::HipAdduction, ClinicalJoint::Hip, 1, -1},
        {GaitVariable::HipRotation, ClinicalJoint::Hip, 2, 1},
        {GaitVariable::KneeFlexion, ClinicalJoint::Knee, 0, 1},
        {GaitVariable::KneeAdduction, ClinicalJoint::Knee, 1, -1},
        {GaitVariable::KneeRotation, ClinicalJoint::Knee, 2, 1},
        {GaitVariable::AnkleDorsiflexion, ClinicalJoint::Ankle, 0, 1}};
    for (const auto& [v, joint, slot, sign] : expected) {
        const auto src = core::clinicalSourceOf(v);
        ASSERT_TRUE(src);
        EXPECT_EQ(src->joint, joint);
        EXPECT_EQ(src->slot, slot);
        EXPECT_EQ(src->sign, sign);
        double back = 0.0;
        EXPECT_EQ(core::gaitVariableOfDof(joint, slot, &back), v);
        EXPECT_EQ(back, sign);
    }
    for (GaitVariable v : {GaitVariable::PelvisTilt, GaitVariable::PelvisObliquity,
                           GaitVariable::PelvisRotation, GaitVariable::FootProgression})
        EXPECT_FALSE(core::clinicalSourceOf(v));
    EXPECT_FALSE(core::gaitVariableOfDof(ClinicalJoint::Ankle, 1));
    EXPECT_FALSE(core::gaitVariableOfDof(ClinicalJoint::Shoulder, 0));
}

TEST(GaitKinematics, StandingReadsTheRestPoseInEveryWorld) {
    const double lean = restPelvisLeanDeg(Posed(glm::dmat3(1.0)).cal);
    EXPECT_NEAR(lean, glm::degrees(std::atan(1.0 / 31.0)), 1e-9);
    EXPECT_NEAR(restHipFlexion(), -lean, 1e-9);
    for (const World& w : worlds()) {
        SCOPED_TRACE(w.name);
        expectVariables(Posed(w.world).read(), {});
        // The rest pose itself: the pelvis tilted back by its lean, the thighs with it.
        expectVariables(
            Posed(w.world, glm::dmat3(1.0), false).read(),
            {{GaitVariable::PelvisTilt, Side::Left, -lean}, {GaitVariable::PelvisTilt, Side::Right, -lean}});
    }
}

TEST(GaitKinematics, PelvisTiltObliquityAndRotationSigns) {
    for (const World& w : worlds()) {
        SCOPED_TRACE(w.name);
        // Together: the Cardan sequence itself (tilt, then obliquity, then rotation) reads back exactly.
        const auto g = Posed(w.world, pelvisPose(10.0, 5.0, 8.0)).read();
        for (auto [v, left, right] : {std::tuple{GaitVariable::PelvisTilt, 10.0, 10.0},
                                      std::tuple{GaitVariable::PelvisObliquity, 5.0, -5.0},
                                      std::tuple{GaitVariable::PelvisRotation, 8.0, -8.0}}) {
            EXPECT_NEAR(g.value(0, v, Side::Left), left, 1e-9);
            EXPECT_NEAR(g.value(0, v, Side::Right), right, 1e-9);
        }
        // The joints do not move with the pelvis.
        for (Side s : core::kBothSides)
            EXPECT_NEAR(g.value(0, GaitVariable::HipFlexion, s), restHipFlexion(), 1e-9);
        // Rotation alone: the straight legs and feet turn with the pelvis. Left forward = a turn to the
        // right: the left toes point toward the midline (internal), the right ones away from it.
        expectVariables(Posed(w.world, pelvisPose(0.0, 0.0, 8.0)).uprightLegs().read(),
                        {{GaitVariable::HipFlexion, Side::Left, 0.0},
                         {GaitVariable::HipFlexion, Side::Right, 0.0},
                         {GaitVariable::PelvisRotation, Side::Left, 8.0},
                         {GaitVariable::PelvisRotation, Side::Right, -8.0},
                         {GaitVariable::FootProgression, Side::Left, 8.0},
                         {GaitVariable::FootProgression, Side::Right, -8.0}});
        // The right side raised.
        const auto r = Posed(w.world, pelvisPose(0.0, -4.0, 0.0)).read();
        EXPECT_NEAR(r.value(0, GaitVariable::PelvisObliquity, Side::Left), -4.0, 1e-9);
        EXPECT_NEAR(r.value(0, GaitVariable::PelvisObliquity, Side::Right), 4.0, 1e-9);
        EXPECT_NEAR(r.value(0, GaitVariable::PelvisTilt, Side::Right), 0.0, 1e-9);
        EXPECT_NEAR(r.value(0, GaitVariable::PelvisRotation, Side::Right), 0.0, 1e-9);
    }
}

TEST(GaitKinematics, WalkingDirectionToTheLeftOfTheFacingTurnsTheLeftSideForward) {
    for (const World& w : worlds()) {
        SCOPED_TRACE(w.name);
        // Walking 12 degrees to the figure's left of where it faces: relative to its path it is turned right.
        const auto g = Posed(w.world).uprightLegs().read(rotationAbout(kUp, 12.0) * kForward);
        expectVariables(g, {{GaitVariable::HipFlexion, Side::Left, 0.0},
                            {GaitVariable::HipFlexion, Side::Right, 0.0},
                            {GaitVariable::PelvisRotation, Side::Left, 12.0},
                            {GaitVariable::PelvisRotation, Side::Right, -12.0},
                            {GaitVariable::FootProgression, Side::Left, 12.0},
                            {GaitVariable::FootProgression, Side::Right, -12.0}});
    }
}

TEST(GaitKinematics, HipKneeAndAnkleSignsOnBothSides) {
    for (const World& w : worlds()) {
        SCOPED_TRACE(w.name);
        for (Side s : core::kBothSides) {
            SCOPED_TRACE(s == Side::Left ? "left" : "right");
            {
                Posed p(w.world, pelvisPose(7.0, 3.0, -4.0));
                p.set(ClinicalJoint::Hip, s, {20.0, 10.0, 15.0});  // Kinema: flexion, abduction, internal
                const auto g = p.read();
                EXPECT_NEAR(g.value(0, GaitVariable::HipFlexion, s), 20.0, 1e-6);
                EXPECT_NEAR(g.value(0, GaitVariable::HipAdduction, s), -10.0, 1e-6);
                EXPECT_NEAR(g.value(0, GaitVariable::HipRotation, s), 15.0, 1e-6);
                for (GaitVariable v :
                     {GaitVariable::HipFlexion, GaitVariable::HipAdduction, GaitVariable::HipRotation})
                    EXPECT_NEAR(g.value(0, v, other(s)),
                                v == GaitVariable::HipFlexion ? restHipFlexion() : 0.0, 1e-6);
            }
            {
                Posed p(w.world);
                p.set(ClinicalJoint::Knee, s,
                      {30.0, 5.0, 10.0});  // Kinema: flexion, abduction (valgus), internal
                const auto g = p.read();
                EXPECT_NEAR(g.value(0, GaitVariable::KneeFlexion, s), 30.0, 1e-6);
                EXPECT_NEAR(g.value(0, GaitVariable::KneeAdduction, s), -5.0, 1e-6);  // valgus = abduction
                EXPECT_NEAR(g.value(0, GaitVariable::KneeRotation, s), 10.0, 1e-6);
                for (GaitVariable v : {GaitVariable::KneeFlexion, GaitVariable::KneeAdduction,
                                       GaitVariable::KneeRotation, GaitVariable::PelvisTilt})
                    EXPECT_NEAR(g.value(0, v, other(s)), 0.0, 1e-6);
            }
            {
                Posed p(w.world);
                p.set(ClinicalJoint::Ankle, s, {10.0, 0.0, 0.0});
                expectVariables(p.read(), {{GaitVariable::AnkleDorsiflexion, s, 10.0}}, 1e-6);
            }
            // Foot progression follows Kinema's internal rotation of the hip and of the ankle (toes in).
            {
                Posed p(w.world);
                p.set(ClinicalJoint::Hip, s, {0.0, 0.0, 15.0});  // the thigh upright, turned in
                expectVariables(p.read(),
                                {{GaitVariable::HipFlexion, s, 0.0},
                                 {GaitVariable::HipRotation, s, 15.0},
                                 {GaitVariable::FootProgression, s, 15.0}},
                                1e-6);
            }
            {
                Posed p(w.world);
                p.set(ClinicalJoint::Hip, s, {0.0, 0.0, 0.0});      // the leg upright
                p.set(ClinicalJoint::Ankle, s, {0.0, 0.0, -12.0});  // toes out
                expectVariables(
                    p.read(), {{GaitVariable::HipFlexion, s, 0.0}, {GaitVariable::FootProgression, s, -12.0}},
                    1e-6);
            }
        }
    }
}

TEST(GaitKinematics, WalkingDirectionFollowsThePelvisAndIgnoresItsSway) {
    for (const World& w : worlds()) {
        SCOPED_TRACE(w.name);
        Posed p(w.world);
        p.uprightLegs();
        const double fps = 100.0;
        const std::size_t n = 400;
        core::Motion m(n, static_cast<std::size_t>(p.skeleton.channelCount()), 1.0 / fps);
        const glm::dvec3 heading = rotationAbout(kUp, 20.0) * kForward;  // 20 degrees left of the facing
        for (std::size_t f = 0; f < n; ++f) {
            std::copy(p.row.begin(), p.row.end(), m.frame(f));
            const double t = static_cast<double>(f) / fps;
            const double walked = f < 300 ? 120.0 * t : 120.0 * 3.0;           // stands still from 3 s
            const double sway = f < 300 ? 3.0 * std::sin(2 * M_PI * t) : 0.0;  // side to side, once a stride
            const glm::dvec3 pos = glm::dvec3(0.0, 93.1, 0.0) + walked * heading + sway * kLeft;
            setRootPosition(p.skeleton, m.frame(f), w.world * pos);
        }
        const core::PoseCache poses(p.skeleton, m);
        const auto dirs = core::walkingDirections(poses, p.cal, 1.0 / fps);
        ASSERT_EQ(dirs.size(), n);
        for (std::size_t f = 50; f < 250; ++f) EXPECT_LT(glm::length(dirs[f] - w.world * heading), 1e-6) << f;
        for (std::size_t f = 360; f < n; ++f)  // standing: where the pelvis faces
            EXPECT_LT(glm::length(dirs[f] - w.world * kForward), 1e-6) << f;
        for (std::size_t f = 0; f < n; ++f) {
            EXPECT_NEAR(glm::length(dirs[f]), 1.0, 1e-9);
            EXPECT_NEAR(glm::dot(dirs[f], p.cal.neutral.vertical), 0.0, 1e-9);
        }
        // The variables read the walk relative to its path: the pelvis is turned 20 degrees right of it.
        const core::ClinicalAngleSeries a = core::computeClinicalAngleSeries(p.cal, poses, 1.0 / fps);
        const auto g = core::computeGaitVariables(a, poses, p.cal, dirs);
        EXPECT_NEAR(g.value(100, GaitVariable::PelvisRotation, Side::Left), 20.0, 1e-6);
        EXPECT_NEAR(g.value(100, GaitVariable::FootProgression, Side::Right), -20.0, 1e-6);
        EXPECT_NEAR(g.value(390, GaitVariable::PelvisRotation, Side::Left), 0.0, 1e-6);
    }
}

TEST(GaitKinematics, MismatchedFrameCountsThrow) {
    Posed p(glm::dmat3(1.0));
    core::Motion m(2, static_cast<std::size_t>(p.skeleton.channelCount()), 1.0 / 60.0);
    const core::PoseCache poses(p.skeleton, m);
    const core::ClinicalAngleSeries a = core::computeClinicalAngleSeries(p.cal, poses, 1.0 / 60.0);
    EXPECT_THROW(core::computeGaitVariables(a, poses, p.cal, {kForward}), Error);
}
