#pragma once
// The view state: what the user looks at in the open document, beside it (ParaView's pqActiveObjects and
// pqAnimationScene, Tiled's document selection): the current frame, playback (playing, speed, loop), the
// selection (a joint, its clinical side, a DOF), a range of frames and the chosen norm set. Every view
// (3D view and its caption, deviation table, joint editor, timeline; later chart and report) observes it
// and writes to it; none keeps its own copy. Setters do nothing when the value does not change, so each
// change emits its signal once.

#include <memory>
#include <optional>

#include <QObject>

#include "core/ClinicalAngles.h"
#include "core/NormSet.h"
#include "ui/document/MotionAnalysis.h"

namespace kinema::ui {

class Document;

/// Frames [first, last] (0-based, inclusive); empty when last < first (no range chosen).
struct FrameRange {
    int first = 0;
    int last = -1;
    bool isEmpty() const { return last < first; }
    int count() const { return isEmpty() ? 0 : last - first + 1; }
    bool contains(int frame) const { return frame >= first && frame <= last; }
    bool operator==(const FrameRange& o) const {
        return (isEmpty() && o.isEmpty()) || (first == o.first && last == o.last);
    }
    bool operator!=(const FrameRange& o) const { return !(*this == o); }
};

/// What is selected: a skeleton joint, the clinical joint-side it carries (from the analysis) and
/// optionally one of its DOFs (a table cell).
struct Selection {
    int joint = -1;                          ///< skeleton joint index; -1 for none
    std::optional<ClinicalTarget> clinical;  ///< the clinical joint and side of `joint`, if it carries one
    int dofSlot = -1;                        ///< 0..2: the DOF chosen in the table; -1 for the whole joint
    bool isEmpty() const { return joint < 0 && !clinical; }
    /// The chosen DOF (a clinical joint-side and a slot), if any.
    std::optional<core::DofId> dof() const;
    bool operator==(const Selection& o) const;
    bool operator!=(const Selection& o) const { return !(*this == o); }
};

class ViewState : public QObject {
    Q_OBJECT
public:
    /// Playback speed factors: 0.1x to 4x.
    static constexpr double kMinSpeed = 0.1;
    static constexpr double kMaxSpeed = 4.0;

    /// Observes `document` (not owned; must outlive this): on a new content the frame goes to 0, the
    /// selection and the range are cleared and playback stops (speed, loop and norm set stay); a new
    /// analysis completes the selected joint's clinical side.
    explicit ViewState(Document* document, QObject* parent = nullptr);

    Document& document() const { return *m_document; }
    /// The document's frame count (0 without content).
    int frameCount() const;

    /// The frame shown, 0 .. frameCount()-1 (0 without content).
    int frame() const { return m_frame; }
    /// Goes to `frame`, clamped to the document's frames; emits frameChanged when it changed.
    void setFrame(int frame);
    /// Stops playback and moves `delta` frames (clamped): the step buttons and keys.
    void stepFrames(int delta);
    /// Moves `seconds` (negative: back) in whole frames of the document's frame time, clamped; playback
    /// goes on from there (PageUp / PageDown).
    void stepSeconds(double seconds);
    /// The first and the last frame (Home / End); playback goes on from there.
    void goToStart() { setFrame(0); }
    void goToEnd() { setFrame(frameCount() - 1); }
    /// Whole frames in one second of the motion (at least 1): the frames PageUp / PageDown move.
    int framesPerSecond() const;

    bool isPlaying() const { return m_playing; }
    /// Starts or stops playback. Starting needs at least two frames; from the last frame it starts at 0.
    /// With a selected range, playback stays within it: from its last frame or from outside it, it
    /// starts at the range's first frame.
    void setPlaying(bool playing);
    void togglePlaying() { setPlaying(!m_playing); }
    /// Speed factor, kMinSpeed to kMaxSpeed (clamped).
    double speed() const { return m_speed; }
    void setSpeed(double factor);
    /// Whether playback starts again at frame 0 (the range's first) after the last frame (the range's
    /// last), else it stops there.
    bool loops() const { return m_loop; }
    void setLoop(bool loop);

    const Selection& selection() const { return m_selection; }
    /// The selected skeleton joint, -1 for none.
    int selectedJoint() const { return m_selection.joint; }
    /// Selects `selection` as given (a joint outside the skeleton counts as none); emits selectionChanged
    /// when it changed.
    void setSelection(const Selection& selection);
    /// Selects skeleton joint `joint` (-1: none), its clinical side from the analysis, no DOF.
    void selectJoint(int joint);
    /// Selects a DOF (a table cell): its clinical joint-side, the skeleton joint carrying it, the slot.
    void selectDof(const core::DofId& dof);
    void clearSelection() { setSelection({}); }

    /// The selected range of frames (0-based; empty: none), within the document's frames: set on the
    /// timeline (Shift+drag, its In / Out buttons); playback loops in it, and edits and exports may
    /// offer it. selectedRange() and range() are the same.
    FrameRange range() const { return m_range; }
    FrameRange selectedRange() const { return m_range; }
    /// Chooses frames [range.first, range.last], clamped to the document's frames; an empty range (or one
    /// outside the frames) clears it. Emits rangeChanged when it changed. The same as setSelectedRange().
    void setRange(FrameRange range);
    void setSelectedRange(FrameRange range) { setRange(range); }
    void clearRange() { setRange({}); }
    /// The frames playback runs over: the selected range, or all frames without one.
    FrameRange playRange() const;

    /// The norm set the analysis compares with (null until one is chosen).
    std::shared_ptr<const core::NormSet> normSet() const { return m_normSet; }
    /// Chooses a norm set; emits normSetChanged when it is another set (another id).
    void setNormSet(std::shared_ptr<const core::NormSet> norms);

signals:
    void frameChanged(int frame);
    /// Playing, speed or loop changed.
    void playbackChanged();
    void selectionChanged();
    /// The selected range changed (selectedRange()).
    void rangeChanged();
    void normSetChanged();

private:
    void onContentReset();
    void onAnalysisChanged();
    /// `s` made consistent with the document: the joint within the skeleton, the slot within 0..2.
    Selection normalised(Selection s) const;

    Document* m_document;
    int m_frame = 0;
    bool m_playing = false;
    double m_speed = 1.0;
    bool m_loop = true;
    Selection m_selection;
    FrameRange m_range;
    std::shared_ptr<const core::NormSet> m_normSet;
};

}  // namespace kinema::ui
