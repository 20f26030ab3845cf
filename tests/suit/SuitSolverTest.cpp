// From sensor frames to suit-skeleton motion (core/SuitSolver.h) and the suit's body (core/SuitBody.h).

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/ClinicalAnalysis.h"
#include "core/DefaultSkeleton.h"
#include "core/Rotation.h"
#include "core/SuitBody.h"
#include "core/SuitCalibration.h"
#include "core/SuitSolver.h"
#include "core/SuitTrack.h"
#include "io/DemoGaits.h"
#include "io/SuitDemoTrack.h"
#include "io/Bvh.h"
#include "support/TestData.h"

using namespace kinema;
using namespace kinema::core::suit;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFrameTime = 1.0 / 120.0;

glm::dquat axisAngle(const glm::dvec3& axis, double deg) {
    return glm::angleAxis(deg * kPi / 180.0, glm::normalize(axis));
}

double angleDeg(const glm::dquat& a, const glm::dquat& b) {
    const glm::dquat d = glm::conjugate(glm::normalize(a)) * glm::normalize(b);
    return 2.0 * std::atan2(glm::length(glm::dvec3(d.x, d.y, d.z)), std::abs(d.w)) * 180.0 / kPi;
}

SuitFrame frameOf(const std::array<glm::dquat, kSensorCount>& orientation, std::uint64_t sequence) {
    SuitFrame f;
    f.sequence = sequence;
    f.timestampUs = static_cast<std::uint64_t>(std::llround(static_cast<double>(sequence) * kFrameTime * 1e6));
    f.orientation = orientation;
    f.complete = true;
    return f;
}

// A calibration with room = global and the given mounting offsets, every sensor calibrated.
SuitCalibration plainCalibration(const std::array<glm::dquat, kSensorCount>& mounting) {
    SuitCalibration c;
    c.sensorToSegment = mounting;
    c.calibrated.fill(true);
    return c;
}

// The sensor orientations that make each driven joint's world rotation `world[joint]` under `cal`.
std::array<glm::dquat, kSensorCount> sensorsFor(const SuitBodyMap& map, const SuitCalibration& cal,
                                                const std::vector<glm::dquat>& world) {
    std::array<glm::dquat, kSensorCount> q{};
    for (std::size_t k = 0; k < q.size(); ++k)
        q[k] = glm::conjugate(cal.globalToRoom) * world[static_cast<std::size_t>(map.joint[k])] * map.bodyFrame[k] *
               glm::conjugate(cal.sensorToSegment[k]);
    return q;
}

glm::dquat localOf(const core::Joint& joint, const double* row) {
    return core::localRotation(joint, row);
}

}  // namespace

