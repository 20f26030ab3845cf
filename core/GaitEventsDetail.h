#pragma once
// Internals of the gait events shared with the cycles' parameters (core/GaitEvents.cpp, GaitCycles.cpp):
// the feet's points, the leg length and the walking direction of every frame. Not a public API.

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "core/ForwardKinematics.h"
#include "core/SegmentFrames.h"

namespace kinema::core::detail {

/// The joints gait events use, from the calibration's roles; -1 where missing.
struct GaitJoints {
    int pelvis = -1;
    int hip[2] = {-1, -1};
    int ankle[2] = {-1, -1};  ///< the heel's stand-in
    int toe[2] = {-1, -1};    ///< toe joint, else the ankle's End Site, else the ankle
    bool hasToes = false;
    bool hasFeet() const { return ankle[0] >= 0 && ankle[1] >= 0; }
};
GaitJoints gaitJoints(const Skeleton& skeleton, const SegmentCalibration& calibration);

/// World up of the file (unit): the calibration's vertical, else +Y.
glm::dvec3 worldUp(const SegmentCalibration& calibration);

/// Hip-to-ankle distance (file units), median over up to 512 frames and both sides; pelvis-to-ankle when
/// the hips are missing. 0 without feet.
double legLength(const PoseCache& poses, const GaitJoints& joints);

/// The pelvis's horizontal velocity averaged over `windowSeconds` centred on each frame (file units per
/// second), one per frame.
std::vector<glm::dvec3> pelvisVelocity(const PoseCache& poses, int pelvis, const glm::dvec3& up,
                                       double frameTimeSeconds, double windowSeconds);

/// Unit horizontal walking directions from pelvisVelocity; where the pelvis hardly moves (below
/// `minSpeed`), the nearest frame's direction that moves (+forward of the body when none does).
std::vector<glm::dvec3> walkingDirectionsOf(const std::vector<glm::dvec3>& velocity, double minSpeed,
                                            const glm::dvec3& fallback);

}  // namespace kinema::core::detail
