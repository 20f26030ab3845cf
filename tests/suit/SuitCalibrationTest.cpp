// Calibrating the suit on the subject (core/SuitCalibration.h): the seeded mounting offsets and heading are
// recovered from the standing frames, a moving subject is refused with the sensor named, and a heading reset
// undoes yaw drift.

#include <gtest/gtest.h>

#include <cmath>

#include "core/SuitCalibration.h"
#include "core/SuitEmulator.h"
#include "core/SuitSolver.h"
#include "core/SuitTrack.h"
#include "core/Translate.h"
#include "io/SuitDemoTrack.h"

using namespace kinema;
using namespace kinema::core::suit;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFrameTime = 1.0 / 120.0;

// The angle of the rotation between two orientations (atan2: exact near zero, unlike acos).
double angleDeg(const glm::dquat& a, const glm::dquat& b) {
    const glm::dquat d = glm::conjugate(glm::normalize(a)) * glm::normalize(b);
    return 2.0 * std::atan2(glm::length(glm::dvec3(d.x, d.y, d.z)), std::abs(d.w)) * 180.0 / kPi;
}

glm::dquat yaw(double deg) {
    return glm::angleAxis(deg * kPi / 180.0, glm::dvec3(0.0, 0.0, 1.0));
}

// Frame `i` of a track as the assembler would hand it over (exact orientations, every sensor fresh).
SuitFrame frameOf(const SensorTrack& track, std::size_t i, std::uint64_t sequence) {
    SuitFrame f;
    f.sequence = sequence;
    f.timestampUs = static_cast<std::uint64_t>(std::llround(static_cast<double>(sequence) * kFrameTime * 1e6));
    f.orientation = track.frames[i];
    f.complete = true;
    return f;
}

struct Calibrated {
    SensorTrack track;
    TrackTruth truth;
    SuitCalibration calibration;
    std::size_t framesPushed = 0;
};

// The demo gait's track, its standing frames pushed through a collector until it is done.
Calibrated calibrateDemo(const MountingOptions& mounting) {
    Calibrated c;
    c.track = io::suit::demoSensorTrack(mounting, &c.truth);
    CalibrationCollector collector(mounting.pose, mounting.calibrationSeconds);
    while (collector.state() != CalibrationCollector::State::Done && c.framesPushed < c.track.frames.size()) {
        collector.push(frameOf(c.track, c.framesPushed, c.framesPushed));
        ++c.framesPushed;
    }
    c.calibration = collector.result();
    return c;
}

}  // namespace

TEST(SuitCalibration, RecoversTheSeededMountingOffsetsAndHeading) {
    for (CalibrationPose pose : {CalibrationPose::NPose, CalibrationPose::TPose})
        for (std::uint64_t seed : {1u, 7u, 12345u}) {
            SCOPED_TRACE(std::string(toString(pose)) + " seed " + std::to_string(seed));
            MountingOptions mounting;
            mounting.seed = seed;
            mounting.pose = pose;
            const Calibrated c = calibrateDemo(mounting);
            // Done exactly with the last standing frame, not one frame into the walk.
            EXPECT_EQ(c.framesPushed, c.truth.calibrationFrames);
            EXPECT_EQ(c.calibration.calibratedAtSequence + 1, c.truth.calibrationFrames);
            EXPECT_EQ(c.calibration.pose, pose);
            for (int s = 0; s < kSensorCount; ++s) {
                SCOPED_TRACE(std::string(toString(sensorSlot(s))));
                EXPECT_TRUE(c.calibration.calibrated[static_cast<std::size_t>(s)]);
                // The offsets are large (up to 180 degrees), and come back to rounding.
                EXPECT_LT(angleDeg(c.calibration.sensorToSegment[static_cast<std::size_t>(s)],
                                   c.truth.sensorToSegment[static_cast<std::size_t>(s)]),
                          1e-6);
            }
            // q_RG is the inverse of the room -> global map the track used.
            EXPECT_LT(angleDeg(c.calibration.globalToRoom, glm::conjugate(c.truth.roomToGlobal)), 1e-6);
        }
}