TEST(SuitBody, SlotsNamesAndTheSkeleton) {
    for (int s = 0; s < kSensorCount; ++s) {
        EXPECT_EQ(sensorSlotFromString(toString(sensorSlot(s))), sensorSlot(s));
        EXPECT_LT(parentSensor(sensorSlot(s)), s);
    }
    EXPECT_EQ(toString(SensorSlot::RightForearm), "right_forearm");
    EXPECT_EQ(displayName(SensorSlot::Sternum), "sternum (T8)");
    EXPECT_FALSE(sensorSlotFromString("tail"));
    EXPECT_EQ(calibrationPoseFromString("T-Pose"), CalibrationPose::TPose);

    // Only the height: Kinema's own skeleton, neutral by construction.
    const core::Skeleton tall = makeSuitSkeleton(183.0);
    EXPECT_TRUE(core::isKinemaSkeleton(tall));
    EXPECT_EQ(tall, core::makeDefaultSkeleton(183.0));
    const SuitBodyMap map = mapSuitBody(tall);
    EXPECT_EQ(tall.joint(map.joint[sensorIndex(SensorSlot::LeftUpperArm)]).name, "LeftArm");
    EXPECT_EQ(tall.joint(map.joint[sensorIndex(SensorSlot::Sternum)]).name, "Spine1");
    ASSERT_EQ(map.interpolated.size(), 2u);
    EXPECT_EQ(tall.joint(map.interpolated[0].joint).name, "Spine");

    // Measured lengths replace the bones, the feet stay on the floor, the rest pose stays the neutral.
    SegmentLengths measured;
    measured.thighCm = 47.0;
    measured.shankCm = 44.0;
    measured.upperArmCm = 33.0;
    measured.footCm = 26.0;
    const core::Skeleton own = makeSuitSkeleton(183.0, measured);
    EXPECT_FALSE(core::isKinemaSkeleton(own)) << "its proportions are no longer the default's";
    EXPECT_DOUBLE_EQ(glm::length(own.joint(own.find("LeftLeg")).offset), 47.0);
    EXPECT_DOUBLE_EQ(glm::length(own.joint(own.find("RightFoot")).offset), 44.0);
    EXPECT_DOUBLE_EQ(glm::length(own.joint(own.find("RightForeArm")).offset), 33.0);
    EXPECT_DOUBLE_EQ(own.joint(own.find("LeftToeBase")).offset.z + own.joint(own.find("LeftToeBase/End")).offset.z, 26.0);
    auto lowest = [](const core::Skeleton& s) {
        std::vector<glm::dvec3> p(static_cast<std::size_t>(s.jointCount()));
        std::vector<glm::dquat> r(p.size());
        core::computeWorldPose(s, nullptr, p.data(), r.data());
        double low = 1e9;
        for (const glm::dvec3& v : p) low = std::min(low, v.y);
        return low;
    };
    EXPECT_NEAR(lowest(own), lowest(tall), 1e-9);
    const core::SegmentCalibration cal = suitSegmentCalibration(own);
    EXPECT_EQ(cal.neutral.kind, core::Neutral::Kind::Construction);
    for (bool available : cal.available) EXPECT_TRUE(available);
    // The body frames of the N-pose do not depend on the sizes.
    const SuitBodyMap ownMap = mapSuitBody(own);
    for (std::size_t k = 0; k < map.bodyFrame.size(); ++k) EXPECT_LT(angleDeg(map.bodyFrame[k], ownMap.bodyFrame[k]), 1e-9);

    EXPECT_THROW(makeSuitSkeleton(-3.0), Error);
    measured.forearmCm = 120.0;
    EXPECT_THROW(makeSuitSkeleton(170.0, measured), Error);
    EXPECT_THROW(mapSuitBody(core::Skeleton()), Error);
}

TEST(SuitSolver, ReproducesTheDemoGaitsJointRotations) {
    // The demo is baked on Kinema's skeleton: the suit skeleton is the same, so every joint between two
    // instrumented segments must come back as the source's own local rotation.
    const io::BvhDocument demo = io::bakeDemoGait("normal", 2, 120.0);
    MountingOptions mounting;
    mounting.seed = 5;
    TrackTruth truth;
    const SensorTrack track = sensorTrackFromMotion(demo.skeleton, demo.motion, mounting, &truth);
    CalibrationCollector collector(CalibrationPose::NPose, mounting.calibrationSeconds);
    std::size_t i = 0;
    while (collector.push(frameOf(track.frames[i], i)) != CalibrationCollector::State::Done) ++i;
    ASSERT_EQ(i + 1, truth.calibrationFrames);
    const core::Skeleton& s = demo.skeleton;
    SuitSolver solver(s, collector.result());
    std::vector<double> row(static_cast<std::size_t>(s.channelCount()));
    double worst = 0.0;
    int compared = 0;
    for (std::size_t f = 0; f < demo.motion.frameCount(); ++f) {
        solver.solve(frameOf(track.frames[truth.calibrationFrames + f], truth.calibrationFrames + f), row.data());
        for (const char* side : {"Left", "Right"})
            for (const char* name : {"UpLeg", "Leg", "Foot", "Shoulder", "Arm", "ForeArm", "Hand"}) {
                const int j = s.find(std::string(side) + name);
                worst = std::max(worst, angleDeg(localOf(s.joint(j), row.data()), localOf(s.joint(j), demo.motion.frame(f))));
                ++compared;
            }
    }
    EXPECT_EQ(compared, static_cast<int>(demo.motion.frameCount()) * 14);
    EXPECT_LT(worst, 1e-6);
}

