#pragma once
// The analysis the views read: the one clinical analysis pipeline (core/ClinicalAnalysis.h, the same as
// `kinema analyze`) run on the effective motion, with the user's analysis choices, compared with the chosen
// norm set; computed off the UI thread. The model (joint-sides, DOF states, the update after an edit) is
// core::MotionAnalysis; this adapter adds what needs io or Qt: creation with the choices (a mapping file)
// and captions with the severity marks.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/ClinicalAnalysis.h"
#include "core/DeviationAnalysis.h"
#include "core/ForwardKinematics.h"
#include "core/FrameRanges.h"
#include "core/Motion.h"
#include "core/MotionAnalysis.h"
#include "core/SegmentFrames.h"
#include "ui/document/AnalysisChoices.h"
#include "ui/document/RangeStateStyle.h"

namespace kinema::ui {

class MotionAnalysis;

/// Which clinical joint-side a skeleton joint carries (its rotation channels hold those angles).
using ClinicalTarget = core::ClinicalTarget;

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
    /// A copy with the angles of `frames` recomputed from `rotationsOf` and the report redone once (after an
    /// edit; core::MotionAnalysis::updateFrames). Frames after a range that needed recomputing but whose
    /// rotations `rotationsOf` did not give go to `left` (when given). `into`: an analysis nobody else holds
    /// (the one this replaced), made the copy so that its memory is reused: copying into fresh pages cost
    /// more than the update on long motions. Throws as updateFrames.
    std::shared_ptr<const MotionAnalysis> withFrames(const core::FrameRanges& frames,
                                                     const core::RotationsOfFrame& rotationsOf,
                                                     std::vector<std::size_t>* left = nullptr,
                                                     std::shared_ptr<MotionAnalysis> into = nullptr) const;
    /// A copy with frames [first, last] recomputed from `poses` (which hold every frame), and the frames
    /// after them re-unwrapped as needed: equal to an analysis of `poses` with the same calibration.
    std::shared_ptr<const MotionAnalysis> withFrames(std::size_t first, std::size_t last,
                                                     const core::PoseCache& poses) const;
    /// A copy compared with another norm set (same frames and margin).
    std::shared_ptr<const MotionAnalysis> withNorms(std::shared_ptr<const core::NormSet> norms) const;

    /// The model: analysis, norm set, joint-sides, DOF states.
    const core::MotionAnalysis& model() const { return m_model; }
    /// The whole pipeline's result: roles, calibration, angles, leading reference frames, report.
    const core::ClinicalAnalysis& clinical() const { return m_model.clinical(); }
    const core::SegmentCalibration& calibration() const { return m_model.calibration(); }
    const core::ClinicalAngleSeries& angles() const { return m_model.angles(); }
    const core::DeviationReport& report() const { return m_model.report(); }
    const core::NormSet& norms() const { return *m_model.norms(); }
    std::shared_ptr<const core::NormSet> normsPtr() const { return m_model.norms(); }
    /// The choices this analysis was made with.
    const AnalysisChoices& choices() const { return m_choices; }
    /// Where the zero comes from ("from the motion: knee axes from 291/286 bent frames, ...").
    const std::string& neutralText() const { return m_model.clinical().neutralText(); }
    /// Sentences for the user: how roles were found, what is missing, the cross-checks, gimbal lock (as
    /// found when the analysis was made).
    const std::vector<std::string>& notes() const { return m_notes; }

    /// State of one DOF's value against the norm set (NotAnalysed when the DOF has no bound or is NaN).
    RangeState dofState(const core::DofId& dof, double valueDeg) const {
        return m_model.dofState(dof, valueDeg);
    }
    /// Deviation state of every skeleton joint at `frame`: the worst of its DOFs.
    std::vector<RangeState> jointStates(int frame) const;
    /// The clinical joint-side carried by skeleton joint `joint`, if any.
    std::optional<ClinicalTarget> targetOf(int joint) const { return m_model.targetOf(joint); }
    /// The skeleton joint carrying (joint, side), -1 when unavailable.
    int jointOf(core::ClinicalJoint joint, core::Side side) const { return m_model.jointOf(joint, side); }
    /// Caption text for skeleton joint `joint` at `frame` ("left knee  flexion 12.3° ...").
    std::string caption(const core::Skeleton& skeleton, int joint, int frame) const;

private:
    core::MotionAnalysis m_model;
    AnalysisChoices m_choices;
    std::vector<std::string> m_notes;
};

/// Human words: "left knee", "flexion".
using core::clinicalName;
using core::dofLabel;

}  // namespace kinema::ui
