#pragma once
// The joint-angle chart, a view of the document and the view state: clinical angles in degrees over the
// clip's time in seconds, one lane per curve (the paper's five joints' sagittal angle, or the selected
// joint's three DOFs), left red and solid, right blue and dashed, over the chosen norm set's normal range
// (shaded), with the parts outside it under a halo in the table's severity colours and each episode's
// mark at its peak. A line shows the current frame with the angle where it crosses each curve. Long
// captures are drawn exactly: the min and max of every pixel column (core::columnRanges).
//
// Mouse: click or drag to move the current frame; a click on a curve selects its joint-side and DOF;
// wheel zooms time around the pointer, Ctrl+wheel zooms the angle of the lane under it, Shift+wheel and
// middle-drag pan. Keys: Home frames all, F frames the view state's range, +/- zoom, Left/Right pan, C shows one gait
// cycle in % (following the current frame).
//
// Bézier editing (E): keys are fitted (core::fitCurve) to the selected DOF over the frames in view and
// shown with their handles; click selects a key, Shift-click adds to the selection, a drag on empty space
// box-selects, dragging moves the selected keys (Shift locks the axis, Ctrl moves a tenth as far), Esc
// cancels a drag, Ctrl-click on the curve inserts a key without changing its shape, Delete removes the
// selected keys, arrow keys nudge them, dragging a selected key's handle turns its tangent (Alt-drag breaks
// it), Ctrl+C / Ctrl+V copy the selected keys and paste them at the current time. Every gesture is one undo
// step (SetDofCurveCommand on the document's undo stack): the body, the table and the joint editor follow
// while it is made.
//
// On a gait made from a curve set (a demo, a .cset) the paper's two cursor lines replace the frame's line:
// the left at the current frame, the right a part of the cycle later (half a cycle unless moved; the lock
// "right = left + 50 %" keeps it there), each with the angle where it crosses each curve; dragging them
// scrubs playback.

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include <QFont>
#include <QImage>
#include <QPointF>
#include <QSize>
#include <QTimer>
#include <QRectF>
#include <QWidget>

#include "core/ClinicalAngles.h"
#include "core/ColumnRanges.h"
#include "core/Curve.h"
#include "core/CurveEdit.h"
#include "core/CurveSet.h"

namespace kinema::ui {

class Document;
class GaitModel;
class ViewState;

namespace chart {
/// Margins and rows of the chart, from its font (chart::layoutFor, ChartSupport.h).
struct Layout {
    double legend = 0.0, axis = 0.0, left = 0.0, right = 0.0, title = 0.0, gap = 0.0;
};
}  // namespace chart

class ChartView : public QWidget {
    Q_OBJECT
public:
    /// One lane: a clinical joint's DOF (slot), both sides overlaid.
    struct Lane {
        core::ClinicalJoint joint = core::ClinicalJoint::Knee;
        int slot = 0;
        bool operator==(const Lane& o) const { return joint == o.joint && slot == o.slot; }
    };

    /// Observes `document` and `viewState` (not owned; they must outlive this).
    ChartView(Document* document, ViewState* viewState, QWidget* parent = nullptr);
    ~ChartView() override;

    /// The lanes shown: the selected clinical joint's three DOFs, or else the five joints' sagittal angle.
    std::vector<Lane> lanes() const;
    /// The time span in view, seconds.
    double viewStart() const { return m_viewStart; }
    double viewEnd() const { return m_viewEnd; }
    /// Shows [start, end] seconds (kept within the clip, at least two frames wide).
    void setTimeView(double start, double end);
    /// Home: the whole clip and every lane's whole angle range.
    void frameAll();
    /// F: the view state's range of frames (or the whole clip when there is none).
    void frameSelection();
    /// Multiplies the span in view by `factor` (< 1 zooms in) keeping time `aroundSeconds` in place.
    void zoomTime(double factor, double aroundSeconds);