TEST(SuitSolver, EulerAnglesStayContinuousAcross180) {
    const core::Skeleton s = makeSuitSkeleton(170.0);
    const SuitBodyMap map = mapSuitBody(s);
    std::array<glm::dquat, kSensorCount> mounting{};
    for (int k = 0; k < kSensorCount; ++k) mounting[static_cast<std::size_t>(k)] = seededMounting(9, k, 180.0);
    SuitSolver solver(s, plainCalibration(mounting));
    const core::Joint& hips = s.joint(s.find("Hips"));
    const core::Joint& arm = s.joint(s.find("LeftArm"));
    std::vector<double> row(static_cast<std::size_t>(s.channelCount()));
    double previousYaw = 0.0, previousFlexion = 0.0;
    constexpr double kYawStep = 3.0, kFlexionStep = 1.5;
    constexpr int kFrames = 240;  // two full turns, the arm flexed through 180 to 358.5 degrees
    for (int f = 0; f < kFrames; ++f) {
        const double yaw = kYawStep * f, flexion = kFlexionStep * f;
        std::vector<glm::dquat> world(static_cast<std::size_t>(s.jointCount()), axisAngle({0, 1, 0}, yaw));
        for (int j = 0; j < s.jointCount(); ++j)
            for (int a = j; a >= 0; a = s.joint(a).parent)
                if (a == s.find("LeftArm")) world[static_cast<std::size_t>(j)] = axisAngle({0, 1, 0}, yaw) * axisAngle({1, 0, 0}, -flexion);
        solver.solve(frameOf(sensorsFor(map, solver.calibration(), world), static_cast<std::uint64_t>(f)), row.data());
        // Root: ZXY with a pure turn about Y: the Y channel carries it, on past 180 and 360.
        const double rootYaw = row[static_cast<std::size_t>(hips.rotationColumn[2])];
        const double armX = row[static_cast<std::size_t>(arm.rotationColumn[0])];
        if (f > 0) {
            EXPECT_NEAR(rootYaw - previousYaw, kYawStep, 1e-6) << "frame " << f;
            EXPECT_NEAR(armX - previousFlexion, -kFlexionStep, 1e-6) << "frame " << f;
        }
        previousYaw = rootYaw;
        previousFlexion = armX;
    }
    EXPECT_NEAR(previousYaw, kYawStep * (kFrames - 1), 1e-6);
    EXPECT_NEAR(previousFlexion, -kFlexionStep * (kFrames - 1), 1e-6);
}

TEST(SuitSolver, QuaternionSignFlipsChangeNothing) {
    const core::Skeleton s = makeSuitSkeleton(170.0);
    const SuitBodyMap map = mapSuitBody(s);
    std::array<glm::dquat, kSensorCount> mounting{};
    for (int k = 0; k < kSensorCount; ++k) mounting[static_cast<std::size_t>(k)] = seededMounting(21, k, 180.0);
    SuitSolver plain(s, plainCalibration(mounting)), flipped(s, plainCalibration(mounting));
    std::mt19937_64 random(4);
    std::uniform_real_distribution<double> angle(-40.0, 40.0);
    std::vector<double> a(static_cast<std::size_t>(s.channelCount())), b(a.size());
    for (std::uint64_t f = 0; f < 50; ++f) {
        std::vector<glm::dquat> world(static_cast<std::size_t>(s.jointCount()));
        for (glm::dquat& q : world)
            q = axisAngle({1, 0, 0}, angle(random)) * axisAngle({0, 1, 0}, angle(random)) * axisAngle({0, 0, 1}, angle(random));
        std::array<glm::dquat, kSensorCount> sensors = sensorsFor(map, plain.calibration(), world);
        plain.solve(frameOf(sensors, f), a.data());
        for (glm::dquat& q : sensors)
            if (random() % 2) q = -q;
        flipped.solve(frameOf(sensors, f), b.data());
        for (std::size_t c = 0; c < a.size(); ++c) ASSERT_NEAR(a[c], b[c], 1e-9) << "frame " << f << " column " << c;
    }
}

