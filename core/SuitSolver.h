#pragma once
// From sensor frames to the rows of a Motion on the suit skeleton (docs/angles.md "From sensors to joint
// angles"), one frame at a time, as the suit streams:
//   q_RB(s) = q_RG q_GS(s) q_SB(s)            every sensor's body frame in the room (Y up, N-pose facing +Z)
//   W_j     = q_RB(s) conj(bodyFrame[s])      the world rotation of the joint the sensor drives (SuitBodyMap)
//   Spine, Neck: slerped halfway between their driven neighbours; toes held at rest; end sites rigid
//   L_j     = conj(W_parent) W_j              each joint's local rotation, written as Euler angles in the
//                                             joint's own channel order, nearest the previous frame's
//                                             (matrixToEulerNear: no jumps at +-180, quaternion signs do not
//                                             matter)
//   root    = Hips' position from the planted foot: the foot whose lowest point (toes or a heel point below
//             the ankle) is lower stays where it is on the floor between frames, so the root moves
//             horizontally by as much as that point moves back relative to it (a walk goes forward, a turn
//             turns), and its height puts the lowest foot point on the rest pose's floor (the pelvis bobs).
//             Frame by frame, like applyWalkingRoot without stance phases (which needs the whole motion).
// A sensor whose sample is stale or absent keeps its last good orientation (counted in heldSamples());
// one never seen leaves its joint at rest relative to its parent.

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/Skeleton.h"
#include "core/SuitBody.h"
#include "core/SuitCalibration.h"
#include "core/SuitFrames.h"

namespace kinema::core::suit {

/// Sensor frames -> rows of a Motion on the suit skeleton (channels in file order). Single-threaded.
class SuitSolver {
public:
    /// Throws kinema::Error when the skeleton is not a suit skeleton (mapSuitBody), or its root has no three
    /// position channels.
    SuitSolver(Skeleton suitSkeleton, SuitCalibration calibration);

    /// Writes one frame row (skeleton().channelCount() values: root position in cm, rotations in degrees).
    void solve(const SuitFrame& frame, double* row);

    const Skeleton& skeleton() const { return m_skeleton; }
    const SuitCalibration& calibration() const { return m_calibration; }
    /// A new calibration (a heading reset) from the next frame on: the Euler continuity and the root's
    /// travel carry on.
    void setCalibration(const SuitCalibration& calibration) { m_calibration = calibration; }
    /// Forgets the previous frame: the next one starts at the origin with angles nearest zero.
    void reset();

    /// World rotations (child -> room) and positions (cm) of every joint at the last solved frame.
    const std::vector<glm::dquat>& worldRotations() const { return m_world; }
    const std::vector<glm::dvec3>& worldPositions() const { return m_positions; }
    /// Sensor samples replaced by the sensor's last good orientation (stale or absent) so far.
    std::uint64_t heldSamples() const { return m_heldSamples; }
    /// Frames solved so far (reset() does not clear it).
    std::uint64_t framesSolved() const { return m_framesSolved; }

private:
    void computeRotations(const SuitFrame& frame);
    void placeRoot(double* row);

    Skeleton m_skeleton;
    SuitCalibration m_calibration;
    SuitBodyMap m_map;
    std::vector<int> m_drivenBy;  // per joint: the sensor driving it, -1
    std::vector<int> m_between;   // per joint: index into m_map.interpolated, -1
    std::array<glm::dquat, kSensorCount> m_lastGood{};
    std::array<bool, kSensorCount> m_haveGood{};
    std::vector<glm::dquat> m_world;
    std::vector<glm::dvec3> m_relative, m_previousRelative;  // positions with the root at the origin
    std::vector<glm::dvec3> m_positions;
    std::vector<glm::dvec3> m_previousEuler;  // per joint, in its order's sequence
    // The floor: contact points of each foot (the ankle's heel point and every joint below the ankle).
    std::array<int, 2> m_ankles{-1, -1};
    std::array<std::vector<int>, 2> m_below;
    std::array<glm::dvec3, 2> m_heelLocal{};
    std::array<glm::dvec3, 2> m_previousHeel{};  // each heel point relative to its ankle, previous frame
    double m_floor = 0.0;
    glm::dvec3 m_rootRest{0.0};
    bool m_havePrevious = false;
    glm::dvec3 m_root{0.0};
    std::uint64_t m_heldSamples = 0, m_framesSolved = 0;
};

}  // namespace kinema::core::suit
