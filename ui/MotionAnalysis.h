#pragma once
// The analysis the views read: clinical joint angles of the effective motion and their deviations from
// the chosen norm set (core/ClinicalAngles.h, core/DeviationAnalysis.h), computed off the UI thread.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/DeviationAnalysis.h"
#include "core/ForwardKinematics.h"
#include "core/SegmentFrames.h"
#include "ui/JointState.h"

namespace kinema::ui {

/// Which clinical joint-side a skeleton joint carries (its rotation channels hold those angles).
struct ClinicalTarget {
    core::ClinicalJoint joint = core::ClinicalJoint::Hip;
    core::Side side = core::Side::Left;
};

/// Immutable once built; shared between the worker that made it and the views.
class MotionAnalysis {
public:
    /// Calibrates on the rest pose and computes every frame's angles and the deviation report.
    /// Returns null when no clinical joint is available. Throws CancelledError never; never throws.
    static std::shared_ptr<const MotionAnalysis> create(const core::Skeleton& skeleton, const core::PoseCache& poses,
                                                        double frameTimeSeconds,
                                                        std::shared_ptr<const core::NormSet> norms);
    /// A copy with frame `frame`'s angles recomputed from `rotations` (world, one per joint) and the
    /// report redone (after an edit).
    std::shared_ptr<const MotionAnalysis> withFrame(int frame, const std::vector<glm::dquat>& rotations) const;
    /// A copy compared with another norm set.
    std::shared_ptr<const MotionAnalysis> withNorms(std::shared_ptr<const core::NormSet> norms) const;

    const core::SegmentCalibration& calibration() const { return m_calibration; }
    const core::ClinicalAngleSeries& angles() const { return m_series; }
    const core::DeviationReport& report() const { return m_report; }
    const core::NormSet& norms() const { return *m_norms; }
    std::shared_ptr<const core::NormSet> normsPtr() const { return m_norms; }

    /// State of one DOF's value against the norm set (NotAnalysed when the DOF has no bound or is NaN).
    JointState dofState(const core::DofId& dof, double valueDeg) const;
    /// Deviation state of every skeleton joint at `frame`: the worst of its DOFs.
    std::vector<JointState> jointStates(int frame) const;
    /// The clinical joint-side carried by skeleton joint `joint`, if any.
    std::optional<ClinicalTarget> targetOf(int joint) const;
    /// The skeleton joint carrying (joint, side), -1 when unavailable.
    int jointOf(core::ClinicalJoint joint, core::Side side) const;
    /// Caption text for skeleton joint `joint` at `frame` ("left knee  flexion 12.3° ...").
    std::string caption(const core::Skeleton& skeleton, int joint, int frame) const;

private:
    void rebuildReport();

    core::SegmentCalibration m_calibration;
    core::ClinicalAngleSeries m_series;
    std::shared_ptr<const core::NormSet> m_norms;
    core::DeviationReport m_report;
    std::vector<int> m_targetOfJoint;  ///< per skeleton joint: joint*2+side, or -1
    int m_jointCount = 0;
};

/// Human words: "left knee", "flexion".
std::string clinicalName(core::ClinicalJoint joint, core::Side side);
std::string dofLabel(core::ClinicalJoint joint, int slot);

}  // namespace kinema::ui
