// Clinical angles on the real walking captures: the curves must look like walking.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/ClinicalAngles.h"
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

Curves load(const std::filesystem::path& p) {
    Curves c{io::readBvhFile(p), {}, {}};
    c.cal = core::calibrateSegments(c.doc.skeleton, core::findJointRoles(c.doc.skeleton));
    c.series = core::computeClinicalAngleSeries(c.cal, core::PoseCache(c.doc.skeleton, c.doc.motion),
                                                c.doc.motion.frameTimeSeconds());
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