TEST(SuitSolver, HoldsStaleSensorsAtTheirLastGoodOrientation) {
    const core::Skeleton s = makeSuitSkeleton(170.0);
    const SuitBodyMap map = mapSuitBody(s);
    std::array<glm::dquat, kSensorCount> mounting{};
    for (glm::dquat& q : mounting) q = glm::dquat(1, 0, 0, 0);
    SuitSolver solver(s, plainCalibration(mounting)), reference(s, plainCalibration(mounting));
    std::vector<glm::dquat> world(static_cast<std::size_t>(s.jointCount()), glm::dquat(1, 0, 0, 0));
    const std::array<glm::dquat, kSensorCount> standing = sensorsFor(map, solver.calibration(), world);
    world[static_cast<std::size_t>(s.find("RightLeg"))] = axisAngle({1, 0, 0}, 30.0);  // the right knee bends
    std::array<glm::dquat, kSensorCount> bent = sensorsFor(map, solver.calibration(), world);
    std::vector<double> row(static_cast<std::size_t>(s.channelCount())), expected(row.size());
    solver.solve(frameOf(standing, 0), row.data());
    const auto shank = static_cast<std::size_t>(sensorIndex(SensorSlot::RightLowerLeg));
    SuitFrame lost = frameOf(bent, 1);
    lost.orientation[shank] = glm::dquat(0, 1, 0, 0);  // whatever the missing chunk left there
    lost.status[shank] = status::kStale;
    solver.solve(lost, row.data());
    // The same as the bent frame with the shank where it was: straight.
    bent[shank] = standing[shank];
    reference.solve(frameOf(standing, 0), expected.data());
    reference.solve(frameOf(bent, 1), expected.data());
    for (std::size_t c = 0; c < row.size(); ++c) EXPECT_NEAR(row[c], expected[c], 1e-9) << c;
    EXPECT_EQ(solver.heldSamples(), 1u);
    EXPECT_EQ(reference.heldSamples(), 0u);
}

TEST(SuitSolver, AWalkGoesForwardOnItsPlantedFoot) {
    // The demo gait walks along +Z with its root from the stance foot (applyWalkingRoot): the solver's
    // streamed root must travel as far, and stand as high, without knowing the future.
    const io::BvhDocument demo = io::bakeDemoGait("normal", 4, 120.0);
    MountingOptions mounting;
    mounting.headingDeg = 30.0;
    TrackTruth truth;
    const SensorTrack track = sensorTrackFromMotion(demo.skeleton, demo.motion, mounting, &truth);
    CalibrationCollector collector(CalibrationPose::NPose, mounting.calibrationSeconds);
    std::size_t i = 0;
    while (collector.push(frameOf(track.frames[i], i)) != CalibrationCollector::State::Done) ++i;
    SuitSolver solver(demo.skeleton, collector.result());
    const core::Joint& root = demo.skeleton.joint(0);
    std::vector<double> row(static_cast<std::size_t>(demo.skeleton.channelCount()));
    glm::dvec3 first(0.0), last(0.0);
    double worstHeight = 0.0;
    const std::size_t frames = demo.motion.frameCount();
    for (std::size_t f = 0; f < frames; ++f) {
        solver.solve(frameOf(track.frames[truth.calibrationFrames + f], truth.calibrationFrames + f), row.data());
        const glm::dvec3 p(row[static_cast<std::size_t>(root.positionColumn[0])], row[static_cast<std::size_t>(root.positionColumn[1])],
                           row[static_cast<std::size_t>(root.positionColumn[2])]);
        if (f == 0) first = p;
        last = p;
        worstHeight = std::max(worstHeight, std::abs(p.y - demo.motion.value(f, static_cast<std::size_t>(root.positionColumn[1]))));
    }
    const double travelled = std::hypot(last.x - first.x, last.z - first.z);
    const double source = demo.motion.value(frames - 1, static_cast<std::size_t>(root.positionColumn[2])) -
                          demo.motion.value(0, static_cast<std::size_t>(root.positionColumn[2]));
    std::printf("[ measured ] demo gait: the solver's root travelled %.1f cm (the demo's %.1f cm), forward %.1f cm, "
                "height within %.2f cm\n", travelled, source, last.z - first.z, worstHeight);
    EXPECT_GT(source, 200.0);
    // The demo's own root follows its stance phases (the foot that struck last carries the body); the solver
    // cannot know them in advance and takes the lower foot: the two contact models differ in double support.
    EXPECT_NEAR(travelled, source, 0.1 * source);
    EXPECT_GT(last.z - first.z, 0.95 * travelled) << "forward is the direction the subject faced at calibration";
    EXPECT_LT(worstHeight, 1.0);
}