    // The time axis in % of the gait cycle (ChartCycleAxis.cpp).
    /// The gait cycle the % axis shows, in seconds: on a gait baked from a curve set the cycle holding the
    /// current frame; on a capture the left foot's cycle (the gait analysis' cycles) holding it, or the
    /// nearest. Nullopt when there is none (no whole cycle, no gait analysis yet, no cycle found).
    std::optional<std::pair<double, double>> cycleWindow() const;
    /// Whether the time axis reads % of the gait cycle: the view is cycleWindow() and follows the current
    /// frame from cycle to cycle (C). Zooming, panning or Home go back to seconds.
    bool showsCyclePercent() const { return m_cyclePercent; }
    /// Turns the % axis on (false, with the reason in lastMessage(), when there is no cycle) or off (the
    /// view in seconds it left comes back).
    bool setCyclePercent(bool on);

    /// Larger text and lines, for a classroom projector (QSettings "chart/large").
    bool isLarge() const { return m_large; }
    void setLarge(bool large);

    // Bézier editing.
    /// E: fits keys to the selected DOF (the selected joint's sagittal angle when no DOF is chosen) over
    /// the frames in view and starts editing them. False (with the reason in lastMessage()) when there
    /// is no analysis, no clinical selection or the DOF is not available.
    bool startEditing();
    /// Ends editing (the edits stay, as undo steps).
    void stopEditing();
    bool isEditing() const { return m_edit != nullptr; }
    /// The curve being edited and where it is: null when not editing.
    const core::Curve* editedCurve() const;
    std::optional<core::DofId> editedDof() const;
    /// Indices of the selected keys of the edited curve.
    const std::set<std::size_t>& selectedKeys() const { return m_selectedKeys; }
    /// Deletes the selected keys (one undo step); a curve keeps at least two keys.
    void deleteSelectedKeys();
    /// Gives the selected keys `type` (V in Blender: auto-clamped, auto, aligned, free, vector, flat), one
    /// undo step.
    void setSelectedHandleType(core::HandleType type);
    /// Moves the one selected key to `time` (the curve's units: seconds of a capture, % of a gait cycle) and
    /// `valueDeg`, clamped between its neighbours; one undo step. False when not exactly one key is selected.
    bool setSelectedKey(double time, double valueDeg);
    /// On a gait's curve set whose DOF has a curve per side: the right side's curve becomes the left's, half a
    /// cycle later (the usual "copy left to right" of a symmetric gait; on the limping demo it cures the
    /// limp). One undo step. False, with the reason in lastMessage(), when it does not apply.
    bool copyLeftToRight();
    /// Whether copyLeftToRight() applies to the curve being edited.
    bool canCopyLeftToRight() const;
    /// True when the edited curve's times are % of the gait cycle (a curve set), false for seconds.
    bool editsGaitCycle() const;
    /// The last sentence for the user (why editing could not start, what a modifier does).
    QString lastMessage() const { return m_message; }

    // Geometry, for the tests and the tooltips.
    /// The plot rectangle of lane `index` (widget pixels); empty when there is no such lane.
    QRectF plotRect(int index) const;
    /// Where (seconds, degrees) is drawn in lane `index`.
    QPointF toPixel(int index, double seconds, double degrees) const;
    /// The time at a widget x.
    double secondsAt(double x) const;
    /// The angle at widget y in lane `index`.
    double degreesAt(int index, double y) const;

    /// Shows `model`'s gait events as lines through the lanes with handles at their tops (drag a handle to
    /// move its event; right-click to add or delete one; each edit one undo step). Not owned; may be null.
    void setGaitModel(GaitModel* model);
    /// The event whose handle is under `pos` (index into the model's events), or nullopt.
    std::optional<std::size_t> gaitEventAt(const QPointF& pos) const;
    /// Where the handle of event `index` is drawn (widget pixels), for the tests.
    QPointF gaitEventHandle(std::size_t index) const;

