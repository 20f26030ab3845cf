#pragma once
// A BVH file with its roles, calibration and clinical angles: what `angles` and `analyze` both start from.

#include <ostream>
#include <string>

#include "core/ClinicalAngles.h"
#include "core/ForwardKinematics.h"
#include "io/Bvh.h"

namespace kinema::cli::detail {

/// A BVH file with its roles, calibration and clinical angles (shared by `angles` and `analyze`).
struct AngleInput {
    io::BvhDocument doc;
    core::SegmentCalibration calibration;
    core::PoseCache poses;  ///< world transforms of every frame
    core::ClinicalAngleSeries series;
};

/// Reads `file`, finds joint roles (completed by the JSON `mapping` file when not empty), calibrates the
/// segments (zero at `referenceFrame` when >= 0, else the rest pose) and computes the clinical angles;
/// warnings go to `err`. Throws kinema::Error on bad input.
AngleInput loadAngleInput(const std::string& file, const std::string& mapping, long referenceFrame,
                          std::ostream& err);

}  // namespace kinema::cli::detail
