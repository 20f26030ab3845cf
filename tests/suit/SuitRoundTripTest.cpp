// The suit's round trip on real captures (docs/suit-protocol.md "Emulator"): capture -> sensorTrackFromMotion
// (seeded mounting offsets and heading, no noise) -> SuitEmulator -> 64-byte reports -> FrameAssembler ->
// CalibrationCollector -> SuitSolver -> Motion on the suit skeleton -> core::analyseClinically, on every
// shared capture. Frame for frame, every joint rotation must come back within 0.05 degrees of the capture's
// own (the Q14 budget) and so must every clinical angle where the Z-X-Y sequence is well conditioned; near
// its gimbal lock the angles are held to the budget scaled by the sequence's conditioning (see compare()).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "core/ClinicalAnalysis.h"
#include "core/Rotation.h"
#include "core/SuitCalibration.h"
#include "core/SuitEmulator.h"
#include "core/SuitFrames.h"
#include "core/SuitSolver.h"
#include "core/SuitTrack.h"
#include "io/Bvh.h"
#include "io/SuitRecorder.h"
#include "support/TestData.h"

using namespace kinema;
using namespace kinema::core::suit;

namespace {

// The Q14 budget of the round trip (docs/suit-protocol.md).
constexpr double kToleranceDeg = 0.05;
// Seconds of each capture played at most (the longest walks are cut there to keep the test fast).
constexpr double kSecondsPlayed = 20.0;
// The emulator is polled like a host that reads every 10 ms.
constexpr std::uint64_t kPollStepUs = 10000;
// The sequence starts near the top so that it wraps during the capture.
constexpr std::uint16_t kFirstSequence = 65000;

struct Recording {
    core::Motion motion;
    std::vector<bool> solved;       // per capture frame
    std::vector<bool> withStale;    // per capture frame: some sensor was held
    std::size_t solvedFrames = 0;
    AssemblerCounters counters;
    std::uint64_t heldSamples = 0;
    std::optional<SuitCalibration> calibration;
    TrackTruth truth;
};

core::Motion firstSeconds(const core::Motion& m, double seconds) {
    const auto frames = std::min(m.frameCount(), static_cast<std::size_t>(std::llround(seconds / m.frameTimeSeconds())));
    std::vector<double> values(m.values().begin(), m.values().begin() + static_cast<long>(frames * m.channelCount()));
    return core::Motion(std::move(values), m.channelCount(), m.frameTimeSeconds());
}

// With `bvhOut` the capture's frames also go through the program's recorder (io/SuitRecorder.h) into that
// BVH file, as `kinema record` writes it; `recorder` then holds it, finished.
Recording record(const core::Skeleton& skeleton, const core::Motion& capture, const MountingOptions& mounting,
                 const Impairments& impairments, const std::filesystem::path* bvhOut = nullptr,
                 std::unique_ptr<io::suit::SuitRecorder>* recorder = nullptr) {
    Recording r;
    SensorTrack track = sensorTrackFromMotion(skeleton, capture, mounting, &r.truth);
    // The emulator streams at a whole number of frames a second; the track is played frame for frame at the
    // capture's nearest rate (a 120.005 fps file plays at 120).
    const int rate = static_cast<int>(std::lround(1.0 / capture.frameTimeSeconds()));
    track.frameTimeSeconds = 1.0 / rate;
    track.loop = false;
    EmulatorOptions options;
    options.rateHz = rate;
    options.impairments = impairments;
    options.firstSequence = kFirstSequence;
    SuitEmulator emulator(std::move(track), options);

    const core::Skeleton suit = makeSuitSkeleton(170.0);
    const std::size_t frames = capture.frameCount();
    r.motion = core::Motion(frames, static_cast<std::size_t>(suit.channelCount()), 1.0 / rate);
    r.solved.assign(frames, false);
    r.withStale.assign(frames, false);
    CalibrationCollector collector(mounting.pose, mounting.calibrationSeconds);
    std::optional<SuitSolver> solver;
    std::uint64_t firstSequence = 0;
    bool first = true;
    FrameAssembler assembler([&](const SuitFrame& frame) {
        if (first) firstSequence = frame.sequence, first = false;
        const std::uint64_t captureStart = firstSequence + r.truth.calibrationFrames;
        if (frame.sequence < captureStart) {
            if (collector.push(frame) == CalibrationCollector::State::Done && !solver) {
                r.calibration = collector.result();
                solver.emplace(suit, *r.calibration);
            }
            return;
        }
        const std::uint64_t index = frame.sequence - captureStart;
        if (!solver || index >= frames) return;
        if (bvhOut && recorder) {
            if (!*recorder)
                *recorder = std::make_unique<io::suit::SuitRecorder>(
                    *bvhOut, suit, 1.0 / rate, [&](const SuitFrame& f, double* row) { solver->solve(f, row); },
                    io::suit::RecordingInfo{});
            const double* row = (*recorder)->addFrame(frame, 1, 0);
            ASSERT_NE(row, nullptr);
            std::copy(row, row + suit.channelCount(), r.motion.frame(index));
        } else {
            solver->solve(frame, r.motion.frame(index));
        }
        r.solved[index] = true;
        for (std::uint8_t bits : frame.status)
            if (bits & status::kStale) r.withStale[index] = true;
        ++r.solvedFrames;
    });
    std::vector<Report> reports;
    const auto endUs = static_cast<std::uint64_t>((static_cast<double>(r.truth.calibrationFrames + frames) / rate + 1.0) * 1e6);
    for (std::uint64_t now = 0; now <= endUs; now += kPollStepUs) {
        emulator.poll(now, reports);
        for (const Report& report : reports) assembler.pushReport(report.data(), report.size());
        reports.clear();
    }
    assembler.flush();
    if (recorder && *recorder) (*recorder)->finish({});
    r.counters = assembler.counters();
    if (solver) r.heldSamples = solver->heldSamples();
    return r;
}

core::ClinicalAnalysis analyse(const core::Skeleton& skeleton, const core::Motion& motion) {
    const core::PoseCache poses(skeleton, motion);
    return core::analyseClinically(skeleton, motion, poses, core::findRoles(skeleton, poses), nullptr);
}

struct Difference {
    double worstRotationDeg = 0.0;  // the joint rotation (proximal -> distal segment), any frame
    double worstAngleDeg = 0.0;     // a clinical angle where |abduction| < kWellConditionedDeg
    std::size_t worstFrame = 0;
    int worstColumn = 0;
    double worstScaledDeg = 0.0;    // |difference| * cos(abduction) where |abduction| >= kWellConditionedDeg
    std::size_t wellConditioned = 0, illConditioned = 0;  // joint-side frames of each kind
};

// Z-X-Y Cardan angles amplify an orientation error e: flexion and rotation move by up to about
// e / cos(abduction), abduction by e. Below this abduction (or ankle inversion) the amplification is at most
// 2, and every clinical angle is held to the budget itself.
constexpr double kWellConditionedDeg = 60.0;
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// The joint rotation the three clinical angles of (joint, side) at `frame` stand for (Z-X-Y Cardan).
glm::dmat3 jointRotation(const core::ClinicalAngleSeries& s, std::size_t frame, core::ClinicalJoint j, core::Side side) {
    glm::dvec3 cardan;
    for (int k = 0; k < 3; ++k)
        cardan[k] = core::clinicalSign(j, side, k) * s.value(frame, core::angleColumn(j, side, k));
    return core::eulerToMatrix(core::RotationOrder::ZXY, cardan);
}

double rotationAngleDeg(const glm::dmat3& a, const glm::dmat3& b) {
    const glm::dquat d = glm::quat_cast(glm::transpose(a) * b);
    return 2.0 * std::atan2(glm::length(glm::dvec3(d.x, d.y, d.z)), std::abs(d.w)) / kDegToRad;
}

// Recorded against source, every available joint-side of the frames selected: the joint rotation, and each
// clinical angle (scaled by cos(abduction) where the Cardan sequence nears its lock: CMU 131_01's T-pose
// reads 90.6 degrees, where Q14's 0.005 degrees become 0.5 in flexion and rotation while the rotation they
// describe stays within 0.02).
Difference compare(const core::ClinicalAngleSeries& source, const core::ClinicalAngleSeries& recorded,
                   const std::vector<bool>& select) {
    Difference d;
    for (std::size_t f = 0; f < source.frameCount(); ++f) {
        if (!select[f]) continue;
        for (core::ClinicalJoint j : core::kAllClinicalJoints)
            for (core::Side side : core::kBothSides) {
                if (std::isnan(source.value(f, core::angleColumn(j, side, 0)))) continue;
                d.worstRotationDeg = std::max(d.worstRotationDeg, rotationAngleDeg(jointRotation(source, f, j, side),
                                                                                   jointRotation(recorded, f, j, side)));
                const double frontal = std::abs(source.value(f, core::angleColumn(j, side, 1)));
                const bool well = frontal < kWellConditionedDeg;
                ++(well ? d.wellConditioned : d.illConditioned);
                for (int k = 0; k < 3; ++k) {
                    const int c = core::angleColumn(j, side, k);
                    const double e = std::abs(recorded.value(f, c) - source.value(f, c));
                    if (well && e > d.worstAngleDeg) d.worstAngleDeg = e, d.worstFrame = f, d.worstColumn = c;
                    if (!well) d.worstScaledDeg = std::max(d.worstScaledDeg, e * std::cos(frontal * kDegToRad));
                }
            }
    }
    return d;
}

std::vector<std::filesystem::path> roundTripFiles() {
    return test::realBvhFiles();
}

}  // namespace