    // The gait-cycle cursor lines (ChartCursors.cpp).
    /// Whether the two cursor lines are shown: the motion is a gait baked from a curve set, analysed.
    bool showsCycleCursors() const;
    /// Where the cursor line of `side` is drawn (seconds): the left at the current frame, the right
    /// rightCursorOffsetPercent() of the gait cycle later (a cycle earlier when that is past the clip's end).
    double cycleCursorSeconds(core::Side side) const;
    /// That side's percent of its own gait cycle at its line (the right side's cycle begins half a cycle
    /// after the left's).
    double cycleCursorPercent(core::Side side) const;
    /// The angle where the line of side `line` crosses the `curve` side's curve of lane `index` (between
    /// frames: on the straight piece drawn between them); nullopt when that curve is not there.
    std::optional<double> cycleCursorAngle(core::Side line, int index, core::Side curve) const;
    /// How far after the left line the right line is, % of the cycle in [0, 100): 50 unless moved.
    double rightCursorOffsetPercent() const { return m_rightCursorOffset; }
    /// The lock "right = left + 50 %" (QSettings "chart/cursorLock"): the right line stays half a cycle after
    /// the left while either is dragged, and dragging the right moves the frame too.
    bool cursorsLocked() const { return m_cursorLock; }
    void setCursorsLocked(bool locked);
    /// Moves the right line by `percent` of the cycle (the keyboard's [ and ]); locked, the frame moves.
    void moveRightCursor(double percent);
    /// The cursor line whose x is within a few pixels of `pos` (in a lane), if any.
    std::optional<core::Side> cycleCursorAt(const QPointF& pos) const;

    // Keys and handles (ChartKeys.cpp).
    /// Ctrl+C: remembers the selected keys of the edited curve (their times relative to the first). False,
    /// with the reason in lastMessage(), when no key is selected.
    bool copySelectedKeys();
    /// Ctrl+V: adds the copied keys to the edited curve, the first at the current time (the frame: seconds of
    /// a capture, the edited side's % of a gait cycle), replacing keys at the same times; one undo step. It
    /// needs the same kind of curve as the copy (seconds or % of the cycle).
    bool pasteKeys();
    /// Whether pasteKeys() applies: keys copied and a curve of their kind edited.
    bool canPasteKeys() const;
    /// Unify tangents: the selected keys' handles Aligned again (the out handle's slope), one undo step.
    void unifySelectedTangents();
    /// Where handle `side` of key `index` is drawn (its first showing in view); nullopt when the key is not
    /// selected or not in view.
    std::optional<QPointF> keyHandlePosition(std::size_t index, core::HandleSide side) const;

signals:
    /// The cursor lock changed (the menu's check follows).
    void cursorsChanged();
    /// lastMessage() changed (for the status bar).
    void messageChanged(const QString& message);
    /// Editing started or stopped, or the selected keys changed.
    void editingChanged();

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;
    bool event(QEvent* event) override;

private:
    struct EditState;
    struct CurveCache;
    enum class Drag { None, Scrub, Pan, MoveKeys, Box, MoveEvent, MoveHandle, MoveCursor };

