#pragma once
// The document: one model object for the open motion (skeleton, captured motion, edit layer, the
// effective motion's cached poses, analysis). Views observe it; edits go through its QUndoStack.

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include <QObject>
#include <QString>
#include <QUndoStack>

#include "core/ClinicalAngles.h"
#include "core/CurveSet.h"
#include "core/EditLayer.h"
#include "core/ForwardKinematics.h"
#include "io/Bvh.h"
#include "ui/document/AnalysisChoices.h"
#include "ui/document/ReportFields.h"

namespace kinema::ui {

class MotionAnalysis;

/// Everything a loader produces for one file, built off the UI thread so that installing it is cheap.
struct DocumentContent {
    io::BvhDocument bvh;            ///< the captured skeleton and motion, as read
    /// Captured + edits (a copy of bvh.motion when freshly loaded). Shared, as `poses`, so that a
    /// background analysis keeps reading it after the document moved on to another file.
    std::shared_ptr<core::Motion> effective = std::make_shared<core::Motion>();
    /// World poses of `effective`, all frames.
    std::shared_ptr<core::PoseCache> poses = std::make_shared<core::PoseCache>();
    /// Clinical angles and deviations: null until AnalysisUpdater has computed them (after the first
    /// frame is shown), and when the analysis failed (then `analysisError` says why).
    std::shared_ptr<const MotionAnalysis> analysis;
    QString analysisError;          ///< why there is no analysis ("No clinical angles: ..."); empty otherwise
    AnalysisChoices choices;        ///< the user's analysis choices for this motion (none when loaded)
    /// A gait made from a curve set (a demo, a .cset file): the set as read; the motion is it baked onto
    /// Kinema's skeleton for `gaitCycles` cycles at `gaitFrameRate`. Null for a captured motion.
    std::shared_ptr<const core::CurveSet> gaitSet;
    int gaitCycles = 0;
    double gaitFrameRate = 0.0;
    QString gaitSetPath;            ///< the .cset file the set was read from (empty for a demo)
    QString path;                   ///< the file read; empty for the built-in demo
    QString displayName;            ///< file name or "Demo: Normal walking"
    bool isDemo = false;
    /// The suit's live pose (ui/acquisition): one frame, rewritten by setLiveFrame, nothing to save or edit.
    bool isLive = false;
};

/// One channel value to set: column in the frame row, value in file units or degrees.
using ChannelValue = core::ChannelValue;

/// The open document. All methods run on the UI thread.
class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);
    ~Document() override;

    /// Replaces the whole content (new file); clears the edit layer and the undo stack.
    void setContent(std::unique_ptr<DocumentContent> content);
    bool hasContent() const { return m_content != nullptr; }

    const core::Skeleton& skeleton() const { return m_content->bvh.skeleton; }
    const core::Motion& capturedMotion() const { return m_content->bvh.motion; }
    /// Captured motion with the edit layer applied.
    const core::Motion& motion() const { return *m_content->effective; }
    const core::PoseCache& poses() const { return *m_content->poses; }
    /// The effective motion and its poses for a background job (not copied: see aboutToEdit()).
    std::shared_ptr<const core::Motion> sharedMotion() const { return m_content ? m_content->effective : nullptr; }
    std::shared_ptr<const core::PoseCache> sharedPoses() const { return m_content ? m_content->poses : nullptr; }
    const std::vector<std::string>& warnings() const { return m_content->bvh.warnings; }
    std::size_t declaredFrames() const { return m_content->bvh.declaredFrames; }
    int frameCount() const;
    double frameTimeSeconds() const;
    QString filePath() const { return m_content ? m_content->path : QString(); }
    QString displayName() const { return m_content ? m_content->displayName : QString(); }
    bool isDemo() const { return m_content && m_content->isDemo; }
    bool isLive() const { return m_content && m_content->isLive; }
    /// Live content only: replaces frame `frame` of the captured and effective motion with `row` (one value
    /// per channel) without an undo step, updates its poses and emits framesChanged for it (the 3D view,
    /// the table and the editor follow). Ignored for other content or a row of the wrong size.
    void setLiveFrame(int frame, const std::vector<double>& row);

    /// The analysis of the effective motion (null when the analysis is not available).
    std::shared_ptr<const MotionAnalysis> analysis() const { return m_content ? m_content->analysis : nullptr; }
    /// Why there is no analysis (empty while there is one, or none was tried yet).
    QString analysisError() const { return m_content ? m_content->analysisError : QString(); }
    /// Installs a new analysis (from AnalysisUpdater), or none with the reason, and emits analysisChanged().
    /// `ofEditRevision`: the editRevision() whose effective motion it was computed from (none: the current
    /// one; kAnalysisIncomplete: frames of it are still to be recomputed).
    void setAnalysis(std::shared_ptr<const MotionAnalysis> analysis, const QString& error = {},
                     std::optional<std::uint64_t> ofEditRevision = std::nullopt);
    /// For setAnalysis: an analysis with frames still to be recomputed, never current.
    static constexpr std::uint64_t kAnalysisIncomplete = std::numeric_limits<std::uint64_t>::max();
    /// True when there is an analysis and it was computed from the effective motion as it is now.
    bool analysisIsCurrent() const;

    /// The user's analysis choices (reference frame, joint mapping); none for a new content.
    const AnalysisChoices& analysisChoices() const;
    /// Changes them; emits analysisChoicesChanged() (AnalysisUpdater then analyses from scratch) when
    /// they differ. Validate a mapping before (its text must parse for this skeleton).
    void setAnalysisChoices(const AnalysisChoices& choices);

    /// The edit layer: what the user changed (the captured motion is never written).
    const core::EditLayer& edits() const { return m_edits; }
    /// Counts the edits applied (each redo and undo) since the content was set.
    std::uint64_t editRevision() const { return m_editRevision; }
    /// What the edit layer holds for `columns` over frames [first, last] now (an edit's before).
    core::EditRegion editRegion(const std::vector<int>& columns, std::size_t first, std::size_t last) const {
        return m_edits.region(columns, first, last);
    }
    /// Makes the edit layer hold `region` over its columns and frames, then updates the effective motion and
    /// the poses of those frames as one range and emits framesChanged(first, last) once (AnalysisUpdater
    /// then updates the analysis of that range). Ignored when the region lies outside the motion. Use an
    /// undo command (SetChannelValuesCommand, SetDofCurveCommand) rather than calling this directly.
    void applyEdits(const core::EditRegion& region);
    /// The region of a curve over a span: `dof` takes valuesDeg[i] (degrees) at frame first + i while the
    /// joint-side's other two DOFs keep their current angles (from the analysis when it is current, else
    /// computed from the poses); solved to the rotation channels of the joint carrying it. Throws
    /// kinema::Error when there is no analysis, the frames lie outside the motion or the joint-side cannot be
    /// solved.
    core::EditRegion dofCurveEdit(core::DofId dof, int first, const std::vector<double>& valuesDeg) const;

    /// The curve set the motion is baked from, as edited (null for a captured motion). Undo restores it
    /// with the motion (SetGaitSetCommand).
    std::shared_ptr<const core::CurveSet> gaitSet() const { return m_content ? m_content->gaitSet : nullptr; }
    /// Installs `set` as the gait's curve set and emits gaitSetChanged() (the motion is the command's).
    void setGaitSet(std::shared_ptr<const core::CurveSet> set);
    /// Seconds per gait cycle of the gait made from the curve set (its own, or io's default).
    double gaitCycleSeconds() const;
    /// The .cset file the gait's set was read from (empty for a demo or a captured motion).
    QString gaitSetPath() const { return m_content ? m_content->gaitSetPath : QString(); }
    /// The region that makes the effective motion `set` baked as the gait was (same cycles and frame
    /// rate): every channel over every frame, spans where it differs from the motion as made. Throws
    /// kinema::Error without a gait set or when the set cannot be baked.
    core::EditRegion gaitSetEdit(const core::CurveSet& set) const;
    /// The region that makes the effective motion `target` (same frames and channels as the captured one):
    /// every channel over every frame, spans where it differs from the capture. Throws kinema::Error when the
    /// shapes differ.
    core::EditRegion editTo(const core::Motion& target) const;

    /// The frames where the edit layer changed the angles of clinical joint-side (joint, side): the edits of
    /// the channels of the joint that carries them (empty when none, or without an analysis).
    core::FrameRanges editedFramesOf(core::ClinicalJoint joint, core::Side side) const;

    /// The SHA-256 (hex) of the file as it is on disk, computed once per content on first use (the report's
    /// header); empty without a file. Throws kinema::IoError when the file cannot be read.
    QString fileSha256() const;

    /// The patient and session fields of a report of this motion (empty for a new content).
    const ReportFields& reportFields() const { return m_reportFields; }
    void setReportFields(const ReportFields& fields) { m_reportFields = fields; }

    QUndoStack* undoStack() { return &m_undo; }
    /// True when the effective motion differs from the state last saved (or as opened, before a save):
    /// the undo stack is not at its clean index. The one notion of "modified": the window title's `*`, the
    /// close prompt, Save's enabled state and File info all read it.
    bool isModified() const { return !m_undo.isClean(); }
    /// Undo steps from the state last saved (as opened before a save) to now: positive, edits made since;
    /// negative, edits undone since; 0 exactly when !isModified(). None when that state is out of reach (an
    /// edit made after undoing past it).
    std::optional<int> stepsFromSaved() const;
    /// Marks the current state as saved, with the file it went to; emits saveStateChanged().
    void markSaved(const QString& savedPath);
    /// Where the effective motion was last saved (empty until the first save).
    QString savedPath() const { return m_savedPath; }

signals:
    /// A new content was installed (new skeleton: rebuild views).
    void contentReset();
    /// Frames [first, last] changed (an edit); poses are already updated.
    void framesChanged(int first, int last);
    void analysisChanged();
    void analysisChoicesChanged();
    /// The gait's curve set changed (an edit of its curves, its undo).
    void gaitSetChanged();
    /// Emitted (directly) before an edit writes into the effective motion and its poses: a background
    /// job reading them must be done before this returns.
    void aboutToEdit();
    void modifiedChanged(bool modified);
    /// isModified(), stepsFromSaved() or savedPath() may have changed: an edit, an undo, a redo, a save
    /// (emitted after the undo stack moved, unlike framesChanged, which an undo emits before).
    void saveStateChanged();

private:
    std::unique_ptr<DocumentContent> m_content;
    core::EditLayer m_edits;
    std::uint64_t m_editRevision = 0;
    std::uint64_t m_analysisRevision = 0;  ///< the edit revision the analysis was computed from
    QUndoStack m_undo;
    QString m_savedPath;
    ReportFields m_reportFields;
    mutable QString m_fileSha256;  ///< fileSha256()'s cache, cleared with the content
};

}  // namespace kinema::ui
