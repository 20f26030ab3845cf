// Fit -> bake -> angles on the real walking captures: the baked motion's clinical angles reproduce the
// capture's within the fit tolerance, on every frame and DOF. Prints the figures of docs/curves.md.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/ClinicalAngles.h"
#include "core/CurveBake.h"
#include "core/MotionFit.h"
#include "io/Bvh.h"
#include "io/CurveSetFile.h"
#include "support/TestData.h"

namespace kinema {
namespace {

struct Figures {
    std::size_t curves = 0, keys = 0, maxKeys = 0, samples = 0;
    double worstRms = 0.0, worstMax = 0.0, worstRoundTrip = 0.0;
};

Figures fitBakeCheck(const std::filesystem::path& file, double tolerance) {
    const io::BvhDocument doc = io::readBvhFile(file);
    const core::Skeleton& s = doc.skeleton;
    const core::SegmentCalibration cal = core::calibrateSegments(s, core::findJointRoles(s));
    const core::ClinicalAngleSeries before =
        core::computeClinicalAngleSeries(cal, core::PoseCache(s, doc.motion), doc.motion.frameTimeSeconds());

    core::MotionFitOptions fo;
    fo.toleranceDeg = tolerance;
    fo.sourceFile = file.filename().string();
    const core::CurveSet set = core::fitClinicalAngles(before, fo);
    // Through the file format too: what `kinema fit` writes is what `kinema bake` reads.
    const core::CurveSet reread = io::parseCurveSet(io::serializeCurveSet(set), "fit.cset");

    const core::Motion baked = core::bakeCurveSet(s, cal, reread, {}, &doc.motion);
    const core::ClinicalAngleSeries after =
        core::computeClinicalAngleSeries(cal, core::PoseCache(s, baked), baked.frameTimeSeconds());

    Figures fig;
    for (const core::CurveEntry& e : set.curves()) {
        ++fig.curves;
        fig.keys += e.curve.size();
        fig.maxKeys = std::max(fig.maxKeys, e.curve.size());
        fig.worstRms = std::max(fig.worstRms, e.fit->rmsDeg);
        fig.worstMax = std::max(fig.worstMax, e.fit->maxErrorDeg);
        fig.samples = e.fit->sampleCount;
        const core::DofId d = core::dofsOfEntry(e.joint, e.side, e.dof).front();
        for (std::size_t f = 0; f < after.frameCount(); ++f) {
            const double err = std::abs(after.value(f, d) - before.value(f, d));
            fig.worstRoundTrip = std::max(fig.worstRoundTrip, err);
            if (err > tolerance + 1e-6) {
                ADD_FAILURE() << file.filename() << " " << core::columnName(d) << " frame " << f
                              << ": captured " << before.value(f, d) << ", baked " << after.value(f, d)
                              << ", curve " << e.curve.evaluate(double(f) * baked.frameTimeSeconds())
                              << " (fit max error " << e.fit->maxErrorDeg << " at " << e.fit->maxErrorTime
                              << " s)";
                return fig;
            }
        }
    }
    // Channels of joints the set does not drive are the capture's, bit for bit (the root, spine, ...).
    std::vector<bool> driven(static_cast<std::size_t>(s.channelCount()), false);
    for (core::ClinicalJoint j : core::kAllClinicalJoints)
        for (core::Side side : core::kBothSides)
            if (const int cj = core::channelJoint(cal, j, side); cj >= 0)
                for (int c : s.joint(cj).rotationColumn)
                    if (c >= 0) driven[static_cast<std::size_t>(c)] = true;
    for (std::size_t c = 0; c < driven.size(); ++c)
        if (!driven[c])
            for (std::size_t f = 0; f < baked.frameCount(); ++f)
                if (baked.value(f, c) != doc.motion.value(f, c)) {
                    ADD_FAILURE() << file.filename() << ": channel " << c
                                  << " of an undriven joint changed at frame " << f;
                    return fig;
                }
    return fig;
}

TEST(FitBakeReal, WalkingFilesRoundTripWithinTolerance) {
    const std::vector<std::filesystem::path> files = test::realWalkingFiles();
    ASSERT_FALSE(files.empty());
    std::printf(
        "| file | frames | curves | keys per curve (mean / max) | worst RMS | worst max error | "
        "fit->bake->angles worst |\n");
    for (const auto& file : files) {
        const Figures fig = fitBakeCheck(file, 0.5);
        EXPECT_EQ(fig.curves, 30u) << file;
        EXPECT_LE(fig.worstMax, 0.5 + 1e-9) << file;
        EXPECT_LE(fig.worstRoundTrip, 0.5 + 1e-6) << file;
        std::printf("| %s | %zu | %zu | %.1f / %zu | %.3f | %.3f | %.3f |\n",
                    file.filename().string().c_str(), fig.samples, fig.curves,
                    fig.curves ? double(fig.keys) / double(fig.curves) : 0.0, fig.maxKeys, fig.worstRms,
                    fig.worstMax, fig.worstRoundTrip);
    }
}

TEST(FitBakeReal, TighterToleranceHoldsToo) {
    const Figures fig = fitBakeCheck(test::realWalkingFiles().front(), 0.1);
    EXPECT_LE(fig.worstRoundTrip, 0.1 + 1e-6);
}

}  // namespace
}  // namespace kinema
