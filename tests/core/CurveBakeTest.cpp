// Baking curve sets into skeleton channels: exact clinical angles, kept rotation orders, base channels
// untouched, "both" curves phase-shifted, and incremental re-bakes equal to full bakes.

#include <gtest/gtest.h>

#include <cmath>

#include "core/ClinicalAngles.h"
#include "core/CurveBake.h"
#include "core/DefaultSkeleton.h"
#include "core/Error.h"

namespace kinema::core {
namespace {

Curve cycleCurve(std::vector<std::pair<double, double>> keys) {
    std::vector<Key> k;
    for (const auto& [t, v] : keys) {
        Key key;
        key.time = t;
        key.value = v;
        k.push_back(key);
    }
    return Curve(TimeBase::GaitCyclePercent, k);
}

CurveEntry entry(const std::string& joint, const std::string& side, const std::string& dof, Curve c) {
    CurveEntry e;
    e.joint = joint;
    e.side = side;
    e.dof = dof;
    e.curve = std::move(c);
    return e;
}

CurveSet gaitSet() {
    CurveSet set;
    set.set(entry("hip", "both", "flexion", cycleCurve({{0, 28}, {52, -10}, {87, 32}})));
    set.set(entry("hip", "left", "abduction", cycleCurve({{0, -2}, {15, -7}, {62, 4}})));
    set.set(entry("knee", "both", "flexion", cycleCurve({{0, 4}, {15, 18}, {40, 4}, {72, 64}})));
    set.set(entry("ankle", "right", "dorsiflexion", cycleCurve({{7, -6}, {48, 10}, {62, -18}})));
    set.set(entry("shoulder", "both", "flexion", cycleCurve({{5, -20}, {55, 10}})));
    set.set(entry("shoulder", "left", "abduction", cycleCurve({{5, 10}, {55, 20}})));
    set.set(entry("elbow", "both", "flexion", cycleCurve({{5, 20}, {55, 40}})));
    return set;
}

ClinicalAngleSeries anglesOf(const Skeleton& s, const SegmentCalibration& cal, const Motion& m) {
    return computeClinicalAngleSeries(cal, PoseCache(s, m), m.frameTimeSeconds());
}

/// Every driven DOF reads its curve, every other one its base value, on every frame.
void expectAnglesFollowCurves(const Skeleton& s, const SegmentCalibration& cal, const CurveBaker& baker,
                              const CurveSet& set, double baseDeg = 0.0) {
    const ClinicalAngleSeries a = anglesOf(s, cal, baker.motion());
    const CurveSet expanded = set.expandBothSides(50.0);
    for (int c = 0; c < kAngleColumnCount; ++c) {
        const DofId d = dofOfColumn(c);
        const CurveEntry* e = expanded.find(std::string(toString(d.joint)), std::string(toString(d.side)),
                                            std::string(dofName(d.joint, d.slot)));
        for (std::size_t f = 0; f < a.frameCount(); f += 7) {
            const double want = e ? e->curve.evaluate(baker.curveTime(f)) : baseDeg;
            ASSERT_NEAR(a.value(f, c), want, 1e-8) << columnName(d) << " frame " << f;
        }
    }
}

TEST(CurveBake, AnglesEqualTheCurvesOnTheDefaultSkeleton) {
    const Skeleton s = makeDefaultSkeleton();
    const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
    const CurveSet set = gaitSet();
    BakeOptions o;
    o.cycles = 2;
    const CurveBaker baker(s, cal, set, o);
    EXPECT_EQ(baker.motion().frameCount(), 132u);  // 2 x 1.1 s at 60 fps
    EXPECT_TRUE(baker.messages().empty());
    expectAnglesFollowCurves(s, cal, baker, set);
}

TEST(CurveBake, KeepsEachJointsRotationOrder) {
    // The same bake onto a skeleton whose limb joints list their rotations in other orders: the channels
    // differ, the clinical angles do not, and the channel lists are untouched.
    std::vector<Joint> joints = makeDefaultSkeleton().joints();
    const std::vector<std::vector<Channel>> orders = {
        {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation},
        {Channel::Yrotation, Channel::Xrotation, Channel::Zrotation},
        {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}};
    std::size_t n = 0;
    for (Joint& j : joints)
        if (j.parent >= 0 && !j.isEndSite) j.channels = orders[n++ % orders.size()];
    const Skeleton s(joints);
    const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
    const CurveSet set = gaitSet();
    const CurveBaker baker(s, cal, set);
    expectAnglesFollowCurves(s, cal, baker, set);
    for (int j = 0; j < s.jointCount(); ++j)
        EXPECT_EQ(s.joint(j).channels, joints[static_cast<std::size_t>(j)].channels);
}

TEST(CurveBake, MatchesTheClinicalAnglesInverse) {
    // The fast per-joint solve gives the same channels as solveRotationChannels (core/ClinicalAngles.h).
    const Skeleton s = makeDefaultSkeleton();
    const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
    const CurveSet set = gaitSet();
    const CurveBaker baker(s, cal, set);
    const Motion& m = baker.motion();
    for (std::size_t f = 0; f < m.frameCount(); f += 13) {
        std::vector<double> row(m.frame(f), m.frame(f) + m.channelCount());
        const ClinicalAngleSeries a = anglesOf(s, cal, m);
        for (ClinicalJoint j : kAllClinicalJoints)
            for (Side side : kBothSides) {
                const glm::dvec3 want(a.value(f, angleColumn(j, side, 0)),
                                      a.value(f, angleColumn(j, side, 1)),
                                      a.value(f, angleColumn(j, side, 2)));
                const std::array<double, 3> v = solveRotationChannels(s, cal, row.data(), j, side, want);
                const Joint& cj = s.joint(channelJoint(cal, j, side));
                for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(v[k], row[cj.rotationColumn[k]], 1e-8);
            }
    }
}

TEST(CurveBake, UndrivenChannelsComeFromTheBase) {
    const Skeleton s = makeDefaultSkeleton();
    const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
    Motion base(50, static_cast<std::size_t>(s.channelCount()), 1.0 / 100.0);
    for (std::size_t f = 0; f < base.frameCount(); ++f)
        for (std::size_t c = 0; c < base.channelCount(); ++c)
            base.value(f, c) = 5.0 * std::sin(0.1 * double(f) + double(c));
    CurveSet set;
    set.set(entry("knee", "left", "flexion", cycleCurve({{0, 10}, {50, 60}})));
    const CurveBaker baker(s, cal, set, {}, &base);
    ASSERT_EQ(baker.motion().frameCount(), 50u);
    EXPECT_EQ(baker.motion().frameTimeSeconds(), 0.01);
    const Joint& knee = s.joint(s.find("LeftLeg"));
    for (std::size_t f = 0; f < 50; ++f)
        for (std::size_t c = 0; c < base.channelCount(); ++c) {
            const bool own = int(c) >= knee.firstChannel && int(c) < knee.firstChannel + 3;
            if (!own) {
                ASSERT_EQ(baker.motion().value(f, c), base.value(f, c)) << "channel " << c;
            }
        }
    // The knee's other two DOFs keep the base's clinical values; flexion follows the curve.
    const ClinicalAngleSeries before = anglesOf(s, cal, base), after = anglesOf(s, cal, baker.motion());
    for (std::size_t f = 0; f < 50; ++f) {
        EXPECT_NEAR(after.value(f, angleColumn(ClinicalJoint::Knee, Side::Left, 1)),
                    before.value(f, angleColumn(ClinicalJoint::Knee, Side::Left, 1)), 1e-8);
        EXPECT_NEAR(after.value(f, angleColumn(ClinicalJoint::Knee, Side::Left, 2)),
                    before.value(f, angleColumn(ClinicalJoint::Knee, Side::Left, 2)), 1e-8);
        EXPECT_NEAR(after.value(f, angleColumn(ClinicalJoint::Knee, Side::Left, 0)),
                    set.curves()[0].curve.evaluate(baker.curveTime(f)), 1e-8);
    }
}

TEST(CurveBake, ClipSetsOnlyChangeFramesWithinTheirKeys) {
    const Skeleton s = makeDefaultSkeleton();
    const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
    Motion base(100, static_cast<std::size_t>(s.channelCount()), 0.01);
    for (std::size_t f = 0; f < 100; ++f)
        base.value(f, static_cast<std::size_t>(s.joint(s.find("LeftLeg")).firstChannel)) = 3.0;
    CurveSet set(TimeBase::ClipSeconds);
    std::vector<Key> keys(2);
    keys[0].time = 0.2, keys[0].value = 30.0, keys[1].time = 0.5, keys[1].value = 50.0;
    set.set(entry("knee", "left", "flexion", Curve(TimeBase::ClipSeconds, keys)));
    const Motion m = bakeCurveSet(s, cal, set, {}, &base);
    const ClinicalAngleSeries a = anglesOf(s, cal, m);
    const int col = angleColumn(ClinicalJoint::Knee, Side::Left, 0);
    EXPECT_NEAR(a.value(10, col), anglesOf(s, cal, base).value(10, col), 1e-9);
    EXPECT_NEAR(a.value(20, col), 30.0, 1e-9);
    EXPECT_NEAR(a.value(50, col), 50.0, 1e-9);
    EXPECT_NEAR(a.value(80, col), anglesOf(s, cal, base).value(80, col), 1e-9);
}

TEST(CurveBake, IncrementalUpdateEqualsFullBakeAndTouchesOneJoint) {
    const Skeleton s = makeDefaultSkeleton();
    const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
    CurveSet set = gaitSet();
    CurveBaker baker(s, cal, set);
    const Motion before = baker.motion();
    EXPECT_FALSE(baker.update(set).any());  // nothing changed: nothing re-solved

    // Move one key of the left knee flexion (an explicit left entry, so only the left knee changes).
    std::vector<Key> keys = set.find("knee", "both", "flexion")->curve.keys();
    keys[3].value = 50.0;
    set.set(entry("knee", "left", "flexion", Curve(TimeBase::GaitCyclePercent, keys)));
    const BakeChange change = baker.update(set);
    ASSERT_EQ(change.joints.size(), 1u);
    EXPECT_EQ(s.joint(change.joints[0]).name, "LeftLeg");
    const Motion full = bakeCurveSet(s, cal, set);
    ASSERT_EQ(full.values().size(), baker.motion().values().size());
    for (std::size_t i = 0; i < full.values().size(); ++i)
        ASSERT_NEAR(baker.motion().values()[i], full.values()[i], 1e-12);
    // Children (the ankle, the foot) keep their channels.
    const Joint& foot = s.joint(s.find("LeftFoot"));
    for (std::size_t f = 0; f < before.frameCount(); ++f)
        for (int k = 0; k < 3; ++k)
            ASSERT_EQ(baker.motion().value(f, std::size_t(foot.firstChannel + k)),
                      before.value(f, std::size_t(foot.firstChannel + k)));

    // setCurve(nullptr): the left knee is no longer driven and reads its base (rest) value, 0.
    const BakeChange removed = baker.setCurve(DofId{ClinicalJoint::Knee, Side::Left, 0}, nullptr);
    EXPECT_EQ(removed.joints, change.joints);
    const ClinicalAngleSeries a = anglesOf(s, cal, baker.motion());
    for (std::size_t f = 0; f < a.frameCount(); f += 5)
        EXPECT_NEAR(a.value(f, angleColumn(ClinicalJoint::Knee, Side::Left, 0)), 0.0, 1e-9);
}

TEST(CurveBake, SkipsWhatItCannotBakeAndRejectsBadInput) {
    const Skeleton s = makeDefaultSkeleton();
    const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
    CurveSet set;
    set.set(entry("pelvis", "both", "tilt", cycleCurve({{0, 5}})));
    const CurveBaker baker(s, cal, set);
    ASSERT_EQ(baker.messages().size(), 1u);
    EXPECT_NE(baker.messages()[0].find("pelvis"), std::string::npos);
    EXPECT_TRUE(dofsOfEntry("knee", "middle", "flexion").empty());
    EXPECT_EQ(dofsOfEntry("knee", "both", "flexion").size(), 2u);
    BakeOptions bad;
    bad.cycleSeconds = 0.0;
    EXPECT_THROW(CurveBaker(s, cal, set, bad), Error);
    Motion wrong(3, 5, 0.01);
    EXPECT_THROW(CurveBaker(s, cal, set, {}, &wrong), Error);
}

TEST(CurveBake, WalkingRootMovesForwardWithFeetOnTheFloor) {
    const Skeleton s = makeDefaultSkeleton();
    const SegmentCalibration cal = calibrateSegments(s, findJointRoles(s));
    Motion m = bakeCurveSet(s, cal, gaitSet());
    const double speed = applyWalkingRoot(s, cal, m);
    EXPECT_GT(speed, 40.0);  // cm/s
    EXPECT_LT(speed, 200.0);
    const std::size_t last = m.frameCount() - 1;
    EXPECT_NEAR(m.value(last, 2) - m.value(0, 2), speed * double(last) * m.frameTimeSeconds(), 1e-9);  // +Z
    EXPECT_EQ(m.value(last, 0), m.value(0, 0));  // no sideways drift
    std::vector<glm::dvec3> pos(static_cast<std::size_t>(s.jointCount()));
    std::vector<glm::dquat> rot(pos.size());
    const std::vector<double> rest = restPoseRow(s);
    computeWorldPose(s, rest.data(), pos.data(), rot.data());
    double floor = 1e9;
    for (const glm::dvec3& p : pos) floor = std::min(floor, p.y);
    for (std::size_t f = 0; f < m.frameCount(); ++f) {
        computeWorldPose(s, m.frame(f), pos.data(), rot.data());
        double lowest = 1e9;
        for (const glm::dvec3& p : pos) lowest = std::min(lowest, p.y);
        EXPECT_GE(lowest, floor - 1e-9);  // toes never below the floor (the heel point may be lowest)
    }
}

}  // namespace
}  // namespace kinema::core
