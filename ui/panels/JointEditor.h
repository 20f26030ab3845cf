#pragma once
// The numeric joint editor (the source paper's "place" fields): for the selected joint, one field per
// DOF with its value at the current frame. Type, turn the mouse wheel or drag the field's label
// (up = more) to change it; values stay within the norm set's range unless "Allow beyond the norm" is
// on. Each change is an undoable edit in the document's edit layer, never a change of captured data.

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

    /// The joint being edited (skeleton index, -1 for none) and the frame shown.
    void setJoint(int joint);
    void setFrame(int frame);
    int joint() const { return m_joint; }
    /// Re-reads the values (after an undo, a new analysis).
    void refresh();

    int fieldCount() const { return static_cast<int>(m_fields.size()); }
    QDoubleSpinBox* field(int i) const { return m_fields[static_cast<std::size_t>(i)].spin; }
    QCheckBox* beyondToggle() const { return m_beyond; }
    /// True when the fields are clinical angles (else raw rotation channels).
    bool isClinical() const { return m_clinical; }
    /// Step of the wheel and of a drag by 4 pixels, degrees.
    static constexpr double kStepDeg = 1.0;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Field {
        QLabel* label = nullptr;
        QDoubleSpinBox* spin = nullptr;
        int slotOrColumn = 0;  ///< clinical slot, or channel column in raw mode
        double minDeg = -180.0, maxDeg = 180.0;
    };
    void rebuild();
    void applyRanges();
    void onValueEdited(int fieldIndex, double value);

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
    QLabel* m_title;
    QCheckBox* m_beyond;
    QGridLayout* m_grid;
    std::vector<Field> m_fields;
};

}  // namespace kinema::ui