TEST(SuitCalibration, OffsetsAreSeededAndSpreadAsAsked) {
    // Different seeds give different offsets; spread 0 gives none; the pelvis keeps x forward and level.
    EXPECT_GT(angleDeg(seededMounting(1, 5, 180.0), seededMounting(2, 5, 180.0)), 1.0);
    EXPECT_LT(angleDeg(seededMounting(3, 5, 0.0), glm::dquat(1.0, 0.0, 0.0, 0.0)), 1e-12);
    double largest = 0.0;
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
        for (int s = 0; s < kSensorCount; ++s) {
            const glm::dquat q = seededMounting(seed, s, 40.0);
            EXPECT_LE(angleDeg(q, glm::dquat(1.0, 0.0, 0.0, 0.0)), 40.0 + 1e-9);
            largest = std::max(largest, angleDeg(q, glm::dquat(1.0, 0.0, 0.0, 0.0)));
        }
        const glm::dvec3 x = glm::conjugate(seededMounting(seed, sensorIndex(SensorSlot::Pelvis), 180.0)) *
                             glm::dvec3(1.0, 0.0, 0.0);
        EXPECT_NEAR(x.z, 0.0, 1e-12) << "the pelvis sensor's x axis stays in the sagittal plane";
        EXPECT_GT(x.x, 0.49) << "and points forward (at most 60 degrees up or down)";
    }
    EXPECT_GT(largest, 30.0);
}

TEST(SuitCalibration, RefusesAMovingSubjectAndNamesTheSensor) {
    MountingOptions mounting;
    const SensorTrack track = io::suit::demoSensorTrack(mounting);
    CalibrationCollector collector(CalibrationPose::NPose, 1.0, 3.0);
    const int forearm = sensorIndex(SensorSlot::RightForearm);
    // The right forearm swings 0.5 degrees a frame: refused after about 3 degrees.
    CalibrationCollector::State state = CalibrationCollector::State::Waiting;
    std::size_t i = 0;
    for (; i < 240 && state != CalibrationCollector::State::Moving; ++i) {
        SuitFrame f = frameOf(track, 0, i);
        const auto k = static_cast<std::size_t>(forearm);
        f.orientation[k] = glm::angleAxis(0.5 * static_cast<double>(i) * kPi / 180.0, glm::dvec3(0.0, 1.0, 0.0)) *
                           f.orientation[k];
        state = collector.push(f);
        EXPECT_NE(state, CalibrationCollector::State::Done);
    }
    ASSERT_EQ(state, CalibrationCollector::State::Moving);
    EXPECT_EQ(i, 8u) << "3 degrees are passed at the 7th step of 0.5";
    EXPECT_NE(collector.message().find("right forearm sensor moved"), std::string::npos) << collector.message();
    EXPECT_THROW(collector.result(), Error);
    // Standing still again, the collection starts over and succeeds after one second.
    std::size_t still = 0;
    while (collector.push(frameOf(track, 0, i + still)) != CalibrationCollector::State::Done) ++still;
    EXPECT_EQ(still + 1, 120u);
    EXPECT_NO_THROW(collector.result());
}

namespace {

/// A translation that marks what it was asked: "[context|text]".
std::string bracketed(const char* context, const char* text, const char*, int) {
    return std::string("[") + context + "|" + text + "]";
}

/// Uninstalls the hook when the test ends, even when it fails, so that the other tests stay English.
struct HookGuard {
    explicit HookGuard(core::TranslateHook hook) { core::setTranslateHook(hook); }
    ~HookGuard() { core::setTranslateHook(nullptr); }
    HookGuard(const HookGuard&) = delete;
    HookGuard& operator=(const HookGuard&) = delete;
};

}  // namespace