    void onContentReset();
    void onEditsOrAnalysis();
    double clipSeconds() const;
    double frameTime() const;
    /// The angle range drawn in lane `index` (data, norm band, and the user's angle zoom).
    std::pair<double, double> angleRange(int index) const;
    int laneAt(QPointF p) const;
    /// The DOF of the curve nearest to `p` within a few pixels (either side), if any.
    std::optional<core::DofId> curveAt(QPointF p) const;
    /// The edited curve's key nearest to `p` within a few pixels.
    std::optional<std::size_t> keyAt(QPointF p) const;
    int editedLane() const;
    /// Pushes the edit from the edited curve to `curve` (one undo command over the frames it changes, and
    /// `alsoFrames`), merging with the gesture's steps.
    void applyCurve(const core::Curve& curve, const QString& text, int gestureId, std::pair<int, int> alsoFrames = {0, -1});
    /// The frames whose values differ between two versions of the edited curve (empty when none).
    std::pair<int, int> changedFrames(const core::Curve& from, const core::Curve& to) const;
    /// The DOF's angles at frames [a, b] for the edited curve `curve`: the angles when editing began plus
    /// what the keys changed (curve minus the fitted curve).
    std::vector<double> valuesFor(const core::Curve& curve, int a, int b) const;
    /// Editing a gait's curve set: the set's curve of `dof` (or keys fitted to its first cycle).
    bool startEditingSet(const core::CurveSet& set, const core::DofId& dof);
    /// Where a key time of the edited curve shows: itself (a capture, seconds), or the seconds in every cycle
    /// in view (a curve set, % of the cycle).
    std::vector<double> keyDisplayTimes(double keyTime) const;
    /// A drag of `dtSeconds` in the edited curve's time units.
    double keyTimeDelta(double dtSeconds) const;
    /// The gait's curve set with the edited entry's curve replaced by `curve` (marked edited).
    std::shared_ptr<const core::CurveSet> setWithCurve(const core::Curve& curve) const;
    /// After an undo or redo: the set's curve again (the set follows the undo stack).
    void reloadFromSet();
    /// Shows `moved` live in the edit layer (and the set) until the drag ends; takeBackPreview() undoes it.
    void previewCurve(const core::Curve& moved);
    void takeBackPreview();
    void moveSelectedKeys(double dtSeconds, double dDegrees, const QString& text, int gestureId);
    void setMessage(const QString& message);
    /// A drag that previews a change of the edited curve (keys or a handle).
    bool draggingCurve() const { return m_drag == Drag::MoveKeys || m_drag == Drag::MoveHandle; }
    /// A step of a key or handle drag changed the curve: repainted with the step's analysis, which follows
    /// within milliseconds (onEditsOrAnalysis), or after kEditRepaintWaitMs without one, so that the chart,
    /// the 3D view and the table reach the screen in one window update per step (docs/performance.md).
    void updateAfterEdit();
    static constexpr int kEditRepaintWaitMs = 40;
    /// Starts a previewed curve drag (atPress, the gesture id).
    void beginCurveDrag(Drag drag);
    /// The selected key's handle under `p`.
    std::optional<std::pair<std::size_t, core::HandleSide>> handleAt(QPointF p) const;
    /// Every place handle `side` of key `index` is drawn (one per cycle in view).
    std::vector<QPointF> handlePositions(std::size_t index, core::HandleSide side) const;
    /// A drag step of the handle to widget point `p` (Alt: `breakTangent`).
    void dragHandleTo(QPointF p, bool breakTangent);
    /// A drag step of cursor line m_draggedCursor to widget x.
    void dragCursorTo(double x);
    /// The time of key clipboard's paste: the current frame in the edited curve's units.
    double currentCurveTime() const;
    void paintCycleCursors(class QPainter& p, int index, const Lane& lane) const;
    QString episodesText(const core::DofId& dof) const;
    double scale() const;
    /// Whether the lanes are too short for a title row above each (the titles go inside the plots).
    bool compactTitles() const;
    /// The margins and rows of the chart (chart::layoutFor of the scaled font) and compactTitles(), measured
    /// once per font, size and lane count: toPixel() and plotRect() run for every gait event of every lane
    /// of every repaint, and measuring text each time made the gait marks of a long walk 15 % of a drag step.
    struct Metrics {
        QFont font;
        QSize size;
        std::size_t lanes = 0;
        chart::Layout layout;
        bool compact = false;
    };
    const Metrics& metrics() const;

