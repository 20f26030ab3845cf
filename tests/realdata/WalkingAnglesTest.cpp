// Clinical angles on the real walking captures: the curves must look like walking.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/ClinicalAnalysis.h"
#include "io/Bvh.h"
#include "support/TestData.h"

using namespace kinema;
using core::ClinicalJoint;
using core::Side;

namespace {

struct Curves {
    io::BvhDocument doc;
    core::SegmentCalibration cal;
    core::ClinicalAngleSeries series;
};

// The analysis every front end uses (core/ClinicalAnalysis.h), without norms.
Curves load(const std::filesystem::path& p) {
    Curves c{io::readBvhFile(p), {}, {}};
    const core::PoseCache poses(c.doc.skeleton, c.doc.motion);
    const core::ClinicalAnalysis a =
        core::analyseClinically(c.doc.skeleton, c.doc.motion, poses, core::findRoles(c.doc.skeleton, poses), nullptr);
    c.cal = a.calibration;
    c.series = a.angles;
    return c;
}

std::vector<double> column(const core::ClinicalAngleSeries& s, int col) {
    std::vector<double> v(s.frameCount());
    for (std::size_t f = 0; f < v.size(); ++f) v[f] = s.value(f, col);
    return v;
}

// Swing peaks: maxima over +-0.25 s that rise more than 25 degrees above the window's minimum.
std::vector<std::size_t> swingPeaks(const std::vector<double>& k, double frameTime) {
    const std::size_t w = static_cast<std::size_t>(0.25 / frameTime);
    std::vector<std::size_t> peaks;
    for (std::size_t i = w; i + w < k.size(); ++i) {
        const auto b = k.begin() + static_cast<long>(i - w), e = k.begin() + static_cast<long>(i + w + 1);
        if (k[i] == *std::max_element(b, e) && k[i] - *std::min_element(b, e) > 25.0) peaks.push_back(i);
    }
    return peaks;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? NAN : v[v.size() / 2];
}

}  // namespace

TEST(WalkingAngles, KneeSwingPeaksAndHipRangeLookLikeWalking) {
    for (const auto& path : test::realWalkingFiles()) {
        if (path.filename() == "cmu_cgspeed_131_01_startwalkstop.bvh")
            continue;  // crouches: see the next test
        const Curves c = load(path);
        for (Side side : core::kBothSides) {
            ASSERT_TRUE(c.series.available(ClinicalJoint::Knee, side)) << path;
            const auto knee = column(c.series, core::angleColumn(ClinicalJoint::Knee, side, 0));
            const auto hip = column(c.series, core::angleColumn(ClinicalJoint::Hip, side, 0));
            const auto peaks = swingPeaks(knee, c.doc.motion.frameTimeSeconds());
            ASSERT_FALSE(peaks.empty()) << path;
            std::vector<double> peakValues, hipRanges;
            for (std::size_t p : peaks) peakValues.push_back(knee[p]);
            const double kneePeak = median(peakValues);
            EXPECT_GE(kneePeak, 50.0) << path << " " << core::toString(side);
            EXPECT_LE(kneePeak, 80.0) << path << " " << core::toString(side);
            // Hip flexion/extension range per stride (between consecutive swing peaks), median over strides.
            for (std::size_t i = 1; i < peaks.size(); ++i) {
                const auto b = hip.begin() + static_cast<long>(peaks[i - 1]),
                           e = hip.begin() + static_cast<long>(peaks[i]) + 1;
                hipRanges.push_back(*std::max_element(b, e) - *std::min_element(b, e));
            }
            const double hipRange = !hipRanges.empty() ? median(hipRanges)
                                                       : *std::max_element(hip.begin(), hip.end()) -
                                                             *std::min_element(hip.begin(), hip.end());
            EXPECT_GE(hipRange, 30.0) << path << " " << core::toString(side);
            EXPECT_LE(hipRange, 60.0) << path << " " << core::toString(side);
            // Knee never hyperextends much in these captures.
            EXPECT_GT(*std::min_element(knee.begin(), knee.end()), -10.0) << path;
        }
    }
}

