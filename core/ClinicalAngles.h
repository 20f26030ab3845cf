#pragma once
// Clinical joint angles (docs/angles.md): hip, knee, ankle, shoulder and elbow, left and right, each with
// three degrees of freedom, from segment frames built on the skeleton's geometry (core/SegmentFrames.h)
// and a Z-X-Y Cardan sequence (Grood & Suntay; ISB, Wu et al. 2002/2005). Degrees. Signs alike on both
// sides: flexion, abduction, internal rotation, dorsiflexion, inversion, pronation are positive.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/ForwardKinematics.h"
#include "core/JointRoles.h"
#include "core/SegmentFrames.h"

namespace kinema::core {

/// Number of angle columns: 5 joints x 2 sides x 3 DOFs.
inline constexpr int kAngleColumnCount = kClinicalJointCount * 2 * 3;

/// Column of (joint, side, slot) in a frame of kAngleColumnCount angles.
/// slot 0: sagittal (flexion, ankle dorsiflexion); 1: frontal (abduction, ankle inversion, elbow
/// varus-valgus "abduction"); 2: transverse (internal rotation, forearm pronation).
constexpr int angleColumn(ClinicalJoint joint, Side side, int slot) {
    return (static_cast<int>(joint) * 2 + static_cast<int>(side)) * 3 + slot;
}

/// One degree of freedom of one joint on one side.
struct DofId {
    ClinicalJoint joint = ClinicalJoint::Hip;
    Side side = Side::Left;
    int slot = 0;
    int column() const { return angleColumn(joint, side, slot); }
    bool operator==(const DofId& o) const { return joint == o.joint && side == o.side && slot == o.slot; }
};
/// The DOF of a column (0 .. kAngleColumnCount-1).
DofId dofOfColumn(int column);
/// Stable DOF name: "flexion", "abduction", "internal_rotation"; ankle "dorsiflexion", "inversion",
/// "internal_rotation"; elbow "flexion", "abduction" (varus-valgus, expected ~0), "pronation".
std::string_view dofName(ClinicalJoint joint, int slot);
/// The slot of a DOF name for that joint; nullopt when unknown.
std::optional<int> dofSlotFromName(ClinicalJoint joint, std::string_view name);
/// "<joint>_<side>_<dof>", e.g. "knee_left_flexion".
std::string columnName(DofId dof);

/// +1 or -1: clinical angle = sign * Cardan angle (Z-X-Y of the distal in the proximal anatomical frame,
/// X anterior, Y superior, Z to the right for both sides). See docs/angles.md.
double clinicalSign(ClinicalJoint joint, Side side, int slot);

/// Cardan angles within this distance (degrees) of the Z-X-Y gimbal lock (|frontal| = 90) are flagged.
inline constexpr double kSingularityMarginDeg = 10.0;

/// Clinical angles of one frame from world rotations (child-to-world, one per skeleton joint, as in
/// PoseCache). `out` receives kAngleColumnCount degrees, NaN where the joint is unavailable. With
/// `previous` (the previous frame's output, or null) slots 0 and 2 are unwrapped to the nearest
/// equivalent (+-360). No allocation. Returns a bit mask of joint-sides (bit = joint * 2 + side) that are
/// within kSingularityMarginDeg of gimbal lock.
unsigned computeClinicalAngles(const SegmentCalibration& calibration, const glm::dquat* worldRotations,
                               const double* previous, double* out);

/// Clinical angles of every frame.
class ClinicalAngleSeries {
public:
    ClinicalAngleSeries() = default;
    ClinicalAngleSeries(std::size_t frameCount, double frameTimeSeconds)
        : m_frameTimeSeconds(frameTimeSeconds), m_values(frameCount * kAngleColumnCount, 0.0) {}

