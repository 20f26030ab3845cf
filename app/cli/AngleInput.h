#pragma once
// A BVH file with its roles, calibration and clinical angles: what `angles` and `analyze` both start from.

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/ClinicalAnalysis.h"
#include "core/ForwardKinematics.h"
#include "io/Bvh.h"

namespace kinema::cli::detail {

/// A BVH file with its clinical analysis (shared by `angles` and `analyze`).
struct AngleInput {
    io::BvhDocument doc;
    core::PoseCache poses;  ///< world transforms of every frame
    core::ClinicalAnalysis analysis;
    const core::SegmentCalibration& calibration() const { return analysis.calibration; }
    const core::ClinicalAngleSeries& series() const { return analysis.angles; }
};

/// Reads `file`, finds joint roles (completed by the JSON `mapping` file when not empty) and runs the
/// clinical analysis (core/ClinicalAnalysis.h; the deviation report when `norms` is given, zero at
/// `referenceFrame` when >= 0); the analysis's notes go to `err` as warnings. Throws kinema::Error on bad
/// input.
AngleInput loadAngleInput(const std::string& file, const std::string& mapping, long referenceFrame,
                          const core::NormSet* norms, core::ClinicalAnalysisOptions options, std::ostream& err);

/// The neutral as JSON: {"kind": "motion", "description": "...", "reference_frame": N or null}.
nlohmann::ordered_json neutralJson(const core::Neutral& neutral);

}  // namespace kinema::cli::detail
