// Gait events of the demo gaits (core/GaitSynthesis.h: the right side half a cycle after the left, a known
// cycle length), also re-expressed in other units, with another up axis, another walking direction and at
// other frame rates: the same events in seconds.

#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "core/ClinicalAnalysis.h"
#include "core/GaitCycles.h"
#include "core/GaitEvents.h"
#include "core/GaitSynthesis.h"
#include "core/Rotation.h"
#include "io/DemoGaits.h"

using namespace kinema;
using core::GaitEventKind;
using core::Side;

namespace {

constexpr double kCycleSeconds = 1.1;

// The root's rotation and position channels turned by `q` and scaled by `scale` (positions only), so the
// whole figure moves in another frame and unit; the offsets scaled too.
core::SynthesizedGait transformed(core::SynthesizedGait g, const glm::dquat& q, double scale) {
    std::vector<core::Joint> joints;
    for (int j = 0; j < g.skeleton.jointCount(); ++j) {
        core::Joint joint = g.skeleton.joint(j);
        joint.offset *= scale;
        joints.push_back(joint);
    }
    g.skeleton = core::Skeleton(joints);
    const core::Joint& root = g.skeleton.joint(0);
    for (std::size_t f = 0; f < g.motion.frameCount(); ++f) {
        double* row = g.motion.frame(f);
        glm::dvec3 p;
        for (int a = 0; a < 3; ++a) p[a] = row[root.positionColumn[static_cast<std::size_t>(a)]];
        p = q * (p * scale);
        for (int a = 0; a < 3; ++a) row[root.positionColumn[static_cast<std::size_t>(a)]] = p[a];
        glm::dvec3 e;
        for (int k = 0; k < 3; ++k) e[k] = row[root.rotationColumn[static_cast<std::size_t>(k)]];
        const glm::dmat3 m = glm::mat3_cast(q) * core::eulerToMatrix(*root.rotationOrder, e);
        e = core::matrixToEulerNear(*root.rotationOrder, m, e);
        for (int k = 0; k < 3; ++k) row[root.rotationColumn[static_cast<std::size_t>(k)]] = e[k];
    }
    return g;
}

struct Result {
    core::GaitEventDetection detection;
    std::vector<core::GaitCycle> cycles;
    std::vector<core::GaitParameter> parameters;
};

Result analyse(const core::SynthesizedGait& g, bool fromMotion, double metresPerUnit) {
    const core::PoseCache poses(g.skeleton, g.motion);
    const auto roles = core::findRoles(g.skeleton, poses).roles;
    core::MotionCalibrationOptions mo;
    mo.frameTimeSeconds = g.motion.frameTimeSeconds();
    const core::SegmentCalibration cal = fromMotion ? core::calibrateFromMotion(g.skeleton, roles, poses, mo)
                                                    : core::calibrate(g.skeleton, g.motion, poses, roles);
    core::GaitEventOptions o;
    o.frameTimeSeconds = g.motion.frameTimeSeconds();
    Result r;
    r.detection = core::detectGaitEvents(g.skeleton, poses, cal, o);
    r.cycles = core::cyclesFromEvents(r.detection.events, r.detection.excluded);
    r.parameters = core::spatioTemporalParameters(g.skeleton, poses, cal, r.cycles, o.frameTimeSeconds, metresPerUnit);
    return r;
}

double parameter(const Result& r, const std::string& id) {
    for (const auto& p : r.parameters)
        if (p.id == id) return p.both;
    return NAN;
}

// The demo figure's stance foot stays planted (core::applyWalkingRoot), its heel lands at 0 % of the cycle
// (the right at 50 %), but in double support the new foot carries the body and the trailing toe slides
// forward on the floor, so its foot off shows at about 49 %, not at the curve set's 60 %. What is checked is
// what the construction guarantees: the foot strikes at 0 % and 50 % within a frame (or 8 ms), every cycle alike
// (each event at the same phase in every cycle, within 1.5 frames, away from the clip's first and last 0.6 s
// where the pelvis speed's averaging window is cut), the right side half a cycle after the left, and the
// cadence.
void expectPeriodicEvents(const Result& r, double frameTime, int cycles, const std::string& what) {
    SCOPED_TRACE(what);
    std::string all;
    for (const auto& e : r.detection.events)
        all += " " + std::string(core::toString(e.side)).substr(0, 1) + std::string(core::toString(e.kind)).substr(5) +
               "@" + std::to_string(e.frame * frameTime);
    SCOPED_TRACE(all);
    EXPECT_NE(r.detection.locomotion, core::Locomotion::None);
    double phase[2][2] = {{NAN, NAN}, {NAN, NAN}};
    const double end = static_cast<double>(cycles) * kCycleSeconds;
    for (const core::GaitEvent& e : r.detection.events) {
        const double t = e.frame * frameTime;
        if (t < 0.6 || t > end - 0.6) continue;
        const double p = std::fmod(t, kCycleSeconds);
        if (e.kind == GaitEventKind::FootStrike) {  // the left heel lands at 0 %, the right at 50 %
            const double expected = e.side == Side::Left ? 0.0 : 0.5 * kCycleSeconds;
            const double d0 = std::abs(p - expected);
            EXPECT_LE(std::min(d0, kCycleSeconds - d0), std::max(frameTime, 0.008)) << core::toString(e.side) << " strike";
        }
        double& ref = phase[static_cast<int>(e.side)][static_cast<int>(e.kind)];
        if (std::isnan(ref)) ref = p;
        const double d = std::abs(p - ref);
        EXPECT_LE(std::min(d, kCycleSeconds - d), 1.5 * frameTime)
            << core::toString(e.side) << " " << core::toString(e.kind);
    }
    for (int k = 0; k < 2; ++k) {
        const double d = std::fmod(phase[1][k] - phase[0][k] + 2.0 * kCycleSeconds, kCycleSeconds);
        EXPECT_NEAR(d, 0.5 * kCycleSeconds, frameTime + 1e-9) << "kind " << k;
    }
    ASSERT_GE(r.cycles.size(), static_cast<std::size_t>(2 * (cycles - 2)));
    // Cadence exact within 1 %: two steps per cycle.
    EXPECT_NEAR(parameter(r, "cadence"), 120.0 / kCycleSeconds, 0.01 * 120.0 / kCycleSeconds);
}

}  // namespace

