#pragma once
// The ISB shoulder (humerus relative to thorax) angles of Wu et al. 2005: the Y-X-Y sequence, singular
// with the arm hanging (elevation 0) instead of at 90 degrees abduction like the Z-X-Y clinical angles.
// Offered beside the clinical angles for arm-raising tasks (docs/angles.md).

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/SegmentFrames.h"

namespace kinema::core {

/// Plane of elevation, elevation and axial rotation of the humerus in the thorax frame, degrees:
/// - plane of elevation: the direction the arm is raised in, 0 = abduction (frontal plane, lateral), +90 =
///   forward flexion, -90 = extension (atan2 of its anterior and lateral components);
/// - elevation: angle between the humerus and the thorax's downward axis, 0 (hanging) to 180;
/// - axial rotation: internal +, the sum of the first and third Y-X-Y angles (the humerus' rotation about
///   its long axis net of the plane), equal to the clinical internal rotation for pure abduction or flexion.
/// Both sides read alike (left mirrored). NaN when the shoulder is unavailable. `worldRotations` as in
/// PoseCache.
glm::dvec3 isbShoulderAngles(const SegmentCalibration& calibration, const glm::dquat* worldRotations,
                             Side side);

}  // namespace kinema::core
