// Clinical angles depend on the motion, not on how an exporter built its skeleton: every real capture
// re-expressed with other per-joint rest orientations (seeded random ones, and Maya/MotionBuilder-style
// bones along local X with mirrored right chains) gives the same world positions, the same clinical
// angles on every frame, the same neutral and the same units guess. A mirrored capture is recognised.

#include <gtest/gtest.h>

#include <cmath>

#include "core/ClinicalAnalysis.h"
#include "core/SkeletonMetrics.h"
#include "io/Bvh.h"
#include "support/Reparameterise.h"
#include "support/TestData.h"

using namespace kinema;

namespace {

struct Analysed {
    core::PoseCache poses;
    core::SegmentCalibration calibration;
    core::ClinicalAngleSeries angles;
};

Analysed analyse(const core::Skeleton& s, const core::Motion& m) {
    Analysed a;
    a.poses = core::PoseCache(s, m);
    a.calibration = core::calibrate(s, m, a.poses, core::findRoles(s, a.poses).roles);
    a.angles = core::computeClinicalAngleSeries(a.calibration, a.poses, m.frameTimeSeconds());
    return a;
}

// Largest world-position difference over all joints and frames.
double maxPositionDifference(const core::PoseCache& a, const core::PoseCache& b) {
    double worst = 0.0;
    for (std::size_t f = 0; f < a.frameCount(); ++f)
        for (int j = 0; j < a.jointCount(); ++j)
            worst = std::max(worst, glm::length(a.position(f, j) - b.position(f, j)));
    return worst;
}

void expectSameAngles(const Analysed& a, const Analysed& b, const std::string& what) {
    ASSERT_EQ(a.angles.frameCount(), b.angles.frameCount());
    std::size_t compared = 0;
    for (int c = 0; c < core::kAngleColumnCount; ++c) {
        const core::DofId d = core::dofOfColumn(c);
        ASSERT_EQ(a.angles.available(d.joint, d.side), b.angles.available(d.joint, d.side))
            << what << " " << core::columnName(d);
        if (!a.angles.available(d.joint, d.side)) continue;
        double worst = 0.0;
        std::size_t worstFrame = 0;
        for (std::size_t f = 0; f < a.angles.frameCount(); ++f) {
            const double diff = std::abs(a.angles.value(f, c) - b.angles.value(f, c));
            if (!(diff <= worst)) worst = diff, worstFrame = f;
        }
        EXPECT_LT(worst, 0.01) << what << " " << core::columnName(d) << " frame " << worstFrame << ": "
                               << a.angles.value(worstFrame, c) << " vs " << b.angles.value(worstFrame, c);
        ++compared;
    }
    EXPECT_GT(compared, 0u) << what << ": no clinical angle was computed";
}

class AngleInvariance : public ::testing::TestWithParam<std::string> {};

TEST_P(AngleInvariance, OtherRestOrientationsGiveTheSameAngles) {
    const io::BvhDocument doc = io::readBvhFile(test::sharedDataDir() / "bvh" / GetParam());
    const Analysed original = analyse(doc.skeleton, doc.motion);
    const core::HeightEstimate height = core::estimateHeight(doc.skeleton, doc.motion);
    ASSERT_GT(height.heightFileUnits, 0.0);
    EXPECT_EQ(original.calibration.neutral.kind, core::Neutral::Kind::Motion);

    struct Variant {
        std::string name;
        std::vector<glm::dquat> rest;
    };
    const std::vector<Variant> variants = {
        {"random rest rotations (seed 11)", test::randomRestRotations(doc.skeleton, 11)},
        {"Maya-style bones along X", test::mayaStyleRestRotations(doc.skeleton)}};
    for (const Variant& v : variants) {
        SCOPED_TRACE(v.name);
        const test::Reexpressed r = test::withRestRotations(doc.skeleton, doc.motion, v.rest);
        ASSERT_NE(r.motion, doc.motion) << "the re-expression changed no channel";
        const Analysed other = analyse(r.skeleton, r.motion);
        EXPECT_LT(maxPositionDifference(original.poses, other.poses), 1e-9 * height.heightFileUnits);
        expectSameAngles(original, other, v.name);
        EXPECT_EQ(other.calibration.neutral.description, original.calibration.neutral.description);
        EXPECT_EQ(other.calibration.checks, original.calibration.checks);
        EXPECT_EQ(other.calibration.sidesSwapped, original.calibration.sidesSwapped);
        const core::HeightEstimate h = core::estimateHeight(r.skeleton, r.motion);
        EXPECT_EQ(h.unit, height.unit);
        EXPECT_NEAR(h.heightFileUnits, height.heightFileUnits, 1e-9 * height.heightFileUnits);
    }
}

INSTANTIATE_TEST_SUITE_P(RealCaptures, AngleInvariance, ::testing::ValuesIn([] {
                             std::vector<std::string> names;
                             for (const auto& p : test::realBvhFiles())
                                 names.push_back(p.filename().string());
                             return names;
                         }()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string n = info.param.substr(0, info.param.find('.'));
                             for (char& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });

// A capture mirrored by negating one world axis (all positions and rotations) is a motion whose joints
// named left move on the body's right: the knees bend forward for the facing the names imply. It is said
// so, and the sides are exchanged, so that each side reads what the mirror image's anatomy says: the
// mirrored file's left is the original's right.
TEST(MirroredCapture, IsRecognisedAndReadsTheOtherSide) {
    for (const auto& path : test::realBvhFiles()) {
        SCOPED_TRACE(path.filename().string());
        const io::BvhDocument doc = io::readBvhFile(path);
        const Analysed original = analyse(doc.skeleton, doc.motion);
        ASSERT_FALSE(original.calibration.sidesSwapped);
        for (int axis : {0, 2}) {
            const test::Reexpressed m = test::mirrored(doc.skeleton, doc.motion, axis);
            const Analysed mirror = analyse(m.skeleton, m.motion);
            EXPECT_TRUE(mirror.calibration.sidesSwapped) << "axis " << axis;
            ASSERT_FALSE(mirror.calibration.checks.empty());
            EXPECT_NE(mirror.calibration.checks.front().find("mirrored"), std::string::npos);
            // Clinical angles read the same on a mirror image's other side.
            for (core::ClinicalJoint j :
                 {core::ClinicalJoint::Hip, core::ClinicalJoint::Knee, core::ClinicalJoint::Ankle})
                for (int slot = 0; slot < 3; ++slot) {
                    const int left = core::angleColumn(j, core::Side::Left, slot);
                    const int right = core::angleColumn(j, core::Side::Right, slot);
                    double worst = 0.0;
                    for (std::size_t f = 0; f < doc.motion.frameCount(); ++f)
                        worst = std::max(
                            worst, std::abs(mirror.angles.value(f, left) - original.angles.value(f, right)));
                    EXPECT_LT(worst, 0.01) << core::toString(j) << " slot " << slot << " axis " << axis;
                }
        }
    }
}

}  // namespace

namespace {

// The inverse (clinical angles -> channels, used by the joint editor and by editing curves on a capture)
// round-trips on the frames calibrated from the motion, in the Maya-style layout too.
TEST(InverseOnMotionCalibration, ClinicalAnglesComeBackWithinAMicroDegree) {
    for (const char* name : {"pymo_AV_8Walk_Meredith_xyz.bvh", "neuron_xyz_milad_125fps_blankline.bvh",
                             "rokoko_jesse_dance_100fps.bvh"}) {
        SCOPED_TRACE(name);
        const io::BvhDocument doc = io::readBvhFile(test::sharedDataDir() / "bvh" / name);
        const test::Reexpressed maya =
            test::withRestRotations(doc.skeleton, doc.motion, test::mayaStyleRestRotations(doc.skeleton));
        for (const test::Reexpressed& d : {test::Reexpressed{doc.skeleton, doc.motion}, maya}) {
            const Analysed a = analyse(d.skeleton, d.motion);
            std::vector<glm::dvec3> pos(static_cast<std::size_t>(d.skeleton.jointCount()));
            std::vector<glm::dquat> rot(pos.size());
            std::vector<double> out(core::kAngleColumnCount);
            for (std::size_t f = 0; f < d.motion.frameCount(); f += d.motion.frameCount() / 7) {
                for (core::ClinicalJoint j : core::kAllClinicalJoints)
                    for (core::Side side : core::kBothSides) {
                        if (!a.calibration.isAvailable(j, side)) continue;
                        if (!d.skeleton.joint(core::channelJoint(a.calibration, j, side)).rotationOrder)
                            continue;
                        std::vector<double> row(d.motion.frame(f),
                                                d.motion.frame(f) + d.motion.channelCount());
                        const glm::dvec3 want(12.5, -7.25, 20.0);
                        core::setClinicalAngles(d.skeleton, a.calibration, row.data(), j, side, want);
                        core::computeWorldPose(d.skeleton, row.data(), pos.data(), rot.data());
                        core::computeClinicalAngles(a.calibration, rot.data(), nullptr, out.data());
                        for (int k = 0; k < 3; ++k)
                            EXPECT_NEAR(out[static_cast<std::size_t>(core::angleColumn(j, side, k))], want[k],
                                        1e-6)
                                << core::columnName({j, side, k}) << " frame " << f;
                    }
            }
        }
    }
}

}  // namespace
