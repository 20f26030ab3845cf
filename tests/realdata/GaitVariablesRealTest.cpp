// Gait variables of real walks (read in place from ../shared/data/bvh): in the frames where the subject
// walks straight (the pelvis moving faster than half a leg length a second, turning less than 30 deg/s), the
// Plug-in Gait variables must lie in the ranges normal walking has (pelvis within +-20, foot progression
// -30..+20, ...) and the walking direction must follow the path.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "core/ClinicalAnalysis.h"
#include "core/GaitKinematics.h"
#include "io/Bvh.h"
#include "support/TestData.h"

using namespace kinema;
using core::GaitVariable;
using core::Side;

namespace {

struct Range {
    GaitVariable variable;
    double lo, hi;
};

// Plausible ranges of healthy walking, degrees (Plug-in Gait signs; wider than the Schwartz bands' +-2 SD,
// as these are adults and affective walks captured with other markers or suits).
const std::vector<Range> kRanges = {
    {GaitVariable::PelvisTilt, -20, 20},     {GaitVariable::PelvisObliquity, -20, 20},
    {GaitVariable::PelvisRotation, -20, 20}, {GaitVariable::HipFlexion, -30, 60},
    {GaitVariable::HipAdduction, -25, 25},   {GaitVariable::HipRotation, -35, 35},
    {GaitVariable::KneeFlexion, -10, 85},    {GaitVariable::KneeAdduction, -30, 30},
    {GaitVariable::KneeRotation, -40, 40},   {GaitVariable::AnkleDorsiflexion, -40, 30},
    {GaitVariable::FootProgression, -30, 20}};

double percentile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace

TEST(GaitVariablesReal, WalksReadPlausibleRangesWhileWalking) {
    for (const char* name : {"pymo_AV_8Walk_Meredith_xyz.bvh", "xia_style_neutral_01_000.bvh",
                             "cmu_cgspeed_walk_motionbuilder_names.bvh"}) {
        SCOPED_TRACE(name);
        const io::BvhDocument doc = io::readBvhFile(test::sharedDataDir() / "bvh" / name);
        const core::PoseCache poses(doc.skeleton, doc.motion);
        const core::ClinicalAnalysis a = core::analyseClinically(
            doc.skeleton, doc.motion, poses, core::findRoles(doc.skeleton, poses), nullptr);
        const double dt = doc.motion.frameTimeSeconds();
        const auto dirs = core::walkingDirections(poses, a.calibration, dt);
        const core::GaitVariableSeries g = core::computeGaitVariables(a.angles, poses, a.calibration, dirs);
        // Walking frames: the pelvis's speed over +-0.5 s above half a leg length a second.
        const auto& roles = a.calibration.roles;
        const int pelvis = a.calibration.segment(core::Segment::Pelvis).joint;
        const int hip = roles.joint(core::Role::Hip, Side::Left),
                  knee = roles.joint(core::Role::Knee, Side::Left),
                  ankle = roles.joint(core::Role::Ankle, Side::Left);
        ASSERT_GE(pelvis, 0);
        ASSERT_GE(ankle, 0);
        const double leg = glm::length(poses.position(0, hip) - poses.position(0, knee)) +
                           glm::length(poses.position(0, knee) - poses.position(0, ankle));
        const glm::dvec3 up = a.calibration.neutral.vertical;
        const std::size_t n = poses.frameCount(), half = static_cast<std::size_t>(0.5 / dt);
        std::vector<std::size_t> walking;
        for (std::size_t f = half; f + half < n; ++f) {
            glm::dvec3 v =
                (poses.position(f + half, pelvis) - poses.position(f - half, pelvis)) / (2.0 * half * dt);
            v -= glm::dot(v, up) * up;
            // Straight: the walking direction turning by less than 30 degrees a second (as the events'
            // turns).
            const double turn =
                glm::degrees(std::acos(std::min(1.0, glm::dot(dirs[f - half / 2], dirs[f + half / 2])))) /
                (static_cast<double>(2 * (half / 2)) * dt);
            if (glm::length(v) > 0.5 * leg && turn < 30.0) {
                walking.push_back(f);
                // The direction is the path's.
                EXPECT_GT(glm::dot(dirs[f], glm::normalize(v)), std::cos(glm::radians(5.0))) << f;
            }
        }
        ASSERT_GT(static_cast<double>(walking.size()) * dt, 1.0) << "seconds of straight walking";
        for (const Range& r : kRanges)
            for (Side s : core::kBothSides) {
                std::vector<double> values;
                for (std::size_t f : walking) values.push_back(g.value(f, r.variable, s));
                const double lo = percentile(values, 0.01), hi = percentile(values, 0.99);
                std::cout << name << " " << core::toString(r.variable) << " " << core::toString(s) << ": "
                          << lo << " .. " << hi << "\n";
                EXPECT_GE(lo, r.lo) << core::toString(r.variable) << " " << core::toString(s);
                EXPECT_LE(hi, r.hi) << core::toString(r.variable) << " " << core::toString(s);
            }
    }
}
