#pragma once
// The gait variables of every frame in Plug-in Gait's names and signs (core/Gait.h, docs/gait.md): hip,
// knee and ankle from Kinema's clinical angles (sign changes only), pelvis tilt, obliquity and rotation and
// foot progression from the calibrated pelvis and foot frames relative to the walking direction.

#include <cstddef>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "core/ClinicalAngles.h"
#include "core/ForwardKinematics.h"
#include "core/Gait.h"
#include "core/SegmentFrames.h"

namespace kinema::core {

/// Column of a variable and side in a GaitVariableSeries frame.
constexpr int gaitColumn(GaitVariable variable, Side side) {
    return static_cast<int>(variable) * 2 + static_cast<int>(side);
}
inline constexpr int kGaitColumnCount = kGaitVariableCount * 2;

/// Gait variables of every frame, degrees (NaN where a segment is missing).
struct GaitVariableSeries {
    std::size_t frameCount = 0;
    std::vector<double> values;  ///< frame-major, kGaitColumnCount per frame
    double value(std::size_t frame, GaitVariable v, Side s) const {
        return values[frame * kGaitColumnCount + static_cast<std::size_t>(gaitColumn(v, s))];
    }
    /// Pointer to the first frame's value of (v, s); stride kGaitColumnCount.
    const double* column(GaitVariable v, Side s) const { return values.data() + gaitColumn(v, s); }
};

/// Where a hip, knee or ankle gait variable comes from: Plug-in Gait value = sign * the Kinema clinical angle
/// (joint, slot) of the same side (docs/gait.md, "Plug-in Gait variables").
struct GaitClinicalSource {
    ClinicalJoint joint = ClinicalJoint::Hip;
    int slot = 0;
    double sign = 1.0;
};
/// The clinical DOF of a hip, knee or ankle variable (hip adduction = -hip abduction, knee adduction
/// (varus) = -knee abduction (valgus), the others +); nullopt for the pelvis and foot progression, which
/// come from segment frames.
std::optional<GaitClinicalSource> clinicalSourceOf(GaitVariable variable);

/// The leg length (thigh + shank: hip-knee + knee-ankle, the first side that has all three) averaged over up
/// to 64 frames, file units; 0 when no leg is found. Scales a walking speed to the dimensionless speed of
/// the normative bands (Hof 1996: v / sqrt(g * leg length)).
double meanLegLength(const PoseCache& poses, const JointRoleMap& roles);
/// The gait variable read from a clinical DOF (the inverse of clinicalSourceOf), with its sign; nullopt
/// for DOFs without one (ankle inversion and rotation, shoulder, elbow).
std::optional<GaitVariable> gaitVariableOfDof(ClinicalJoint joint, int slot, double* sign = nullptr);

/// Cardan angles (a, b, c), degrees, of a segment frame (columns: anterior, superior, right; world) relative
/// to the progression frame (anterior = `direction` made horizontal, superior = `up`, right = anterior x up):
/// R = Rz(a) Rx(b) Ry(c) in those axes, i.e. about the lateral axis first, then the floating anterior axis,
/// then the segment's own superior axis (Plug-in Gait's tilt, obliquity, rotation order for segments against
/// the progression frame). NaN when `direction` is vertical.
glm::dvec3 progressionCardan(const glm::dmat3& segmentWorld, const glm::dvec3& direction,
                             const glm::dvec3& up);

/// Pelvis tilt (anterior +), obliquity and rotation of the LEFT side (left up +, left forward +), degrees:
/// progressionCardan (a, b, c) as (-a, b, -c). The right side's obliquity and rotation are the negatives.
glm::dvec3 pelvisAnglesLeft(const glm::dmat3& pelvisWorld, const glm::dvec3& direction, const glm::dvec3& up);

/// Foot progression of one side, degrees, internal (toes toward the midline) +: the rotation angle c of
/// progressionCardan of the foot frame (right +c, left -c). With the foot flat it is the angle on the floor
/// from the walking direction to the foot's long axis; with the foot pitched (push-off, swing) it stays the
/// turn about the foot's own vertical axis, where the floor projection of the long axis would magnify any
/// roll by 1 / cos(pitch).
double footProgression(const glm::dmat3& footWorld, const glm::dvec3& direction, const glm::dvec3& up,
                       Side side);

/// The walking direction (unit, horizontal, world) at every frame: the pelvis's horizontal velocity
/// smoothed over about a stride, falling back to the pelvis's forward axis where it stands.
/// "Horizontal" is perpendicular to calibration.neutral.vertical. The velocity is the pelvis's mean over
/// +-0.5 s (a stride of normal walking lasts about 1 s, so the side-to-side sway cancels); below 0.05 leg
/// lengths a second the pelvis's forward axis is used, above 0.15 the velocity, blended between. Empty for
/// an empty cache; the calibration's forward axis where the pelvis is missing.
std::vector<glm::dvec3> walkingDirections(const PoseCache& poses, const SegmentCalibration& calibration,
                                          double frameTimeSeconds);

/// Every frame's gait variables from the clinical angles and the segment frames, relative to
/// `directions` (one per frame, from walkingDirections; `angles` and `poses` have the same frames). Hip,
/// knee and ankle from the clinical angles (clinicalSourceOf); the pelvis from the calibrated pelvis frame
/// (poses.rotation(frame, joint) * anatomical) by pelvisAnglesLeft; foot progression from the calibrated foot
/// frame by footProgression; world up = calibration.neutral.vertical. NaN where a segment or
/// joint-side is unavailable. Throws kinema::Error when the frame counts differ.
GaitVariableSeries computeGaitVariables(const ClinicalAngleSeries& angles, const PoseCache& poses,
                                        const SegmentCalibration& calibration,
                                        const std::vector<glm::dvec3>& directions);

}  // namespace kinema::core