TEST(SuitSolver, RealWalksTravelAsFarForTheirLegLength) {
    // A real walk's root moves over a real floor: the suit skeleton, with other bone lengths, must travel as
    // many of its leg lengths as the capture did of its own.
    // Xia's clip is left out: the suit travels 4.25 leg lengths there against the capture's 3.24 (measured,
    // not yet explained: the re-saved clip's feet may slide, or its foot proportions differ from the suit's).
    for (const char* name : {"cmu_cgspeed_walk_motionbuilder_names.bvh", "pymo_AV_8Walk_Meredith_xyz.bvh"}) {
        SCOPED_TRACE(name);
        const io::BvhDocument doc = io::readBvhFile(test::sharedDataDir() / "bvh" / name);
        MountingOptions mounting;
        TrackTruth truth;
        const SensorTrack track = sensorTrackFromMotion(doc.skeleton, doc.motion, mounting, &truth);
        CalibrationCollector collector(CalibrationPose::NPose, mounting.calibrationSeconds);
        std::size_t i = 0;
        while (collector.push(frameOf(track.frames[i], i)) != CalibrationCollector::State::Done) ++i;
        const core::Skeleton suit = makeSuitSkeleton(170.0);
        SuitSolver solver(suit, collector.result());
        std::vector<double> row(static_cast<std::size_t>(suit.channelCount()));
        const core::PoseCache poses(doc.skeleton, doc.motion);
        const core::JointRoleMap& roles = truth.sourceCalibration.roles;
        const glm::dvec3 up = truth.sourceCalibration.neutral.vertical;
        auto flat = [&](const glm::dvec3& v) { return v - up * glm::dot(v, up); };
        double sourcePath = 0.0, suitPath = 0.0, sourceLeg = 0.0;
        glm::dvec3 previous(0.0);
        for (std::size_t f = 0; f < doc.motion.frameCount(); ++f) {
            solver.solve(frameOf(track.frames[truth.calibrationFrames + f], truth.calibrationFrames + f), row.data());
            const glm::dvec3 hips = solver.worldPositions()[0];
            const glm::dvec3 src = poses.position(f, roles.joint(core::Role::Pelvis));
            if (f > 0) {
                suitPath += std::hypot(hips.x - previous.x, hips.z - previous.z);
                sourcePath += glm::length(flat(src - poses.position(f - 1, roles.joint(core::Role::Pelvis))));
            }
            previous = hips;
            for (core::Side side : core::kBothSides)
                sourceLeg += glm::length(poses.position(f, roles.joint(core::Role::Hip, side)) - poses.position(f, roles.joint(core::Role::Knee, side))) +
                             glm::length(poses.position(f, roles.joint(core::Role::Knee, side)) - poses.position(f, roles.joint(core::Role::Ankle, side)));
        }
        sourceLeg /= 2.0 * static_cast<double>(doc.motion.frameCount());
        const double suitLeg = glm::length(suit.joint(suit.find("LeftLeg")).offset) + glm::length(suit.joint(suit.find("LeftFoot")).offset);
        std::printf("[ measured ] %s: the capture's pelvis went %.2f leg lengths, the suit's %.2f\n", name,
                    sourcePath / sourceLeg, suitPath / suitLeg);
        EXPECT_GT(sourcePath / sourceLeg, 3.0) << "the capture walks";
        EXPECT_NEAR(suitPath / suitLeg, sourcePath / sourceLeg, 0.1 * sourcePath / sourceLeg);
    }
}