TEST(SuitRoundTrip, RealCapturesComeBackWithinTheQ14Budget) {
    std::uint64_t seed = 0;
    for (const auto& path : roundTripFiles()) {
        SCOPED_TRACE(path.filename().string());
        const io::BvhDocument doc = io::readBvhFile(path);
        const core::Motion capture = firstSeconds(doc.motion, kSecondsPlayed);
        MountingOptions mounting;
        mounting.seed = ++seed;
        const Recording r = record(doc.skeleton, capture, mounting, {});
        ASSERT_TRUE(r.calibration.has_value());
        EXPECT_EQ(r.calibration->calibratedAtSequence + 1 - kFirstSequence, r.truth.calibrationFrames)
            << "the calibration ends exactly with the standing frames";
        EXPECT_EQ(r.solvedFrames, capture.frameCount());
        EXPECT_EQ(r.counters.missingFrames, 0u);
        EXPECT_EQ(r.heldSamples, 0u);

        const core::ClinicalAnalysis source = analyse(doc.skeleton, capture);
        const core::ClinicalAnalysis recorded = analyse(makeSuitSkeleton(170.0), r.motion);
        ASSERT_EQ(recorded.angles.frameCount(), source.angles.frameCount());
        for (core::ClinicalJoint j : core::kAllClinicalJoints)
            for (core::Side side : core::kBothSides)
                ASSERT_TRUE(source.angles.available(j, side)) << core::toString(j) << " " << core::toString(side);
        const Difference d = compare(source.angles, recorded.angles, std::vector<bool>(capture.frameCount(), true));
        std::printf("[ measured ] %s: %zu frames; joint rotations within %.4f deg; clinical angles within %.4f deg "
                    "(%s, frame %zu) in %zu joint-side frames with |abduction| < %.0f; %zu beyond, within %.4f deg "
                    "times 1/cos(abduction)\n",
                    path.filename().string().c_str(), capture.frameCount(), d.worstRotationDeg, d.worstAngleDeg,
                    core::columnName(core::dofOfColumn(d.worstColumn)).c_str(), d.worstFrame, d.wellConditioned,
                    kWellConditionedDeg, d.illConditioned, d.worstScaledDeg);
        EXPECT_EQ(d.wellConditioned + d.illConditioned, capture.frameCount() * core::kClinicalJointCount * 2);
        EXPECT_LE(d.worstRotationDeg, kToleranceDeg);
        EXPECT_LE(d.worstAngleDeg, kToleranceDeg);
        EXPECT_LE(d.worstScaledDeg, kToleranceDeg);
    }
}