// The messages under the Acquisition panel's calibration bar are whole sentences looked up in the user's
// language, the pose and the sensor named in it in that language too (the sensor by the program's
// vocabulary), the numbers filled in afterwards.
TEST(SuitCalibration, ItsMessagesAreLookedUpAndThenFilledIn) {
    const SensorTrack track = io::suit::demoSensorTrack(MountingOptions{});
    const HookGuard guard(&bracketed);
    const std::string pose = "[kinema::core::SuitBody|n-pose]";
    CalibrationCollector collector(CalibrationPose::NPose, 1.0, 3.0);
    EXPECT_EQ(collector.message(),
              "[kinema::core::SuitCalibration|Stand still in the " + pose + ": waiting for the suit]");
    ASSERT_EQ(collector.push(frameOf(track, 0, 0)), CalibrationCollector::State::Collecting);
    EXPECT_EQ(collector.message(),
              "[kinema::core::SuitCalibration|Hold still in the " + pose + ": 1.0 s left]");
    // The right forearm turns 0.5 degrees a frame: refused at 3.5 degrees (the limit is 3).
    const auto forearm = static_cast<std::size_t>(sensorIndex(SensorSlot::RightForearm));
    CalibrationCollector::State state = CalibrationCollector::State::Collecting;
    for (std::size_t i = 1; i < 20 && state == CalibrationCollector::State::Collecting; ++i) {
        SuitFrame f = frameOf(track, 0, i);
        f.orientation[forearm] =
            glm::angleAxis(0.5 * static_cast<double>(i) * kPi / 180.0, glm::dvec3(0.0, 1.0, 0.0)) *
            f.orientation[forearm];
        state = collector.push(f);
    }
    ASSERT_EQ(state, CalibrationCollector::State::Moving);
    const std::string refusal =
        "[kinema::core::SuitCalibration|The [kinema::ui::Vocabulary|right forearm] sensor moved 3.5 degrees: "
        "stand "
        "still in the " +
        pose + " and try again]";
    EXPECT_EQ(collector.message(), refusal);
    try {
        collector.result();
        ADD_FAILURE() << "an uncalibrated collector gave a result";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "[kinema::core::SuitCalibration|the suit is not calibrated yet: " + refusal + "]");
    }
}

TEST(SuitCalibration, CountsDownAndIgnoresStaleSamples) {
    MountingOptions mounting;
    TrackTruth truth;
    const SensorTrack track = io::suit::demoSensorTrack(mounting, &truth);
    CalibrationCollector collector(CalibrationPose::NPose, 1.0, 3.0, 0.5);
    std::size_t i = 0;
    for (; collector.push(frameOf(track, 0, i)) == CalibrationCollector::State::Waiting; ++i)
        EXPECT_NE(collector.message().find("collecting in"), std::string::npos);
    EXPECT_EQ(i, 60u) << "half a second of countdown at 120 Hz";
    double progress = collector.progress();
    for (++i;; ++i) {
        SuitFrame f = frameOf(track, 0, i);
        if (i % 3 == 0) {  // the left foot's chunk went missing: a wild orientation marked stale
            f.orientation[static_cast<std::size_t>(sensorIndex(SensorSlot::LeftFoot))] = yaw(90.0);
            f.status[static_cast<std::size_t>(sensorIndex(SensorSlot::LeftFoot))] = status::kStale;
        }
        const CalibrationCollector::State state = collector.push(f);
        EXPECT_GE(collector.progress(), progress);
        progress = collector.progress();
        if (state == CalibrationCollector::State::Done) break;
        ASSERT_EQ(state, CalibrationCollector::State::Collecting) << collector.message();
    }
    EXPECT_DOUBLE_EQ(collector.progress(), 1.0);
    const auto foot = static_cast<std::size_t>(sensorIndex(SensorSlot::LeftFoot));
    EXPECT_LT(angleDeg(collector.result().sensorToSegment[foot], truth.sensorToSegment[foot]), 1e-6);
}

TEST(SuitCalibration, RefusesAPelvisSensorWithoutHeading) {
    std::array<glm::dquat, kSensorCount> mean{};
    std::array<bool, kSensorCount> have{};
    have.fill(true);
    // The pelvis sensor's x axis straight up: no heading can come from it.
    mean[0] = glm::angleAxis(-kPi / 2.0, glm::dvec3(0.0, 1.0, 0.0));
    EXPECT_THROW(solveCalibration(mean, have, CalibrationPose::NPose), CalibrationError);
    mean[0] = glm::dquat(1.0, 0.0, 0.0, 0.0);
    have[0] = false;
    EXPECT_THROW(solveCalibration(mean, have, CalibrationPose::NPose), CalibrationError);
    have[0] = true;
    EXPECT_NO_THROW(solveCalibration(mean, have, CalibrationPose::NPose));
}

