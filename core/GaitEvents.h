#pragma once
// Gait events from kinematics alone (docs/gait.md): foot strike and foot off of each foot from the feet's
// motion relative to the pelvis along the walking direction (Zeni et al. 2008) and from the feet's height
// and speed, combined; turns, stops and standing detected and left out; running recognised.

#include <cstddef>
#include <string>
#include <vector>

#include "core/ForwardKinematics.h"
#include "core/Gait.h"
#include "core/SegmentFrames.h"
#include "core/Skeleton.h"

namespace kinema::core {

/// Options of detectGaitEvents.
struct GaitEventOptions {
    double frameTimeSeconds = 1.0 / 30.0;
    /// File units per metre is not needed: thresholds are relative to the leg length found in the motion.
    /// Frames turning faster than this (degrees per second of the walking direction) are left out: a turn
    /// at the end of a walkway (180 degrees in a second or two); walking along a curve (a figure of eight,
    /// 30-50 degrees per second) is kept.
    double maxTurnRateDegPerS = 60.0;
};

/// What detectGaitEvents found.
struct GaitEventDetection {
    std::vector<GaitEvent> events;    ///< sorted by frame
    std::vector<GaitSpan> excluded;   ///< turns, stops, standing (sorted, not overlapping)
    Locomotion locomotion = Locomotion::None;
    std::string method;               ///< one line: which signals were combined, e.g. for captions and JSON
    /// Plain sentences for the user, e.g. why no cycles were found ("no walking: the feet never leave the
    /// floor in turn", "the skeleton has no feet"), or what was left out.
    std::vector<std::string> messages;
};

/// Events of the motion in `poses` (the calibration gives the roles: pelvis, hips, ankles, toes; and the
/// vertical). Never throws: a clip without walking, a capture without feet, a single step give no events
/// and say why in `messages`.
GaitEventDetection detectGaitEvents(const Skeleton& skeleton, const PoseCache& poses,
                                    const SegmentCalibration& calibration, const GaitEventOptions& options = {});

}  // namespace kinema::core