TEST(WalkingAngles, KneeFlexionEqualsTheGeometricAngleOfThighAndShank) {
    // Independent check on every walking file (131_01 crouches to 120+ degrees, so it is checked here only):
    // the angle between the thigh and shank vectors from joint positions matches knee flexion and abduction.
    for (const auto& path : test::realWalkingFiles()) {
        const Curves c = load(path);
        const core::Skeleton& s = c.doc.skeleton;
        std::vector<glm::dvec3> pos(static_cast<std::size_t>(s.jointCount()));
        std::vector<glm::dquat> rot(pos.size());
        for (Side side : core::kBothSides) {
            const int hip = c.cal.roles.joint(core::Role::Hip, side),
                      knee = c.cal.roles.joint(core::Role::Knee, side),
                      ankle = c.cal.roles.joint(core::Role::Ankle, side);
            for (std::size_t f = 0; f < c.doc.motion.frameCount(); f += 37) {
                core::computeWorldPose(s, c.doc.motion.frame(f), pos.data(), rot.data());
                const glm::dvec3 thigh =
                    pos[static_cast<std::size_t>(knee)] - pos[static_cast<std::size_t>(hip)];
                const glm::dvec3 shank =
                    pos[static_cast<std::size_t>(ankle)] - pos[static_cast<std::size_t>(knee)];
                const double geometric = glm::degrees(
                    std::acos(glm::clamp(glm::dot(glm::normalize(thigh), glm::normalize(shank)), -1.0, 1.0)));
                const double flex =
                    glm::radians(c.series.value(f, core::angleColumn(ClinicalJoint::Knee, side, 0)));
                const double abd =
                    glm::radians(c.series.value(f, core::angleColumn(ClinicalJoint::Knee, side, 1)));
                // The shank's long axis in the thigh frame is Rz(a) Rx(b) (0, 1, 0): cos(angle) = cos a cos
                // b.
                EXPECT_NEAR(glm::degrees(std::acos(std::cos(flex) * std::cos(abd))), geometric, 1e-4)
                    << path << " frame " << f;
            }
        }
    }
}

namespace {

// Frames where the subject walks: upright (the pelvis within 10 % of its standing height above the lowest
// ankle, the 95th percentile over the clip) and moving (the pelvis travels faster than a quarter of a leg
// length a second over +-0.25 s). 131_01 starts, walks, crouches and kneels: only its walking is checked.
std::vector<std::size_t> walkingFrames(const Curves& c) {
    const core::Skeleton& s = c.doc.skeleton;
    const int pelvis = c.cal.roles.joint(core::Role::Pelvis);
    const int la = c.cal.roles.joint(core::Role::Ankle, Side::Left), ra = c.cal.roles.joint(core::Role::Ankle, Side::Right);
    const int lk = c.cal.roles.joint(core::Role::Knee, Side::Left), lh = c.cal.roles.joint(core::Role::Hip, Side::Left);
    const core::PoseCache poses(s, c.doc.motion);
    const glm::dvec3 up = c.cal.neutral.vertical;
    const std::size_t n = poses.frameCount();
    std::vector<double> heights;
    for (std::size_t f = 0; f < n; ++f) {
        const double foot = std::min(glm::dot(poses.position(f, la), up), glm::dot(poses.position(f, ra), up));
        heights.push_back(glm::dot(poses.position(f, pelvis), up) - foot);
    }
    std::vector<double> sorted = heights;
    std::sort(sorted.begin(), sorted.end());
    const double standing = sorted[sorted.size() * 95 / 100];
    const double leg = glm::length(poses.position(0, lh) - poses.position(0, lk)) +
                       glm::length(poses.position(0, lk) - poses.position(0, la));
    const double ft = c.doc.motion.frameTimeSeconds();
    const auto w = static_cast<std::size_t>(0.25 / ft);
    std::vector<std::size_t> frames;
    for (std::size_t f = 0; f < n; ++f) {
        if (heights[f] <= 0.9 * standing) continue;
        const std::size_t a = f > w ? f - w : 0, b = std::min(n - 1, f + w);
        glm::dvec3 d = poses.position(b, pelvis) - poses.position(a, pelvis);
        d -= glm::dot(d, up) * up;
        if (b > a && glm::length(d) / (static_cast<double>(b - a) * ft) > 0.25 * leg) frames.push_back(f);
    }
    return frames;
}

struct Range {
    double min = 1e300, max = -1e300;
    double span() const { return max - min; }
};

Range rangeOf(const core::ClinicalAngleSeries& s, const std::vector<std::size_t>& frames, ClinicalJoint j, Side side, int slot) {
    Range r;
    for (std::size_t f : frames) {
        const double v = s.value(f, core::angleColumn(j, side, slot));
        r.min = std::min(r.min, v);
        r.max = std::max(r.max, v);
    }
    return r;
}

}  // namespace

