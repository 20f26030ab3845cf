#pragma once
// The one clinical analysis every front end calls (command line, desktop program, and the chart, report,
// gait and suit features): joint roles, the neutral, segment frames, clinical angles of every frame, the
// frames analysed, and the deviation from a norm set (docs/angles.md, docs/architecture.md).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/ClinicalAngles.h"
#include "core/DeviationAnalysis.h"
#include "core/ForwardKinematics.h"
#include "core/Gait.h"
#include "core/GaitBand.h"
#include "core/GaitEvents.h"
#include "core/JointRoles.h"
#include "core/NormSet.h"

namespace kinema::core {

/// The norm set used when none is chosen (AAOS: the one clinicians know).
inline constexpr const char* kDefaultNormSetId = "aaos";

/// What the analysis is asked to do.
struct ClinicalAnalysisOptions {
    /// Every joint reads zero at this frame (0-based) instead of the neutral found from the motion.
    std::optional<std::size_t> referenceFrame;
    /// Analyse leading reference-pose (T-pose) frames too.
    bool keepReferenceFrames = false;
    /// First analysed frame (0-based); default: the first after any leading reference pose.
    std::optional<std::size_t> firstFrame;
    /// One past the last analysed frame; default: the end.
    std::optional<std::size_t> lastFrame;
    /// The same range in seconds (the nearest frames; `toSeconds` inclusive), used where the frames are not
    /// given.
    std::optional<double> fromSeconds, toSeconds;
    /// Outside by at most this (degrees) is borderline.
    double borderlineMarginDeg = 5.0;
    /// Find the gait cycles too (they are always found when the norms are a gait norm, which judges them).
    bool findGaitCycles = false;
};

/// Roles from names, completed from the shape of the motion's middle frame when names fail.
JointRoleSearch findRoles(const Skeleton& skeleton, const PoseCache& poses);

/// The segment calibration for `roles`: by construction for Kinema's own skeleton, else from the motion
/// (calibrateFromMotion); zero at `referenceFrame` when given. Never throws.
SegmentCalibration calibrate(const Skeleton& skeleton, const Motion& motion, const PoseCache& poses,
                             const JointRoleMap& roles,
                             std::optional<std::size_t> referenceFrame = std::nullopt);

/// Everything the analysis found. Immutable once made; the angles can be recomputed for edited frames with
/// the same calibration (computeClinicalAngles).
struct ClinicalAnalysis {
    JointRoleSearch roles;  ///< how the roles were found (the calibration holds the ones used)
    SegmentCalibration calibration;
    ClinicalAngleSeries angles;
    std::size_t leadingReferenceFrames = 0;  ///< detected (whether or not excluded)
    ClinicalAnalysisOptions options;
    DeviationReport report;  ///< empty when made without norms
    /// The motion's gait events (core/GaitEvents.h) when asked for or judged (with why there are none), the
    /// cycles they make and the walking speed (m/s, NaN when unknown); `judgedBand`: the band the report is
    /// against when the norms are a gait norm (nearest to the walking speed). After an edit `gaitEvents` is
    /// dropped (the edited motion's events are found again by the gait analysis) while the cycles stay, as
    /// the report's frames do.
    std::optional<GaitEventDetection> gaitEvents;
    std::vector<GaitCycle> gaitCycles;
    double walkingSpeedMetresPerSecond = 0.0;
    double legLengthMetres = 0.0;  ///< thigh + shank (meanLegLength), for the bands' dimensionless speeds; 0: unknown
    std::optional<GaitBand> judgedBand;

    /// Sentences for the user, in this order: how roles were found, what is missing, the cross-checks,
    /// gimbal-lock warnings.
    std::vector<std::string> notes() const;
    /// "from the motion: knee axes from ...", "frame 12 ...", "Kinema's own skeleton ...".
    const std::string& neutralText() const { return calibration.neutral.description; }
    /// The deviation options this analysis used (range and margin).
    DeviationOptions deviationOptions() const;
};

/// The whole analysis with roles already chosen (findRoles, possibly completed by a mapping file); the
/// deviation report only when `norms` is given. Throws kinema::Error when the frame range is empty or the
/// reference frame is beyond the motion.
ClinicalAnalysis analyseClinically(const Skeleton& skeleton, const Motion& motion, const PoseCache& poses,
                                   const JointRoleSearch& roles, const NormSet* norms,
                                   const ClinicalAnalysisOptions& options = {});

/// The same analysis's deviation report against other norms (same frames and margin). A gait norm judges
/// the analysis's gait cycles against its band nearest to the walking speed (stored in `band` when given);
/// without cycles searched (ClinicalAnalysisOptions::findGaitCycles) its report is empty.
DeviationReport redoDeviations(const ClinicalAnalysis& analysis, const NormSet& norms,
                               std::optional<GaitBand>* band = nullptr);

}  // namespace kinema::core
