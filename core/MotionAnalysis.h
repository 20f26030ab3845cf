#pragma once
// The analysis the desktop program's views read, without Qt: the one clinical analysis
// (core/ClinicalAnalysis.h) bound to the norm set it is compared with; which clinical joint-side each
// skeleton joint carries; each DOF's state against the norms; and its update after an edit: the clinical
// angles of the edited frames recomputed once per range (continuing from the frame before, and re-unwrapping
// the frames after a range when the edit changed their unwrapping), then the deviation report once.
// ui::MotionAnalysis is its adapter (creation with the user's choices, captions with Qt's marks).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "core/ClinicalAnalysis.h"
#include "core/FrameRanges.h"

namespace kinema::core {

/// Which clinical joint-side a skeleton joint carries (its rotation channels hold those angles).
struct ClinicalTarget {
    ClinicalJoint joint = ClinicalJoint::Hip;
    Side side = Side::Left;
};

/// World rotations (child-to-world, one per skeleton joint, as PoseCache::rotations) of `frame`, or null
/// when the caller does not hold that frame.
using RotationsOfFrame = std::function<const glm::dquat*(std::size_t frame)>;

/// The analysis bound to its norm set, kept current after edits (updateFrames). A value type: copy it to
/// update it while others read the original.
class MotionAnalysis {
public:
    MotionAnalysis() = default;
    /// `clinical` as analyseClinically made it for a skeleton of `jointCount` joints; `norms` may be null
    /// (then the report is left as it is).
    MotionAnalysis(ClinicalAnalysis clinical, std::shared_ptr<const NormSet> norms, int jointCount);

    const ClinicalAnalysis& clinical() const { return m_clinical; }
    const SegmentCalibration& calibration() const { return m_clinical.calibration; }
    const ClinicalAngleSeries& angles() const { return m_clinical.angles; }
    const DeviationReport& report() const { return m_clinical.report; }
    /// The norm set compared with (null when none).
    const std::shared_ptr<const NormSet>& norms() const { return m_norms; }
    int jointCount() const { return m_jointCount; }

    /// Compares with `norms` from now on: the report is redone (same frames and margin).
    void setNorms(std::shared_ptr<const NormSet> norms);

    /// After an edit: recomputes the clinical angles of the frames in `frames` from `rotationsOf`, each
    /// range continuing from the stored angles of the frame before it, then redoes the report once. After
    /// each range the next frame is checked: when the new angles change how it unwraps (a flexion or rotation
    /// then 180 degrees or more from its stored value, or the frontal angle crossing 90 degrees), it and the
    /// frames after it are recomputed until one comes out as stored. The result is what computing the whole
    /// series again gives, bit for bit (the singular-frame counts excepted: they stay those of the analysis
    /// made from scratch). `rotationsOf` must give every frame of `frames`; it may return null after them:
    /// then the first frame that needed recomputing but had no rotations is returned (one per range), to be
    /// recomputed from there with the rotations at hand; empty when nothing is left. Throws kinema::Error
    /// when a frame of `frames` is beyond the series or has no rotations.
    std::vector<std::size_t> updateFrames(const FrameRanges& frames, const RotationsOfFrame& rotationsOf);
    /// The same with every frame's rotations in `poses` (nothing is left to recompute).
    void updateFrames(const FrameRanges& frames, const PoseCache& poses);

    /// State of one DOF's value against the norm set (NotAnalysed when it has no bound, is NaN, or there is
    /// no norm set; always for a gait norm, whose bounds depend on the frame: dofStateAt).
    RangeState dofState(const DofId& dof, double valueDeg) const;
    /// The same at `frame`: a gait norm judges it against its band at the frame's percent of its cycle.
    RangeState dofStateAt(const DofId& dof, std::size_t frame, double valueDeg) const;
    /// State of every skeleton joint at `frame`: the worst of its DOFs.
    std::vector<RangeState> jointStates(std::size_t frame) const;
    /// The clinical joint-side carried by skeleton joint `joint`, if any.
    std::optional<ClinicalTarget> targetOf(int joint) const;
    /// The skeleton joint carrying (joint, side), -1 when unavailable.
    int jointOf(ClinicalJoint joint, Side side) const;

private:
    ClinicalAnalysis m_clinical;
    std::shared_ptr<const NormSet> m_norms;
    std::vector<int> m_targetOfJoint;  ///< per skeleton joint: joint*2+side, or -1
    int m_jointCount = 0;
};

/// Whether the clinical angles of the frame after one whose angles changed from `before` to `after` may
/// change too (computeClinicalAngles unwraps a frame to the one before it): false when, for every available
/// joint-side, its angles did not change, or its frontal angle stays on the same side of 90 degrees and the
/// next frame's stored flexion and rotation (`next`) are less than 180 degrees from the new ones. Each row
/// holds kAngleColumnCount degrees.
bool nextFrameMayChange(const double* before, const double* after, const double* next);

/// Human words: "left knee"; "flexion", "internal rotation".
std::string clinicalName(ClinicalJoint joint, Side side);
std::string dofLabel(ClinicalJoint joint, int slot);

}  // namespace kinema::core