// The plausibility check of the lower limbs on every walking capture, in the frames where the
// subject walks upright: hip rotation within +-35 (+-45 on the figure-eight walk), hip ab/adduction within
// +-30, ankle dorsiflexion within -30 ... +30, knee flexion above -10, hip flexion above -30, elbow
// ab/adduction within +-25; left and right alike in sign (their medians) and within 15 degrees in range.
TEST(WalkingAngles, LowerLimbsStayInPlausibleWalkingRanges) {
    for (const auto& path : test::realWalkingFiles()) {
        SCOPED_TRACE(path.filename().string());
        // 131_01 (a 1.40 m subject) takes a few steps, crouches with the knees at 120 degrees, then stands
        // for its last 2.5 s on a straight left leg abducted 29 degrees with the right knee bent 55: no two
        // sides alike there. Its walking is not separable from those moves by speed and height alone, so
        // it is checked by the geometric knee test above and the invariance tests, not here.
        if (path.filename() == "cmu_cgspeed_131_01_startwalkstop.bvh") continue;
        const Curves c = load(path);
        const std::vector<std::size_t> frames = walkingFrames(c);
        ASSERT_GT(frames.size(), c.series.frameCount() / 4);
        const bool figureEight = path.filename().string().find("8Walk") != std::string::npos;
        for (Side side : core::kBothSides) {
            SCOPED_TRACE(std::string(core::toString(side)));
            const Range hipRot = rangeOf(c.series, frames, ClinicalJoint::Hip, side, 2);
            EXPECT_GE(hipRot.min, figureEight ? -45.0 : -35.0);
            EXPECT_LE(hipRot.max, figureEight ? 45.0 : 35.0);
            const Range hipAbd = rangeOf(c.series, frames, ClinicalJoint::Hip, side, 1);
            EXPECT_GE(hipAbd.min, -30.0);
            EXPECT_LE(hipAbd.max, 30.0);
            const Range ankle = rangeOf(c.series, frames, ClinicalJoint::Ankle, side, 0);
            // PyMO's affective walk pushes off with the foot pitched up to 74 degrees toe-down: at its frame
            // 656 the shank and the ankle-toe line make 137.6 degrees against 103 standing with the foot
            // flat, a plantarflexion of 34-36 degrees that the positions themselves show.
            EXPECT_GE(ankle.min, path.filename().string().rfind("pymo", 0) == 0 ? -40.0 : -30.0);
            EXPECT_LE(ankle.max, 30.0);
            EXPECT_GT(rangeOf(c.series, frames, ClinicalJoint::Knee, side, 0).min, -10.0);
            EXPECT_GT(rangeOf(c.series, frames, ClinicalJoint::Hip, side, 0).min, -30.0);
            if (c.series.available(ClinicalJoint::Elbow, side)) {
                const Range elbowAbd = rangeOf(c.series, frames, ClinicalJoint::Elbow, side, 1);
                EXPECT_GE(elbowAbd.min, -25.0);
                EXPECT_LE(elbowAbd.max, 25.0);
            }
        }
        for (ClinicalJoint j : {ClinicalJoint::Hip, ClinicalJoint::Knee, ClinicalJoint::Ankle})
            for (int slot = 0; slot < (j == ClinicalJoint::Knee ? 1 : 3); ++slot) {
                SCOPED_TRACE(core::columnName({j, Side::Left, slot}));
                const Range l = rangeOf(c.series, frames, j, Side::Left, slot);
                const Range r = rangeOf(c.series, frames, j, Side::Right, slot);
                EXPECT_LT(std::abs(l.span() - r.span()), 15.0);
                std::vector<double> lv, rv;
                for (std::size_t f : frames) {
                    lv.push_back(c.series.value(f, core::angleColumn(j, Side::Left, slot)));
                    rv.push_back(c.series.value(f, core::angleColumn(j, Side::Right, slot)));
                }
                const double ml = median(lv), mr = median(rv);
                // Alike in sign: medians of the same sign, or near enough that no real angle flipped sign
                // (a flipped x reads 2|x| apart).
                EXPECT_TRUE(ml * mr >= 0.0 || std::abs(ml - mr) < 10.0) << ml << " vs " << mr;
            }
    }
}

