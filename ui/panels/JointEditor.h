#pragma once
// The numeric joint editor (the source paper's "place" fields): for the selected joint, one field per
// DOF with its value at the current frame. Type, turn the mouse wheel or drag the field's label
// (up = more; the whole range over kDragRangePx pixels, Shift for a tenth of that) to change it; values
// stay within the norm set's range unless "Allow beyond the norm" is on: a value typed beyond it is
// clamped to the limit and a note beside the field says so ("clamped to 145°, the limit of left knee
// flexion"). Each change is an undoable edit in the document's edit layer, never a change of captured data.

#include <utility>
#include <vector>

#include <QWidget>

#include "core/ClinicalAngles.h"

class QCheckBox;
class QDoubleSpinBox;
class QGridLayout;
class QLabel;

namespace kinema::ui {

class Document;
class ViewState;

class JointEditor : public QWidget {
    Q_OBJECT
public:
    /// Edits `document`; with a `viewState` (neither owned; both must outlive this) it follows that one's
    /// selected joint and frame, else setJoint() and setFrame() say what to show.
    explicit JointEditor(Document* document, ViewState* viewState = nullptr, QWidget* parent = nullptr);
    /// Disconnects the fields first: a focused field's editingFinished on its destruction (after this
    /// class's part is gone) must not reach the editor.
    ~JointEditor() override;

    /// The joint being edited (skeleton index, -1 for none) and the frame shown.
    void setJoint(int joint);
    void setFrame(int frame);
    int joint() const { return m_joint; }
    /// Re-reads the values (after an undo, a new analysis).
    void refresh();

    int fieldCount() const { return static_cast<int>(m_fields.size()); }
    QDoubleSpinBox* field(int i) const { return m_fields[static_cast<std::size_t>(i)].spin; }
    QCheckBox* beyondToggle() const { return m_beyond; }
    QLabel* fieldLabel(int i) const { return m_fields[static_cast<std::size_t>(i)].label; }
    /// The note beside field `i`: why the value shown is not the one typed (empty when it is).
    QLabel* fieldNote(int i) const { return m_fields[static_cast<std::size_t>(i)].note; }
    /// The limits a value of field `i` is clamped to, degrees: the norm's range (widened to include the
    /// value shown when that is already beyond it), or ±kWidestDeg when not limited.
    std::pair<double, double> fieldLimits(int i) const;
    /// True when the fields are clinical angles (else raw rotation channels).
    bool isClinical() const { return m_clinical; }
    /// Step of the wheel and of the arrow keys, degrees.
    static constexpr double kStepDeg = 1.0;
    /// A label drag over this many pixels goes over the field's whole range (the norm's, or kWidestDeg
    /// each way); Shift: a tenth of that (kFineDragFactor).
    static constexpr double kDragRangePx = 300.0;
    static constexpr double kFineDragFactor = 0.1;
    /// The widest value of a field that is not limited by a norm, degrees (either sign).
    static constexpr double kWidestDeg = 360.0;
    /// What the field lets one type (beyond every limit, so that a typed value is clamped and said so,
    /// not cut to its first digits), degrees.
    static constexpr double kTypingLimitDeg = 9999.0;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Field {
        QLabel* label = nullptr;
        QDoubleSpinBox* spin = nullptr;
        QLabel* note = nullptr;  ///< "clamped to 145°, ..." beside the field
        int slotOrColumn = 0;  ///< clinical slot, or channel column in raw mode
        double minDeg = -180.0, maxDeg = 180.0;   ///< the norm's range (clinical fields)
        double lowDeg = -kWidestDeg, highDeg = kWidestDeg;  ///< what a value is clamped to (applyRanges)
    };
    void rebuild();
    void applyRanges();
    void onValueEdited(int fieldIndex, double value);
    /// The field's value clamped to its limits; sets or clears its note.
    double clamped(int fieldIndex, double value);
    void clearNotes();

    Document* m_document;
    ViewState* m_viewState;
    int m_joint = -1;
    int m_frame = 0;
    bool m_clinical = false;
    core::ClinicalJoint m_clinicalJoint = core::ClinicalJoint::Hip;
    core::Side m_side = core::Side::Left;
    int m_channelJoint = -1;  ///< the skeleton joint whose channels are written
    int m_gesture = 1;
    bool m_updating = false;
    int m_dragField = -1;
    int m_dragY = 0;
    double m_dragStart = 0.0;
    bool m_dragFine = false;  ///< the drag's Shift state at its anchor
    int m_notesJoint = -1;    ///< the joint the fields' notes are about
    QLabel* m_title;
    QCheckBox* m_beyond;
    QGridLayout* m_grid;
    std::vector<Field> m_fields;
};

}  // namespace kinema::ui
