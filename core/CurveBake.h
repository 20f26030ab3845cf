#pragma once
// Baking curves to motion (curves -> BVH channels, docs/curves.md "Baking"): the clinical angles a curve set
// defines are turned into each joint's own rotation channels (keeping its rotation order) through the inverse
// of the clinical-angle mapping; every other channel comes from a base motion or the rest pose.
// Incremental: a joint's clinical angles depend only on its own channels relative to its parent segment, so
// after a curve changes only that joint's three channels are re-solved (children keep theirs).

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/ClinicalAngles.h"
#include "core/CurveSet.h"
#include "core/Motion.h"
#include "core/SegmentFrames.h"
#include "core/Skeleton.h"

namespace kinema::core {

/// The clinical DOF(s) a curve-set entry drives: one for "left"/"right", two for "both". Empty when the
/// joint or DOF name is unknown (e.g. "pelvis" curves, which the bake ignores).
std::vector<DofId> dofsOfEntry(const std::string& joint, const std::string& side, const std::string& dof);

/// How a curve set is baked.
struct BakeOptions {
    /// Gait-cycle sets: duration of one cycle (100 %), seconds.
    double cycleSeconds = 1.1;
    /// Gait-cycle sets without a base motion: number of cycles baked.
    int cycles = 4;
    /// Frames per second when there is no base motion (with one, its frame time is used).
    double frameRate = 60.0;
    /// Gait-cycle sets: phase (%) at frame 0.
    double startPercent = 0.0;
    /// "both" curves: the right side reads the curve at left + this (%), as the phase-locked cursors.
    double rightPhaseShiftPercent = 50.0;
};

/// What an update changed: the skeleton joints whose channels were rewritten, over all frames.
struct BakeChange {
    std::vector<int> joints;  ///< skeleton joint indices, ascending
    bool any() const { return !joints.empty(); }
};

/// A baked motion kept up to date with a curve set. Construction bakes everything; update() re-solves
/// only the joint-sides whose curves differ from the last bake. Not thread-safe.
class CurveBaker {
public:
    /// Bakes `set` onto `skeleton`. With `base` (same channel count) the result has its length and frame
    /// time and keeps all its channels except those of driven joints; without, the rest pose (position
    /// channels = the joints' offsets, rotations 0) is held for cycles * cycleSeconds (gait cycle) or up to
    /// the last key (clip) at options.frameRate. A joint-side with some DOFs driven takes the other DOFs'
    /// clinical angles from the base (or the rest pose). Clip sets on a base motion only overwrite frames
    /// within the time span of the joint's curves. Entries naming unknown joints/DOFs or joint-sides not
    /// available in `calibration` are skipped and named in messages(). Throws kinema::Error when a driven
    /// joint lacks three rotation channels, the base's channel count differs, or the options are not
    /// positive/finite.
    CurveBaker(const Skeleton& skeleton, const SegmentCalibration& calibration, const CurveSet& set,
               const BakeOptions& options = {}, const Motion* base = nullptr);

    /// The baked motion (degrees, file units).
    const Motion& motion() const { return m_motion; }
    /// Entries that were skipped and why.
    const std::vector<std::string>& messages() const { return m_messages; }
    /// Time base of the set being baked.
    TimeBase timeBase() const { return m_timeBase; }

    /// Re-bakes after the set changed (same time base): only joint-sides whose driving curves differ
    /// (keys, handles, interpolation or which DOFs are driven) are re-solved. Throws as the constructor.
    BakeChange update(const CurveSet& set);
    /// Replaces the curve driving one DOF (nullptr: no longer driven) and re-solves its joint-side.
    BakeChange setCurve(DofId dof, const Curve* curve);

    /// Time the curves are read at for `frame`: startPercent + 100 * t / cycleSeconds (%, not wrapped) for a
    /// gait cycle, t = frame * frame time (s) for a clip. A "both" curve's right-side copy is shifted by
    /// rightPhaseShiftPercent, so both sides are read at this time.
    double curveTime(std::size_t frame) const;

private:
    struct JointPlan {
        int joint = -1;                          ///< channel joint, -1 when unavailable
        std::array<int, 3> columns{-1, -1, -1};  ///< its rotation columns
        std::optional<RotationOrder> order;
        std::vector<int> chain;   ///< joints below the proximal segment's joint down to joint's parent
        bool chainValid = false;  ///< proximal segment's joint is an ancestor of joint
        glm::dquat proximalAnatomical{1.0, 0.0, 0.0, 0.0};
        glm::dquat distalAnatomicalInv{1.0, 0.0, 0.0, 0.0};
        std::array<std::optional<Curve>, 3> curves;  ///< driving curve per slot
    };

    std::size_t planIndex(ClinicalJoint joint, Side side) const {
        return static_cast<std::size_t>(joint) * 2 + static_cast<std::size_t>(side);
    }
    std::array<std::optional<Curve>, kAngleColumnCount> curvesOf(const CurveSet& set, bool record);
    void solveJoint(std::size_t plan);
    BakeChange resolve(std::array<bool, kClinicalJointCount * 2> dirty);

    const Skeleton* m_skeleton;
    const SegmentCalibration* m_calibration;
    BakeOptions m_options;
    TimeBase m_timeBase;
    Motion m_base;
    bool m_hasBase = false;
    Motion m_motion;
    ClinicalAngleSeries m_baseAngles;
    std::array<JointPlan, kClinicalJointCount * 2> m_plans;
    std::vector<std::string> m_messages;
};

/// One-shot bake: CurveBaker(...).motion().
Motion bakeCurveSet(const Skeleton& skeleton, const SegmentCalibration& calibration, const CurveSet& set,
                    const BakeOptions& options = {}, const Motion* base = nullptr);

/// The rest-pose frame row: position channels take the joint's offset components, rotations 0.
std::vector<double> restPoseRow(const Skeleton& skeleton);

/// Options of applyWalkingRoot.
struct WalkingRootOptions {
    /// Forward speed, file units per second (the root moves at it steadily); < 0: the stance foot's contact
    /// point stays planted and the root travels as far as that point moves back relative to it (no foot
    /// sliding); the speed returned is then the average.
    double speed = -1.0;
    /// Lower or raise the root each frame so that the lowest foot point (toes, and a heel point below the
    /// ankle at the rest pose's floor level) is on the rest pose's floor: gives the pelvis its bob.
    bool groundContact = true;
    /// Which feet (left, right) may touch the floor at a frame (e.g. from the gait phase: stance 0-60 %);
    /// empty: both, always. A frame where neither may touch keeps the previous frame's height.
    std::function<std::array<bool, 2>(std::size_t frame)> contact;
};

/// Rewrites the root's position channels of an in-place motion so the figure walks along the calibration's
/// forward direction. Needs ankle roles and a root with three position channels; otherwise throws
/// kinema::Error. Returns the speed used (file units per second).
double applyWalkingRoot(const Skeleton& skeleton, const SegmentCalibration& calibration, Motion& motion,
                        const WalkingRootOptions& options = {});

}  // namespace kinema::core
