// The Schwartz mapping, end to end: Kinema's default skeleton is posed frame by frame so that it walks the
// Free-speed means of the shipped Schwartz 2008 bands (the pelvis through the root's rotation, built from the
// physical meaning of tilt, obliquity and rotation; hip, knee and ankle through the clinical inverse with the
// band's Plug-in Gait values turned into Kinema's signs; foot progression through the ankle's internal
// rotation), walking forward. computeGaitVariables -> cycles normalised -> GVS must be below 0.5 degree
// for every mapped variable. The pelvis is one segment for both sides, and the band's left and right
// pelvis curves are not exact mirrors half a cycle apart: the walk follows one side's pelvis curves at a
// time, and that side's pelvis variables are checked.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "core/ClinicalAnalysis.h"
#include "core/CurveBake.h"
#include "core/DefaultSkeleton.h"
#include "core/GaitBand.h"
#include "core/GaitKinematics.h"
#include "core/GaitScores.h"
#include "core/Rotation.h"
#include "io/GaitBandFile.h"

using namespace kinema;
using core::ClinicalJoint;
using core::CycleCurve;
using core::GaitVariable;
using core::Side;

namespace {

constexpr int kFramesPerCycle = 120;  // not a multiple of 101: the curves are interpolated both ways
constexpr double kFps = 120.0;
constexpr int kCycles = 4;

glm::dmat3 rotationAbout(const glm::dvec3& axis, double deg) {
    return glm::mat3_cast(glm::angleAxis(glm::radians(deg), glm::normalize(axis)));
}

// Default skeleton: left +X, up +Y, forward +Z. Anterior tilt about the left axis, the left side up about
// the forward axis, the left side forward about the pelvis's up axis (a turn to the right).
glm::dmat3 pelvisPose(double tiltDeg, double leftUpDeg, double leftForwardDeg) {
    return rotationAbout({1, 0, 0}, tiltDeg) * rotationAbout({0, 0, 1}, leftUpDeg) *
           rotationAbout({0, 1, 0}, -leftForwardDeg);
}

struct SchwartzWalk {
    core::Skeleton skeleton = core::makeDefaultSkeleton();
    core::JointRoleMap roles = core::findJointRoles(skeleton);
    core::SegmentCalibration cal = core::calibrateSegments(skeleton, roles);
    const core::GaitBand& band;
    core::Motion motion;

    double mean(GaitVariable v, double percent) const {
        return core::cycleValueAt(band.curve(v)->mean, percent);
    }

    static double percentOf(std::size_t frame, Side side) {
        const double shift = side == Side::Left ? 0.0 : kFramesPerCycle / 2.0;
        return 100.0 * std::fmod(static_cast<double>(frame) - shift + kFramesPerCycle, kFramesPerCycle) /
               kFramesPerCycle;
    }

    // The foot progression of this row: the calibrated foot frame against the walking direction +Z
    // (core::footProgression, whose signs tests/core/GaitKinematicsTest.cpp checks on both sides).
    double measuredFootProgression(const std::vector<double>& row, Side side) const {
        std::vector<glm::dvec3> pos(static_cast<std::size_t>(skeleton.jointCount()));
        std::vector<glm::dquat> rot(pos.size());
        core::computeWorldPose(skeleton, row.data(), pos.data(), rot.data());
        const core::SegmentFrame& foot =
            cal.segment(side == Side::Left ? core::Segment::FootLeft : core::Segment::FootRight);
        return core::footProgression(
            glm::mat3_cast(rot[static_cast<std::size_t>(foot.joint)] * foot.anatomical), glm::dvec3(0, 0, 1),
            glm::dvec3(0, 1, 0), side);
    }

