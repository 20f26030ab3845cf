#include "core/ClinicalAnalysis.h"

#include <cmath>

#include "core/Error.h"

namespace kinema::core {

JointRoleSearch findRoles(const Skeleton& skeleton, const PoseCache& poses) {
    if (poses.frameCount() == 0 || poses.jointCount() != skeleton.jointCount())
        return searchJointRoles(skeleton, nullptr);
    return searchJointRoles(skeleton, poses.positions(poses.frameCount() / 2));
}

SegmentCalibration calibrate(const Skeleton& skeleton, const Motion& motion, const PoseCache& poses,
                             const JointRoleMap& roles, std::optional<std::size_t> referenceFrame) {
    if (referenceFrame && *referenceFrame >= motion.frameCount())
        throw Error("reference frame " + std::to_string(*referenceFrame) + " is beyond the last frame (" +
                    std::to_string(motion.frameCount()) + " frames)");
    if (isKinemaSkeleton(skeleton)) {
        SegmentCalibration cal =
            referenceFrame ? calibrateSegments(skeleton, roles, motion.frame(*referenceFrame), referenceFrame)
                           : calibrateSegments(skeleton, roles);
        if (!referenceFrame) {
            cal.neutral.kind = Neutral::Kind::Construction;
            cal.neutral.description =
                "Kinema's own skeleton: its standing rest pose is the neutral by construction";
        }
        return cal;
    }
    MotionCalibrationOptions opt;
    opt.frameTimeSeconds = motion.frameTimeSeconds();
    opt.referenceFrame = referenceFrame;
    return calibrateFromMotion(skeleton, roles, poses, opt);
}

std::vector<std::string> ClinicalAnalysis::notes() const {
    std::vector<std::string> out = roles.messages;
    out.insert(out.end(), calibration.messages.begin(), calibration.messages.end());
    out.insert(out.end(), calibration.checks.begin(), calibration.checks.end());
    for (ClinicalJoint j : kAllClinicalJoints)
        for (Side side : kBothSides)
            if (const std::size_t n = angles.singularFrames(j, side))
                out.push_back(std::string(toString(j)) + " " + std::string(toString(side)) + ": " +
                              std::to_string(n) + " frames within " +
                              std::to_string(static_cast<int>(kSingularityMarginDeg)) +
                              " deg of the Z-X-Y gimbal lock (abduction near +-90): flexion and rotation are "
                              "unreliable there (kinema angles --shoulder-isb gives the ISB Y-X-Y shoulder "
                              "angles)");
    return out;
}

DeviationOptions ClinicalAnalysis::deviationOptions() const {
    DeviationOptions d;
    d.borderlineMarginDeg = options.borderlineMarginDeg;
    const double ft = angles.frameTimeSeconds();
    auto frameAt = [ft](double s) {
        return s <= 0.0 || !(ft > 0.0) ? std::size_t{0} : static_cast<std::size_t>(std::llround(s / ft));
    };
    d.firstFrame = options.firstFrame    ? *options.firstFrame
                   : options.fromSeconds ? frameAt(*options.fromSeconds)
                                         : (options.keepReferenceFrames ? 0 : leadingReferenceFrames);
    if (options.lastFrame)
        d.lastFrame = *options.lastFrame;
    else if (options.toSeconds)
        d.lastFrame = frameAt(*options.toSeconds) + 1;
    return d;
}

ClinicalAnalysis analyseClinically(const Skeleton& skeleton, const Motion& motion, const PoseCache& poses,
                                   const JointRoleSearch& roles, const NormSet* norms,
                                   const ClinicalAnalysisOptions& options) {
    ClinicalAnalysis a;
    a.roles = roles;
    a.options = options;
    a.calibration = calibrate(skeleton, motion, poses, roles.roles, options.referenceFrame);
    a.angles = computeClinicalAngleSeries(a.calibration, poses, motion.frameTimeSeconds());
    a.leadingReferenceFrames = countLeadingReferenceFrames(skeleton, motion);
    if (norms) a.report = analyzeDeviations(a.angles, *norms, a.deviationOptions());
    return a;
}

DeviationReport redoDeviations(const ClinicalAnalysis& analysis, const NormSet& norms) {
    return analyzeDeviations(analysis.angles, norms, analysis.deviationOptions());
}

}  // namespace kinema::core
