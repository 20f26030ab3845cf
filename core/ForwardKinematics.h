#pragma once
// Forward kinematics: world transforms of every joint, for one frame or for all frames.
// World position of joint j: p_j = p_parent + R_parent_world * t_j, R_j_world = R_parent_world * R_j,
// where t_j is the OFFSET with any position channels replacing its components (see docs/architecture.md).

#include <cstddef>
#include <functional>
#include <memory>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/Motion.h"
#include "core/Skeleton.h"

namespace kinema::core {

/// Local rotation of `joint` for one frame row (degrees in the row), parent-from-child.
glm::dquat localRotation(const Joint& joint, const double* frameRow);
/// Local translation of `joint` for one frame row: OFFSET with position channels replacing components.
glm::dvec3 localTranslation(const Joint& joint, const double* frameRow);

/// World positions (file units) and world rotations (child-to-world) of every joint for one row.
/// `positions` and `rotations` must hold skeleton.jointCount() entries. frameRow may be null
/// for the rest pose (all channels zero, offsets as in the file).
void computeWorldPose(const Skeleton& skeleton, const double* frameRow, glm::dvec3* positions,
                      glm::dquat* rotations);

/// Progress callback: receives a fraction in [0, 1]; return false to cancel (throws CancelledError).
using ProgressCallback = std::function<bool(double fraction)>;

/// World transforms of every joint for every frame, frame-major: index = frame * jointCount + joint,
/// so one frame's joints are contiguous (cheap playback) and a joint's track is a fixed stride.
class PoseCache {
public:
    PoseCache() = default;
    /// Computes all frames, on up to `threads` threads (0: one per core) when there are many. `progress`
    /// is called on the calling thread only. Throws CancelledError when `progress` returns false.
    PoseCache(const Skeleton& skeleton, const Motion& motion, const ProgressCallback& progress = {},
              unsigned threads = 0);

    int jointCount() const { return m_jointCount; }
    std::size_t frameCount() const { return m_frameCount; }
    const glm::dvec3* positions(std::size_t frame) const { return m_positions.get() + frame * stride(); }
    const glm::dquat* rotations(std::size_t frame) const { return m_rotations.get() + frame * stride(); }
    const glm::dvec3& position(std::size_t frame, int joint) const { return m_positions[frame * stride() + static_cast<std::size_t>(joint)]; }
    const glm::dquat& rotation(std::size_t frame, int joint) const { return m_rotations[frame * stride() + static_cast<std::size_t>(joint)]; }
    /// Recomputes frames [first, last) after the motion changed there.
    void update(const Skeleton& skeleton, const Motion& motion, std::size_t first, std::size_t last);

private:
    std::size_t stride() const { return static_cast<std::size_t>(m_jointCount); }
    int m_jointCount = 0;
    std::size_t m_frameCount = 0;
    // Left uninitialised until computed: zero-filling first would touch every page twice on one thread.
    std::unique_ptr<glm::dvec3[]> m_positions;
    std::unique_ptr<glm::dquat[]> m_rotations;
};

}  // namespace kinema::core
