#pragma once
// The analysis the views read: the one clinical analysis pipeline (core/ClinicalAnalysis.h, the same as
// `kinema analyze`) run on the effective motion, with the user's analysis choices, compared with the chosen
// norm set; computed off the UI thread.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/ClinicalAnalysis.h"
#include "core/DeviationAnalysis.h"
#include "core/ForwardKinematics.h"
#include "core/Motion.h"
#include "core/SegmentFrames.h"
#include "ui/AnalysisChoices.h"
#include "ui/JointState.h"

namespace kinema::ui {

class MotionAnalysis;

/// Which clinical joint-side a skeleton joint carries (its rotation channels hold those angles).
struct ClinicalTarget {
    core::ClinicalJoint joint = core::ClinicalJoint::Hip;
    core::Side side = core::Side::Left;
};

/// What MotionAnalysis::create made: the analysis, or null and why (a sentence for the table).
struct AnalysisResult {
    std::shared_ptr<const MotionAnalysis> analysis;
    std::string error;  ///< empty when `analysis` is set; one sentence a line
};

/// Immutable once built; shared between the worker that made it and the views.
class MotionAnalysis {
public:
    /// The clinical analysis as `kinema analyze` makes it: roles from the names (completed from the shape,
    /// then by `choices`' mapping), the neutral (Kinema's skeleton by construction, else from the motion; or
    /// zero at `choices`' reference frame), every frame's angles, leading reference-pose frames left out of
    /// the report (core::ClinicalAnalysisOptions defaults), the deviation report against `norms`. `motion`
    /// is the motion `poses` were computed from (frame time, reference-pose detection, reference frame row).
    /// Null with the reason when there is no norm set, no frame, a bad mapping or reference frame, or no
    /// clinical joint-side at all ("No clinical angles: joint roles not found: left_hip, ..."). Never throws.
    static AnalysisResult create(const core::Skeleton& skeleton, const core::Motion& motion,
                                 const core::PoseCache& poses, std::shared_ptr<const core::NormSet> norms,
                                 const AnalysisChoices& choices = {});
    /// A copy with frame `frame`'s angles recomputed from `rotations` (world, one per joint) and the
    /// report redone over the same frames (after an edit).
    std::shared_ptr<const MotionAnalysis> withFrame(int frame, const std::vector<glm::dquat>& rotations) const;
    /// A copy compared with another norm set (same frames and margin).
    std::shared_ptr<const MotionAnalysis> withNorms(std::shared_ptr<const core::NormSet> norms) const;

    /// The whole pipeline's result: roles, calibration, angles, leading reference frames, report.
    const core::ClinicalAnalysis& clinical() const { return m_clinical; }
    const core::SegmentCalibration& calibration() const { return m_clinical.calibration; }
    const core::ClinicalAngleSeries& angles() const { return m_clinical.angles; }
    const core::DeviationReport& report() const { return m_clinical.report; }
    const core::NormSet& norms() const { return *m_norms; }
    std::shared_ptr<const core::NormSet> normsPtr() const { return m_norms; }
    /// The choices this analysis was made with.
    const AnalysisChoices& choices() const { return m_choices; }
    /// Where the zero comes from ("from the motion: knee axes from 291/286 bent frames, ...").
    const std::string& neutralText() const { return m_clinical.neutralText(); }
    /// Sentences for the user: how roles were found, what is missing, the cross-checks, gimbal lock.
    const std::vector<std::string>& notes() const { return m_notes; }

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
    core::ClinicalAnalysis m_clinical;
    std::shared_ptr<const core::NormSet> m_norms;
    AnalysisChoices m_choices;
    std::vector<std::string> m_notes;
    std::vector<int> m_targetOfJoint;  ///< per skeleton joint: joint*2+side, or -1
    int m_jointCount = 0;
};

/// Human words: "left knee", "flexion".
std::string clinicalName(core::ClinicalJoint joint, core::Side side);
std::string dofLabel(core::ClinicalJoint joint, int slot);

}  // namespace kinema::ui
