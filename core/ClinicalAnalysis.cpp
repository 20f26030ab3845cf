#include "core/ClinicalAnalysis.h"

#include <cmath>
#include <limits>

#include "core/Error.h"
#include "core/GaitCycles.h"
#include "core/GaitDeviation.h"
#include "core/GaitEvents.h"
#include "core/GaitKinematics.h"
#include "core/SkeletonMetrics.h"
#include "core/Translate.h"

namespace kinema::core {

JointRoleSearch findRoles(const Skeleton& skeleton, const PoseCache& poses) {
    if (poses.frameCount() == 0 || poses.jointCount() != skeleton.jointCount())
        return searchJointRoles(skeleton, nullptr);
    return searchJointRoles(skeleton, poses.positions(poses.frameCount() / 2));
}

SegmentCalibration calibrate(const Skeleton& skeleton, const Motion& motion, const PoseCache& poses,
                             const JointRoleMap& roles, std::optional<std::size_t> referenceFrame) {
    if (referenceFrame && *referenceFrame >= motion.frameCount())
        throw Error(core::format(core::translate("kinema::core::ClinicalAnalysis",
                                                 "reference frame %1 is beyond the last frame (%2 frames)"),
                                 {std::to_string(*referenceFrame), std::to_string(motion.frameCount())}));
    if (isKinemaSkeleton(skeleton)) {
        SegmentCalibration cal =
            referenceFrame ? calibrateSegments(skeleton, roles, motion.frame(*referenceFrame), referenceFrame)
                           : calibrateSegments(skeleton, roles);
        if (!referenceFrame) {
            cal.neutral.kind = Neutral::Kind::Construction;
            cal.neutral.description = core::translate(
                "kinema::core::ClinicalAnalysis",
                "Kinema's own skeleton: its standing rest pose is the neutral by construction");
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
    if (judgedBand && gaitCycles.empty()) {
        std::string why;
        if (gaitEvents)
            for (const std::string& m : gaitEvents->messages) why += (why.empty() ? "" : "; ") + m;
        out.push_back(core::format(
            core::translate("kinema::core::ClinicalAnalysis", "nothing judged against the gait band: %1"),
            {why.empty() ? core::translate("kinema::core::ClinicalAnalysis", "no gait cycles found") : why}));
    }
    out.insert(out.end(), calibration.messages.begin(), calibration.messages.end());
    out.insert(out.end(), calibration.checks.begin(), calibration.checks.end());
    for (ClinicalJoint j : kAllClinicalJoints)
        for (Side side : kBothSides)
            if (const std::size_t n = angles.singularFrames(j, side))
                out.push_back(core::format(
                    core::translate("kinema::core::ClinicalAnalysis",
                                    "%1 %2: %3 frames within %4 deg of the Z-X-Y gimbal lock (abduction near "
                                    "+-90): flexion and rotation are unreliable there (kinema angles "
                                    "--shoulder-isb gives the ISB Y-X-Y shoulder angles)"),
                    {std::string(toString(j)), std::string(toString(side)), std::to_string(n),
                     std::to_string(static_cast<int>(kSingularityMarginDeg))}));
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
    if (options.findGaitCycles || (norms && norms->judgesAgainstGaitBand())) {
        GaitEventOptions eventOptions;
        eventOptions.frameTimeSeconds = motion.frameTimeSeconds();
        a.gaitEvents = detectGaitEvents(skeleton, poses, a.calibration, eventOptions);
        a.gaitCycles = cyclesFromEvents(a.gaitEvents->events, a.gaitEvents->excluded);
        a.walkingSpeedMetresPerSecond = std::numeric_limits<double>::quiet_NaN();
        const HeightEstimate height = estimateHeight(skeleton, motion);
        if (!a.gaitCycles.empty() && height.metresPerUnit > 0.0) {
            for (const GaitParameter& p : spatioTemporalParameters(skeleton, poses, a.calibration, a.gaitCycles,
                                                                   motion.frameTimeSeconds(), height.metresPerUnit))
                if (p.id == "walking_speed") a.walkingSpeedMetresPerSecond = p.both;
            a.legLengthMetres = meanLegLength(poses, a.calibration.roles) * height.metresPerUnit;
        }
    }
    if (norms) a.report = redoDeviations(a, *norms, &a.judgedBand);
    return a;
}

DeviationReport redoDeviations(const ClinicalAnalysis& analysis, const NormSet& norms, std::optional<GaitBand>* band) {
    if (!norms.judgesAgainstGaitBand()) {
        if (band) band->reset();
        return analyzeDeviations(analysis.angles, norms, analysis.deviationOptions());
    }
    const double speed = analysis.walkingSpeedMetresPerSecond;
    const GaitBand* chosen = norms.gaitBands->nearest(
        std::isfinite(speed) && speed > 0.0 ? std::optional<double>(speed) : std::nullopt,
        analysis.legLengthMetres > 0.0 ? std::optional<double>(analysis.legLengthMetres) : std::nullopt);
    if (band) *band = chosen ? std::optional<GaitBand>(*chosen) : std::nullopt;
    if (!chosen) {
        DeviationReport empty;
        empty.frameTimeSeconds = analysis.angles.frameTimeSeconds();
        return empty;
    }
    return analyzeDeviationsAgainstBand(analysis.angles, analysis.gaitCycles, *chosen, analysis.deviationOptions());
}

}  // namespace kinema::core