    SchwartzWalk(const core::GaitBand& b, Side pelvisSide) : band(b) {
        const std::size_t n = kCycles * kFramesPerCycle + 1;
        motion = core::Motion(n, static_cast<std::size_t>(skeleton.channelCount()), 1.0 / kFps);
        const core::Joint& root = skeleton.joint(0);
        // The pelvis frame of the rest pose leans back (its up runs to the thorax joint, 1 cm behind the
        // hips): the root turned forward by as much is the pelvis's neutral.
        const glm::dmat3 neutral = rotationAbout({1, 0, 0}, glm::degrees(std::atan2(-cal.up.z, cal.up.y)));
        for (std::size_t f = 0; f < n; ++f) {
            std::vector<double> row = core::restPoseRow(skeleton);
            const double pp = percentOf(f, pelvisSide), s = pelvisSide == Side::Left ? 1.0 : -1.0;
            const glm::dvec3 e = core::matrixToEuler(
                *root.rotationOrder,
                pelvisPose(mean(GaitVariable::PelvisTilt, pp), s * mean(GaitVariable::PelvisObliquity, pp),
                           s * mean(GaitVariable::PelvisRotation, pp)) *
                    neutral);
            for (int k = 0; k < 3; ++k)
                row[static_cast<std::size_t>(root.rotationColumn[static_cast<std::size_t>(k)])] = e[k];
            row[static_cast<std::size_t>(root.positionColumn[2])] =
                100.0 * static_cast<double>(f) / kFps;  // 1 m/s
            for (Side side : core::kBothSides) {
                const double p = percentOf(f, side);
                // Plug-in Gait -> Kinema: hip and knee abduction are minus the band's adduction.
                core::setClinicalAngles(
                    skeleton, cal, row.data(), ClinicalJoint::Hip, side,
                    {mean(GaitVariable::HipFlexion, p), -mean(GaitVariable::HipAdduction, p),
                     mean(GaitVariable::HipRotation, p)});
                core::setClinicalAngles(
                    skeleton, cal, row.data(), ClinicalJoint::Knee, side,
                    {mean(GaitVariable::KneeFlexion, p), -mean(GaitVariable::KneeAdduction, p),
                     mean(GaitVariable::KneeRotation, p)});
                // The ankle's internal rotation that gives the band's foot progression (secant steps).
                const double dorsi = mean(GaitVariable::AnkleDorsiflexion, p),
                             target = mean(GaitVariable::FootProgression, p);
                auto progressionAt = [&](double rotation) {
                    core::setClinicalAngles(skeleton, cal, row.data(), ClinicalJoint::Ankle, side,
                                            {dorsi, 0.0, rotation});
                    return measuredFootProgression(row, side);
                };
                double x = 0.0;
                for (int it = 0; it < 40; ++it) {
                    const double fx = progressionAt(x) - target;
                    if (std::abs(fx) < 1e-9) break;
                    const double slope = (progressionAt(x + 0.01) - target - fx) / 0.01;
                    x -= fx / (std::abs(slope) > 0.1 ? slope : 1.0);
                }
                progressionAt(x);
            }
            std::copy(row.begin(), row.end(), motion.frame(f));
        }
    }
};

// One cycle of a variable, linearly interpolated at 0..100 %.
CycleCurve normalise(const core::GaitVariableSeries& g, GaitVariable v, Side s, double start, double end) {
    CycleCurve c{};
    for (int p = 0; p < core::kCyclePoints; ++p) {
        const double x = start + (end - start) * p / 100.0;
        const auto i = static_cast<std::size_t>(std::floor(x));
        const double t = x - static_cast<double>(i);
        const double a = g.value(i, v, s);
        c[static_cast<std::size_t>(p)] = t == 0.0 ? a : a + t * (g.value(i + 1, v, s) - a);
    }
    return c;
}

bool isPelvis(GaitVariable v) {
    return v == GaitVariable::PelvisTilt || v == GaitVariable::PelvisObliquity ||
           v == GaitVariable::PelvisRotation;
}

}  // namespace

TEST(GaitSchwartzMapping, SyntheticWalkOfTheFreeMeansScoresBelowHalfADegree) {
    const core::GaitBandSet set = io::loadGaitBandSet("schwartz2008");
    const core::GaitBand* free = set.find("Free");
    ASSERT_TRUE(free);
    for (Side pelvisSide : core::kBothSides) {
        SCOPED_TRACE(pelvisSide == Side::Left ? "pelvis follows the left curves"
                                              : "pelvis follows the right curves");
        const SchwartzWalk walk(*free, pelvisSide);
        const core::PoseCache poses(walk.skeleton, walk.motion);
        const core::SegmentCalibration cal = core::calibrate(walk.skeleton, walk.motion, poses, walk.roles);
        ASSERT_EQ(cal.neutral.kind, core::Neutral::Kind::Construction);
        const double dt = walk.motion.frameTimeSeconds();
        const core::ClinicalAngleSeries angles = core::computeClinicalAngleSeries(cal, poses, dt);
        const core::GaitVariableSeries g =
            core::computeGaitVariables(angles, poses, cal, core::walkingDirections(poses, cal, dt));

        std::array<std::array<std::vector<CycleCurve>, core::kGaitVariableCount>, 2> curves;
        for (Side s : core::kBothSides) {
            const double shift = s == Side::Left ? 0.0 : kFramesPerCycle / 2.0;
            for (int k = 0; k < kCycles; ++k) {
                const double start = shift + k * kFramesPerCycle, end = start + kFramesPerCycle;
                if (end > static_cast<double>(g.frameCount - 1)) break;
                for (GaitVariable v : core::kAllGaitVariables)
                    curves[static_cast<std::size_t>(s)][static_cast<std::size_t>(v)].push_back(
                        normalise(g, v, s, start, end));
            }
        }
        // The largest GVS of each variable (what is left is the linear interpolation of the band's 1 % points
        // at 1.2 % frames and back): printed for docs/gait-bands.md.
        std::array<double, core::kGaitVariableCount> worst{};
        for (Side s : core::kBothSides)
            for (GaitVariable v : core::kAllGaitVariables) {
                const auto& cycles = curves[static_cast<std::size_t>(s)][static_cast<std::size_t>(v)];
                ASSERT_GE(cycles.size(), 3u);
                for (std::size_t k = 0; k < cycles.size(); ++k) {
                    const double gvs = core::gaitVariableScore(cycles[k], free->curve(v)->mean);
                    if (isPelvis(v) && s != pelvisSide) {
                        // The other side's pelvis reads the mirror of this side's, half a cycle later.
                        EXPECT_LT(gvs, 3.0) << core::toString(s) << " " << core::toString(v);
                        continue;
                    }
                    EXPECT_LT(gvs, 0.5) << core::toString(s) << " " << core::toString(v) << " cycle " << k;
                    worst[static_cast<std::size_t>(v)] = std::max(worst[static_cast<std::size_t>(v)], gvs);
                }
            }
        for (GaitVariable v : core::kAllGaitVariables)
            std::cout << "largest GVS of " << core::toString(v) << ": " << worst[static_cast<std::size_t>(v)]
                      << "\n";
        const core::GaitScores scores = core::computeGaitScores(curves, *free);
        ASSERT_FALSE(scores.refused);
        EXPECT_LT(scores.sides[static_cast<std::size_t>(pelvisSide)].meanGps, 0.5);
        for (double gvs : scores.sides[static_cast<std::size_t>(pelvisSide)].meanGvs) EXPECT_LT(gvs, 0.5);
    }
}