TEST(GaitSynthetic, NormalDemoEventsRepeatEveryCycleAtEveryFrameRate) {
    const core::CurveSet set = io::loadDemoCurveSet("normal");
    double strike = NAN;
    for (double fps : {30.0, 60.0, 120.0, 240.0}) {
        const core::SynthesizedGait g = core::synthesizeGait(set, 6, fps, kCycleSeconds);
        const Result r = analyse(g, false, 0.01);
        expectPeriodicEvents(r, 1.0 / fps, 6, "normal at " + std::to_string(fps) + " fps");
        // The same left foot strike in seconds at every rate (within a frame of the coarsest, 30 fps).
        for (const auto& e : r.detection.events)
            if (e.side == Side::Left && e.kind == GaitEventKind::FootStrike) {
                const double t = std::fmod(e.frame / fps, kCycleSeconds);
                if (std::isnan(strike)) strike = t;
                const double d = std::abs(t - strike);  // on the circle of the cycle
                EXPECT_LE(std::min(d, kCycleSeconds - d), 1.0 / 30.0) << fps << " fps";
            }
    }
}

TEST(GaitSynthetic, SameEventsInOtherUnitsAxesAndDirections) {
    const core::CurveSet set = io::loadDemoCurveSet("normal");
    const core::SynthesizedGait g = core::synthesizeGait(set, 6, 100.0, kCycleSeconds);
    const Result base = analyse(g, false, 0.01);
    struct Variant {
        const char* name;
        glm::dquat q;
        double scale;
    };
    const glm::dquat zUp = glm::angleAxis(glm::radians(90.0), glm::dvec3(1.0, 0.0, 0.0));
    const glm::dquat turned = glm::angleAxis(glm::radians(-127.0), glm::dvec3(0.0, 1.0, 0.0));
    for (const Variant& v : {Variant{"millimetres", glm::dquat(1, 0, 0, 0), 10.0},
                             Variant{"inches", glm::dquat(1, 0, 0, 0), 1.0 / 2.54},
                             Variant{"metres, Z up", zUp, 0.01},
                             Variant{"walking at -127 degrees", turned, 1.0},
                             Variant{"Z up and turned, CMU units", zUp * glm::angleAxis(glm::radians(33.0), glm::dvec3(0, 1, 0)), 1.0 / 5.64}}) {
        const core::SynthesizedGait t = transformed(g, v.q, v.scale);
        const Result r = analyse(t, true, 0.01 / v.scale);
        expectPeriodicEvents(r, 0.01, 6, v.name);
        ASSERT_EQ(r.detection.events.size(), base.detection.events.size()) << v.name;
        for (std::size_t i = 0; i < r.detection.events.size(); ++i)
            EXPECT_NEAR(r.detection.events[i].frame, base.detection.events[i].frame, 1.0) << v.name;
        EXPECT_NEAR(parameter(r, "stride_length"), parameter(base, "stride_length"), 0.01) << v.name;
    }
}

TEST(GaitSynthetic, PathologicalDemosStillGiveTheirCycles) {
    for (const auto& info : io::demoGaits()) {
        SCOPED_TRACE(info.name);
        const core::SynthesizedGait g = core::synthesizeGait(io::loadDemoCurveSet(info.name), 5, 60.0, kCycleSeconds);
        const Result r = analyse(g, false, 0.01);
        EXPECT_NE(r.detection.locomotion, core::Locomotion::None);
        EXPECT_GE(r.cycles.size(), 4u);
        EXPECT_NEAR(parameter(r, "cadence"), 120.0 / kCycleSeconds, 0.03 * 120.0 / kCycleSeconds);
    }
}