    void paintLane(class QPainter& p, int index, const Lane& lane) const;
    /// The current frame's line in lane `index` and the angles where it crosses the curves.
    void paintCursor(class QPainter& p, int index, const Lane& lane) const;
    /// Each pixel column's samples of `dof` in the view (for the lanes' curves, computed together, cached).
    const std::vector<core::ColumnRange>& denseColumns(const core::DofId& dof, int columns) const;
    void paintEditedCurve(class QPainter& p) const;
    void paintTimeAxis(class QPainter& p) const;
    /// The % axis under the lanes at `y` (ChartCycleAxis.cpp).
    void paintCycleAxis(class QPainter& p, double y) const;
    /// Shows cycleWindow() (the % axis' view), if it is not shown already.
    void showCycleWindow();
    /// A view set by the user (zoom, pan, Home): the % axis ends.
    void leaveCycleAxis();
    /// With the % axis: `seconds` moved by whole cycles into the cycle shown.
    double wrapIntoCycleWindow(double seconds) const;
    void paintLegend(class QPainter& p) const;
    /// The gait events (ChartGaitEvents.cpp): a line per event through every lane, handles on top.
    void paintGaitEvents(class QPainter& p) const;

    Document* m_document;
    ViewState* m_viewState;
    GaitModel* m_gait = nullptr;
    std::size_t m_draggedEvent = 0;   ///< with Drag::MoveEvent
    double m_draggedEventFrame = 0.0;
    double m_viewStart = 0.0;
    double m_viewEnd = 1.0;
    /// Per lane (by joint and slot) the user's angle zoom: a range that replaces the automatic one.
    std::vector<std::pair<Lane, std::pair<double, double>>> m_angleZoom;
    bool m_large = false;
    bool m_cyclePercent = false;
    bool m_showingCycle = false;  ///< showCycleWindow() is setting the view
    std::pair<double, double> m_viewBeforeCycle{0.0, 1.0};

    std::unique_ptr<CurveCache> m_curveCache;
    /// What the drawn layer shows: it is drawn again when any of this changes.
    struct LayerKey {
        std::uint64_t analysis = ~std::uint64_t{0};
        double viewStart = 0.0, viewEnd = 0.0;
        QSize size;
        double dpr = 1.0;
        bool large = false;
        int selectedSide = -1, selectedSlot = -1;
        std::pair<double, double> ghostRange{};
        std::size_t keys = 0;
        bool operator==(const LayerKey& o) const {
            return analysis == o.analysis && viewStart == o.viewStart &&
                   viewEnd == o.viewEnd && size == o.size && dpr == o.dpr && large == o.large &&
                   selectedSide == o.selectedSide && selectedSlot == o.selectedSlot && ghostRange == o.ghostRange &&
                   keys == o.keys;
        }
    };
    mutable LayerKey m_layerKey;
    mutable std::optional<Metrics> m_metrics;
    QTimer m_editRepaint;  ///< updateAfterEdit's repaint, when no analysis comes
    std::uint64_t m_analysisGeneration = 0;  ///< counts the analyses (and contents) shown
    mutable QImage m_layer;
    std::unique_ptr<EditState> m_edit;
    std::set<std::size_t> m_selectedKeys;
    QString m_message;

    Drag m_drag = Drag::None;
    QPointF m_pressPos;
    QPointF m_lastPos;
    int m_gestureId = 0;
    int m_nextGesture = 1;
    int m_undoIndexAtPress = 0;
    bool m_applying = false;  ///< our own edit is being pushed (do not drop the keys)
    // The cursor lines, the handle being dragged, the copied keys.
    double m_rightCursorOffset = 50.0;  ///< % of the cycle
    bool m_cursorLock = true;
    core::Side m_draggedCursor = core::Side::Left;
    std::pair<std::size_t, core::HandleSide> m_draggedHandle{0, core::HandleSide::Out};
    std::vector<core::Key> m_copiedKeys;  ///< times relative to the first
    std::optional<core::TimeBase> m_copiedTimeBase;
};

}  // namespace kinema::ui