    std::size_t frameCount() const { return m_values.size() / kAngleColumnCount; }
    double frameTimeSeconds() const { return m_frameTimeSeconds; }
    /// kAngleColumnCount angles of `frame`, degrees.
    const double* frame(std::size_t frame) const { return m_values.data() + frame * kAngleColumnCount; }
    double* frame(std::size_t frame) { return m_values.data() + frame * kAngleColumnCount; }
    double value(std::size_t frame, int column) const {
        return m_values[frame * kAngleColumnCount + static_cast<std::size_t>(column)];
    }
    double value(std::size_t frame, DofId dof) const { return value(frame, dof.column()); }

    /// Whether the joint-side could be computed (its segments were found).
    bool available(ClinicalJoint joint, Side side) const {
        return m_available[static_cast<std::size_t>(joint) * 2 + static_cast<std::size_t>(side)];
    }
    void setAvailable(ClinicalJoint joint, Side side, bool on) {
        m_available[static_cast<std::size_t>(joint) * 2 + static_cast<std::size_t>(side)] = on;
    }
    /// Frames within kSingularityMarginDeg of gimbal lock, per joint-side.
    std::size_t singularFrames(ClinicalJoint joint, Side side) const {
        return m_singular[static_cast<std::size_t>(joint) * 2 + static_cast<std::size_t>(side)];
    }
    void addSingularMask(unsigned mask);

private:
    double m_frameTimeSeconds = 1.0 / 30.0;
    std::vector<double> m_values;
    std::array<bool, kClinicalJointCount * 2> m_available{};
    std::array<std::size_t, kClinicalJointCount * 2> m_singular{};
};

/// Clinical angles of frames [0, cache.frameCount()), unwrapped over time. Allocates only the result.
ClinicalAngleSeries computeClinicalAngleSeries(const SegmentCalibration& calibration, const PoseCache& cache,
                                               double frameTimeSeconds);

// ---- Inverse: clinical angles -> BVH rotation channels (for curve baking and the numeric joint editor) ----

/// The skeleton joint whose rotation channels carry the clinical angles of (joint, side): the joint at the
/// distal segment (hip -> the thigh's joint "LeftUpLeg", knee -> "LeftLeg", ankle -> "LeftFoot",
/// shoulder -> the upper arm "LeftArm", elbow -> the forearm "LeftForeArm"); -1 when unavailable.
int channelJoint(const SegmentCalibration& calibration, ClinicalJoint joint, Side side);

/// New values of channelJoint's rotation channels (degrees, in the joint's listed channel order:
/// result[k] goes to column skeleton.joint(j).rotationColumn[k]) such that the clinical angles of (joint,
/// side) computed on the edited row equal `desiredDeg` (slots 0, 1, 2 as angleColumn), all other channels
/// unchanged. The joint's own rotation order is kept; among equivalent Euler solutions the one nearest to
/// the row's current values is returned. Parents between the proximal and distal segments are taken from
/// the row. Throws kinema::Error when the joint is unavailable or its joint has no three rotation axes.
/// No allocation.
std::array<double, 3> solveRotationChannels(const Skeleton& skeleton, const SegmentCalibration& calibration,
                                            const double* frameRow, ClinicalJoint joint, Side side,
                                            const glm::dvec3& desiredDeg);

/// solveRotationChannels written into `frameRow` (skeleton.channelCount() values). Throws as above.
void setClinicalAngles(const Skeleton& skeleton, const SegmentCalibration& calibration, double* frameRow,
                       ClinicalJoint joint, Side side, const glm::dvec3& desiredDeg);

/// Batch form: frames [first, first + count) of `motion`, desiredDeg[i] for frame first + i. Each frame's
/// solution is chosen nearest to that frame's current values. Throws as above.
void setClinicalAngles(const Skeleton& skeleton, const SegmentCalibration& calibration, Motion& motion,
                       std::size_t first, std::size_t count, ClinicalJoint joint, Side side,
                       const glm::dvec3* desiredDeg);

}  // namespace kinema::core