TEST(SuitRoundTrip, WithOnePercentChunkLossEveryFrameIsStillRecorded) {
    // Lost chunks leave their six sensors stale in that frame: the solver holds them at their last good
    // orientation, so the frame count stays exact and only those frames move, by at most a frame's motion.
    std::uint64_t seed = 100;
    for (const auto& path : test::realWalkingFiles()) {
        SCOPED_TRACE(path.filename().string());
        const io::BvhDocument doc = io::readBvhFile(path);
        const core::Motion capture = firstSeconds(doc.motion, kSecondsPlayed);
        MountingOptions mounting;
        mounting.seed = ++seed;
        Impairments loss;
        loss.chunkLoss = 0.01;
        loss.seed = seed;
        const Recording r = record(doc.skeleton, capture, mounting, loss);
        ASSERT_TRUE(r.calibration.has_value());
        EXPECT_EQ(r.solvedFrames, capture.frameCount());
        EXPECT_EQ(r.counters.missingFrames, 0u) << "a frame loses all three chunks once in a million";
        EXPECT_GT(r.counters.incompleteFrames, 0u);
        EXPECT_GT(r.heldSamples, 0u);
        std::size_t staleFrames = 0;
        for (bool s : r.withStale) staleFrames += s ? 1 : 0;

        const core::ClinicalAnalysis source = analyse(doc.skeleton, capture);
        const core::ClinicalAnalysis recorded = analyse(makeSuitSkeleton(170.0), r.motion);
        ASSERT_EQ(recorded.angles.frameCount(), capture.frameCount());
        std::vector<bool> fresh(capture.frameCount()), held(capture.frameCount());
        ASSERT_FALSE(r.withStale[0] || r.withStale[1]) << "this seed loses no chunk in the first two frames";
        for (std::size_t f = 0; f < fresh.size(); ++f) fresh[f] = !r.withStale[f], held[f] = r.withStale[f];
        const Difference complete = compare(source.angles, recorded.angles, fresh);
        // A held frame is off by as much as its held segments moved since their last good sample (one frame,
        // two when a chunk was lost twice running): bounded by twice the fastest segment's turn over the two
        // frames before (both segments of a joint may be held).
        const core::PoseCache poses(doc.skeleton, capture);
        auto segmentFrame = [&](std::size_t f, const core::SegmentFrame& seg) {
            return poses.rotation(f, seg.joint) * seg.anatomical;
        };
        double worstHeld = 0.0, worstExcess = -1e9;
        for (std::size_t f = 2; f < capture.frameCount(); ++f) {
            if (!held[f]) continue;
            double step = 0.0;
            for (const core::SegmentFrame& seg : source.calibration.segments)
                if (seg.joint >= 0) {
                    const glm::dquat d = glm::conjugate(segmentFrame(f - 2, seg)) * segmentFrame(f, seg);
                    step = std::max(step, 2.0 * std::atan2(glm::length(glm::dvec3(d.x, d.y, d.z)), std::abs(d.w)) / kDegToRad);
                }
            std::vector<bool> one(capture.frameCount(), false);
            one[f] = true;
            const double error = compare(source.angles, recorded.angles, one).worstRotationDeg;
            worstHeld = std::max(worstHeld, error);
            worstExcess = std::max(worstExcess, error - (2.0 * step + kToleranceDeg));
        }
        std::printf("[ measured ] %s, 1%% chunk loss: %zu of %zu frames had stale sensors (%llu samples held); "
                    "complete frames within %.4f deg (rotation %.4f), held frames' joint rotations within %.3f deg\n",
                    path.filename().string().c_str(), staleFrames, capture.frameCount(),
                    static_cast<unsigned long long>(r.heldSamples), complete.worstAngleDeg,
                    complete.worstRotationDeg, worstHeld);
        EXPECT_GT(staleFrames, 0u);
        EXPECT_LE(complete.worstRotationDeg, kToleranceDeg);
        EXPECT_LE(complete.worstAngleDeg, kToleranceDeg);
        EXPECT_LE(worstExcess, 0.0) << "a held frame is off by more than its segments moved";
    }
}