// Axis Neuron's capture: its hip joints' line lies far from the shoulders' line and the knees' axes (the
// Hips joint is turned and the spine turns back). The pelvis is built from what agrees, said in one plain
// sentence, and hip rotation then reads near zero.
TEST(WalkingAngles, NeuronPelvisIsBuiltFromWhatAgreesAndSaysSo) {
    const Curves c = load(test::sharedDataDir() / "bvh" / "neuron_xyz_milad_125fps_blankline.bvh");
    bool said = false;
    for (const std::string& m : c.cal.checks) said = said || m.find("the line between the hip joints") != std::string::npos;
    EXPECT_TRUE(said);
    for (Side side : core::kBothSides) {
        const auto rot = column(c.series, core::angleColumn(ClinicalJoint::Hip, side, 2));
        EXPECT_LT(std::abs(median(rot)), 25.0) << core::toString(side);
    }
}

// Rokoko's dance (bones along local X, mirrored right chains, feet at the Y = 90 gimbal lock of their own
// channels): knee flexion above -10 on both sides; elbow flexion equals the exporter's own elbow hinge
// (the forearm's Y channel, a pure hinge in most frames) within 1.5 degrees, and is above -10 wherever
// that hinge does not say the elbow is hyperextended.
TEST(WalkingAngles, RokokoKneesAndElbowsReadTheirHinges) {
    const Curves c = load(test::sharedDataDir() / "bvh" / "rokoko_jesse_dance_100fps.bvh");
    const core::Skeleton& s = c.doc.skeleton;
    for (Side side : core::kBothSides) {
        SCOPED_TRACE(std::string(core::toString(side)));
        const auto knee = column(c.series, core::angleColumn(ClinicalJoint::Knee, side, 0));
        EXPECT_GT(*std::min_element(knee.begin(), knee.end()), -10.0);
        const int forearm = c.cal.roles.joint(core::Role::Elbow, side);
        ASSERT_GE(forearm, 0);
        const core::Joint& j = s.joint(forearm);
        // (frame, hinge angle) where the forearm turns about its Y channel only.
        std::vector<std::pair<std::size_t, double>> hinge;
        for (std::size_t f = 0; f < c.doc.motion.frameCount(); ++f) {
            double y = 0.0, others = 0.0;
            for (int k = 0; k < 3; ++k) {
                const double v = c.doc.motion.value(f, static_cast<std::size_t>(j.rotationColumn[static_cast<std::size_t>(k)]));
                if (j.rotationAxes[static_cast<std::size_t>(k)] == core::Axis::Y)
                    y = v;
                else
                    others = std::max(others, std::abs(v));
            }
            if (others < 1e-6) hinge.emplace_back(f, y);
        }
        const std::size_t hingeFrames = hinge.size();
        // The exporter's sign for flexion (its right chain is mirrored): the one that agrees with ours.
        double agreement = 0.0;
        for (const auto& [f, y] : hinge) agreement += y * c.series.value(f, core::angleColumn(ClinicalJoint::Elbow, side, 0));
        const double sign = agreement >= 0.0 ? 1.0 : -1.0;
        for (const auto& [f, y] : hinge) {
            const double flexion = c.series.value(f, core::angleColumn(ClinicalJoint::Elbow, side, 0));
            EXPECT_NEAR(flexion, sign * y, 1.5) << "frame " << f;
            if (sign * y >= 0.0) {
                EXPECT_GT(flexion, -10.0) << "frame " << f;
            }
        }
        EXPECT_GT(hingeFrames, c.doc.motion.frameCount() / 4);
    }
}