TEST(SuitCalibration, HeadingResetUndoesYawDrift) {
    MountingOptions mounting;
    mounting.seed = 3;
    const Calibrated c = calibrateDemo(mounting);
    const core::Skeleton skeleton = makeSuitSkeleton(170.0);
    const std::size_t walking = c.truth.calibrationFrames + 200;  // a frame of the walk
    SuitSolver reference(skeleton, c.calibration);
    std::vector<double> row(static_cast<std::size_t>(skeleton.channelCount()));
    reference.solve(frameOf(c.track, walking, walking), row.data());

    // 25 degrees of yaw drift on every sensor (about global Z, as fusion without a magnetometer drifts).
    auto drifted = [&](std::size_t i) {
        SuitFrame f = frameOf(c.track, i, i);
        for (glm::dquat& q : f.orientation) q = yaw(25.0) * q;
        return f;
    };
    SuitSolver uncorrected(skeleton, c.calibration);
    uncorrected.solve(drifted(walking), row.data());
    const auto hips = static_cast<std::size_t>(skeleton.find("Hips"));
    EXPECT_NEAR(angleDeg(uncorrected.worldRotations()[hips], reference.worldRotations()[hips]), 25.0, 1e-6);

    // The subject stands facing forward again (a standing frame, drifted): only q_RG changes.
    const SuitCalibration reset = headingReset(c.calibration, drifted(0));
    EXPECT_EQ(reset.epoch, c.calibration.epoch + 1);
    for (std::size_t k = 0; k < reset.sensorToSegment.size(); ++k)
        EXPECT_EQ(reset.sensorToSegment[k], c.calibration.sensorToSegment[k]);
    SuitSolver corrected(skeleton, reset);
    corrected.solve(drifted(walking), row.data());
    for (std::size_t j = 0; j < corrected.worldRotations().size(); ++j)
        EXPECT_LT(angleDeg(corrected.worldRotations()[j], reference.worldRotations()[j]), 1e-6) << skeleton.joint(static_cast<int>(j)).name;

    // A stale pelvis cannot reset the heading.
    SuitFrame stale = drifted(0);
    stale.status[0] = status::kStale;
    EXPECT_THROW(headingReset(c.calibration, stale), CalibrationError);
}

TEST(SuitCalibration, ThroughTheEmulatorTheOffsetsComeBackToQ14) {
    MountingOptions mounting;
    mounting.seed = 11;
    TrackTruth truth;
    SensorTrack track = io::suit::demoSensorTrack(mounting, &truth);
    EmulatorOptions options;
    options.impairments.noiseDeg = 0.2;  // a little sensor noise: still well below the 3 degree limit
    SuitEmulator emulator(track, options);
    CalibrationCollector collector(CalibrationPose::NPose, mounting.calibrationSeconds);
    FrameAssembler assembler([&](const SuitFrame& f) { collector.push(f); });
    std::vector<Report> reports;
    for (std::uint64_t now = 0; collector.state() != CalibrationCollector::State::Done && now < 5000000; now += 10000) {
        emulator.poll(now, reports);
        for (const Report& r : reports) assembler.pushReport(r.data(), r.size());
        reports.clear();
    }
    ASSERT_EQ(collector.state(), CalibrationCollector::State::Done) << collector.message();
    const SuitCalibration cal = collector.result();
    // Averaging 360 noisy samples: the error shrinks with their count (0.2 / sqrt(360) ~ 0.01 degrees).
    for (std::size_t k = 0; k < cal.sensorToSegment.size(); ++k)
        EXPECT_LT(angleDeg(cal.sensorToSegment[k], truth.sensorToSegment[k]), 0.05) << toString(sensorSlot(static_cast<int>(k)));
}