// The same round trip through the recorder and the BVH file it writes, as `kinema record` and the program
// record: the file read back has the capture's frame count and clinical angles within the budget; with 1 %
// chunk loss the frame count stays and the frames with lost chunks are the ones flagged in the metadata.
TEST(SuitRoundTrip, TheRecordedBvhFileReproducesTheCaptureAndFlagsItsGaps) {
    const auto dir = test::scratchDir("SuitRoundTripRecorded");
    std::uint64_t seed = 200;
    for (const auto& path : test::realWalkingFiles()) {
        SCOPED_TRACE(path.filename().string());
        const io::BvhDocument doc = io::readBvhFile(path);
        const core::Motion capture = firstSeconds(doc.motion, kSecondsPlayed);
        const core::ClinicalAnalysis source = analyse(doc.skeleton, capture);
        for (double lossRate : {0.0, 0.01}) {
            SCOPED_TRACE(lossRate);
            MountingOptions mounting;
            mounting.seed = ++seed;
            Impairments loss;
            loss.chunkLoss = lossRate;
            loss.seed = seed;
            const std::filesystem::path out = dir / (path.stem().string() + (lossRate > 0 ? "-loss.bvh" : ".bvh"));
            std::filesystem::remove(out);
            std::unique_ptr<io::suit::SuitRecorder> recorder;
            const Recording r = record(doc.skeleton, capture, mounting, loss, &out, &recorder);
            ASSERT_TRUE(recorder);
            const io::BvhDocument recorded = io::readBvhFile(out);
            EXPECT_TRUE(recorded.warnings.empty());
            ASSERT_EQ(recorded.motion.frameCount(), capture.frameCount()) << "the frame count, exactly";
            EXPECT_EQ(recorded.declaredFrames, capture.frameCount());
            std::vector<bool> fresh(capture.frameCount());
            std::size_t staleFrames = 0;
            for (std::size_t f = 0; f < fresh.size(); ++f) fresh[f] = !r.withStale[f], staleFrames += r.withStale[f];
            // The frames flagged "incomplete" are exactly those that arrived with a lost chunk.
            std::size_t flagged = 0;
            for (const auto& [first, last] : recorder->flagged(io::suit::RowFlag::Incomplete))
                for (std::size_t f = first; f <= last; ++f) {
                    ++flagged;
                    EXPECT_TRUE(r.withStale[f]) << "row " << f;
                }
            EXPECT_EQ(flagged, staleFrames);
            if (lossRate > 0) {
                EXPECT_GT(flagged, 0u);
            }
            const core::ClinicalAnalysis fromFile = analyse(recorded.skeleton, recorded.motion);
            const Difference d = compare(source.angles, fromFile.angles, fresh);
            EXPECT_LE(d.worstRotationDeg, kToleranceDeg);
            EXPECT_LE(d.worstAngleDeg, kToleranceDeg);
            EXPECT_LE(d.worstScaledDeg, kToleranceDeg);
        }
    }
}
