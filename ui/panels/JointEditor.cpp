#include "ui/panels/JointEditor.h"

#include <algorithm>
#include <cmath>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QStringList>
#include <QVBoxLayout>

#include "core/ClinicalEdit.h"
#include "core/Error.h"
#include "core/Rounding.h"
#include "ui/document/Document.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/SetChannelValuesCommand.h"
#include "ui/document/ViewState.h"
#include "ui/document/Vocabulary.h"

namespace kinema::ui {

JointEditor::JointEditor(Document* document, ViewState* viewState, QWidget* parent)
    : QWidget(parent), m_document(document), m_viewState(viewState), m_title(new QLabel(this)), m_beyond(new QCheckBox(this)),
      m_grid(new QGridLayout) {
    auto* layout = new QVBoxLayout(this);
    m_title->setWordWrap(true);
    layout->addWidget(m_title);
    layout->addLayout(m_grid);
    m_beyond->setText(tr("Allow beyond the norm"));
    m_beyond->setObjectName(QStringLiteral("allowBeyond"));
    m_beyond->setToolTip(tr("Off: values are limited to the norm set's range"));
    layout->addWidget(m_beyond);
    auto* hint = new QLabel(tr("<small>Type a value, turn the wheel, or drag a label up/down (Shift: fine). Edits "
                               "go to the edit layer (Edit ▸ Undo); captured data is never changed.</small>"), this);
    hint->setWordWrap(true);
    layout->addWidget(hint);
    layout->addStretch(1);
    connect(m_beyond, &QCheckBox::toggled, this, [this] {
        clearNotes();
        applyRanges();
    });
    connect(document, &Document::contentReset, this, [this] { setJoint(-1); });
    connect(document, &Document::framesChanged, this, [this](int first, int last) {
        if (m_frame >= first && m_frame <= last) refresh();
    });
    connect(document, &Document::analysisChanged, this, [this] { rebuild(); });
    if (viewState) {
        m_joint = viewState->selectedJoint();
        m_frame = viewState->frame();
        connect(viewState, &ViewState::selectionChanged, this, [this] { setJoint(m_viewState->selectedJoint()); });
        connect(viewState, &ViewState::frameChanged, this, &JointEditor::setFrame);
    }
    rebuild();
}

void JointEditor::setJoint(int joint) {
    if (joint == m_joint) return;
    m_joint = joint;
    ++m_gesture;
    rebuild();
}

void JointEditor::setFrame(int frame) {
    if (frame == m_frame) return;
    m_frame = frame;
    ++m_gesture;
    clearNotes();
    refresh();
}

void JointEditor::rebuild() {
    // A new analysis (after each edit) rebuilds the fields of the same joint: its notes stay.
    QStringList notes;
    for (auto& f : m_fields) {
        notes << (m_notesJoint == m_joint ? f.note->text() : QString());
        delete f.label;
        delete f.spin;
        delete f.note;
    }
    m_notesJoint = m_joint;
    m_fields.clear();
    m_clinical = false;
    m_channelJoint = -1;
    if (!m_document->hasContent() || m_joint < 0 || m_joint >= m_document->skeleton().jointCount()) {
        m_title->setText(tr("Click a joint in the 3D view or the table to edit it."));
        m_beyond->setEnabled(false);
        return;
    }
    const core::Skeleton& s = m_document->skeleton();
    auto analysis = m_document->analysis();
    const auto target = analysis ? analysis->targetOf(m_joint) : std::nullopt;
    if (target && s.joint(m_joint).rotationCount == 3) {
        m_clinical = true;
        m_clinicalJoint = target->joint;
        m_side = target->side;
        m_channelJoint = m_joint;
        m_title->setText(tr("<b>%1</b> — %2, clinical angles (degrees)")
                             .arg(QString::fromStdString(s.joint(m_joint).name).toHtmlEscaped(),
                                  shownJointSide(target->joint, target->side)));
        for (int slot = 0; slot < 3; ++slot) {
            Field f;
            f.slotOrColumn = slot;
            const core::NormLimit lim = analysis->norms().effectiveLimit(target->joint, slot);
            f.minDeg = lim.minDeg.value_or(-180.0);
            f.maxDeg = lim.maxDeg.value_or(180.0);
            f.label = new QLabel(shownDofName(target->joint, slot), this);
            f.label->setToolTip(tr("Normal range %1 … %2° (%3)")
                                    .arg(localNumber(f.minDeg, 0), localNumber(f.maxDeg, 0), vocabulary(analysis->norms().name)));
            m_fields.push_back(f);
        }
    } else {
        m_channelJoint = m_joint;
        const core::Joint& j = s.joint(m_joint);
        m_title->setText(tr("<b>%1</b> — no clinical angle here: raw rotation channels (degrees, file axes)")
                             .arg(QString::fromStdString(j.name).toHtmlEscaped()));
        for (int k = 0; k < j.rotationCount; ++k) {
            Field f;
            f.slotOrColumn = j.rotationColumn[static_cast<std::size_t>(k)];
            f.label = new QLabel(tr("%1rotation", "a BVH rotation channel: Xrotation").arg(QChar('X' + static_cast<int>(j.rotationAxes[static_cast<std::size_t>(k)]))), this);
            m_fields.push_back(f);
        }
    }
    m_beyond->setEnabled(m_clinical);
    for (std::size_t i = 0; i < m_fields.size(); ++i) {
        Field& f = m_fields[i];
        f.spin = new QDoubleSpinBox(this);
        f.spin->setObjectName(QStringLiteral("dofField%1").arg(i));
        f.spin->setDecimals(1);
        f.spin->setRange(-kTypingLimitDeg, kTypingLimitDeg);
        f.spin->setSingleStep(kStepDeg);
        f.spin->setSuffix(QStringLiteral("°"));
        f.spin->setKeyboardTracking(false);
        f.spin->setAccelerated(true);
        f.label->setCursor(Qt::SizeVerCursor);
        f.label->installEventFilter(this);
        f.note = new QLabel(i < static_cast<std::size_t>(notes.size()) ? notes[static_cast<int>(i)] : QString(), this);
        f.note->setObjectName(QStringLiteral("dofNote%1").arg(i));
        f.note->setWordWrap(true);
        QFont noteFont = f.note->font();
        noteFont.setItalic(true);
        f.note->setFont(noteFont);
        f.note->setVisible(!f.note->text().isEmpty());
        // The note right under its field, over the whole width (a dock is narrow); column 2 takes the
        // width left so that the label and the field keep theirs.
        const int row = 2 * static_cast<int>(i);
        m_grid->addWidget(f.label, row, 0);
        m_grid->addWidget(f.spin, row, 1);
        m_grid->addWidget(f.note, row + 1, 0, 1, 3);
        m_grid->setColumnStretch(2, 1);
        const int index = static_cast<int>(i);
        connect(f.spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, index](double v) {
            if (m_updating) return;
            Field& edited = m_fields[static_cast<std::size_t>(index)];
            const double c = clamped(index, v);
            if (c != v) {
                m_updating = true;
                edited.spin->setValue(c);
                m_updating = false;
            }
            if (c != edited.spin->property("current").toDouble()) onValueEdited(index, c);
        });
        connect(f.spin, &QDoubleSpinBox::editingFinished, this, [this] { ++m_gesture; });
    }
    refresh();
}

JointEditor::~JointEditor() {
    for (Field& f : m_fields)
        if (f.spin) f.spin->disconnect(this);
}

void JointEditor::refresh() {
    if (m_fields.empty() || !m_document->hasContent()) return;
    m_updating = true;
    const int frame = std::clamp(m_frame, 0, m_document->frameCount() - 1);
    if (m_clinical) {
        auto analysis = m_document->analysis();
        double angles[core::kAngleColumnCount];
        const double* previous = analysis->angles().frameCount() > static_cast<std::size_t>(frame)
                                     ? analysis->angles().frame(static_cast<std::size_t>(frame))
                                     : nullptr;
        core::computeClinicalAngles(analysis->calibration(), m_document->poses().rotations(static_cast<std::size_t>(frame)),
                                    previous, angles);
        for (auto& f : m_fields) f.spin->setProperty("current", angles[core::angleColumn(m_clinicalJoint, m_side, f.slotOrColumn)]);
    } else {
        for (auto& f : m_fields) f.spin->setProperty("current", m_document->motion().value(static_cast<std::size_t>(frame), static_cast<std::size_t>(f.slotOrColumn)));
    }
    m_updating = false;
    applyRanges();
}

void JointEditor::applyRanges() {
    m_updating = true;
    for (auto& f : m_fields) {
        const double v = f.spin->property("current").toDouble();
        const bool limited = m_clinical && !m_beyond->isChecked();
        // Keep a value that is already outside the norm visible as it is.
        f.lowDeg = limited ? std::min(f.minDeg, v) : -kWidestDeg;
        f.highDeg = limited ? std::max(f.maxDeg, v) : kWidestDeg;
        f.spin->setValue(core::withoutNegativeZero(v));  // the box rounds to 0.1 anyway: no "-0.0"
    }
    m_updating = false;
}

std::pair<double, double> JointEditor::fieldLimits(int i) const {
    const Field& f = m_fields[static_cast<std::size_t>(i)];
    return {f.lowDeg, f.highDeg};
}

namespace {
/// "145" for a whole number of degrees, else "12.5" (the field's 0.1°).
QString degreesNumber(double deg) { return localNumber(deg, deg == std::round(deg) ? 0 : 1); }
}  // namespace

double JointEditor::clamped(int fieldIndex, double value) {
    Field& f = m_fields[static_cast<std::size_t>(fieldIndex)];
    const double c = std::clamp(value, f.lowDeg, f.highDeg);
    if (c == value) {
        f.note->clear();
        f.note->hide();
        return value;
    }
    f.note->show();
    const bool limited = m_clinical && !m_beyond->isChecked();
    const double normLimit = value > f.highDeg ? f.maxDeg : f.minDeg;
    if (limited && c == normLimit)
        f.note->setText(tr("clamped to %1°, the limit of %2 %3")
                            .arg(degreesNumber(c), shownJointSide(m_clinicalJoint, m_side), shownDofName(m_clinicalJoint, f.slotOrColumn)));
    else if (limited)
        f.note->setText(tr("kept at %1°: already beyond %2°, the limit of %3 %4")
                            .arg(degreesNumber(c), degreesNumber(normLimit), shownJointSide(m_clinicalJoint, m_side),
                                 shownDofName(m_clinicalJoint, f.slotOrColumn)));
    else
        f.note->setText(tr("clamped to %1°, the widest angle here").arg(degreesNumber(c)));
    return c;
}

void JointEditor::clearNotes() {
    for (auto& f : m_fields) {
        f.note->clear();
        f.note->hide();
    }
}

void JointEditor::onValueEdited(int fieldIndex, double value) {
    if (!m_document->hasContent() || m_channelJoint < 0) return;
    const int frame = std::clamp(m_frame, 0, m_document->frameCount() - 1);
    Field& edited = m_fields[static_cast<std::size_t>(fieldIndex)];
    std::vector<ChannelValue> values;
    QString what;
    try {
        if (m_clinical) {
            auto analysis = m_document->analysis();
            glm::dvec3 desired;
            for (int k = 0; k < 3; ++k) desired[k] = m_fields[static_cast<std::size_t>(k)].spin->property("current").toDouble();
            desired[edited.slotOrColumn] = value;
            values = core::clinicalFrameEdit(m_document->skeleton(), analysis->calibration(),
                                             m_document->motion().frame(static_cast<std::size_t>(frame)),
                                             m_clinicalJoint, m_side, desired);
        } else {
            values.push_back({edited.slotOrColumn, value});
        }
    } catch (const Error&) {
        return;  // the joint cannot be solved: leave the pose unchanged
    }
    what = tr("Edit %1 %2 at frame %3").arg(QString::fromStdString(m_document->skeleton().joint(m_joint).name), edited.label->text()).arg(frame + 1);
    edited.spin->setProperty("current", value);
    m_document->undoStack()->push(new SetChannelValuesCommand(m_document, frame, std::move(values), what, m_gesture * 8 + fieldIndex + 1));
}

bool JointEditor::eventFilter(QObject* watched, QEvent* event) {
    for (std::size_t i = 0; i < m_fields.size(); ++i) {
        if (watched != m_fields[i].label) continue;
        auto* e = dynamic_cast<QMouseEvent*>(event);  // a label gets other events too (UBSan: bad downcast)
        if (!e) break;
        if (event->type() == QEvent::MouseButtonPress && e->button() == Qt::LeftButton) {
            m_dragField = static_cast<int>(i);
            m_dragY = e->pos().y();
            m_dragStart = m_fields[i].spin->value();
            m_dragFine = e->modifiers() & Qt::ShiftModifier;
            ++m_gesture;
            return true;
        }
        if (event->type() == QEvent::MouseMove && m_dragField == static_cast<int>(i)) {
            const bool fine = e->modifiers() & Qt::ShiftModifier;
            if (fine != m_dragFine) {  // Shift pressed or let go: go on from here, without a jump
                m_dragFine = fine;
                m_dragY = e->pos().y();
                m_dragStart = m_fields[i].spin->value();
            }
            const Field& f = m_fields[i];
            const double span = m_clinical && !m_beyond->isChecked() ? f.maxDeg - f.minDeg : 2.0 * kWidestDeg;
            const double degPerPx = span / kDragRangePx * (fine ? kFineDragFactor : 1.0);
            const double v = m_dragStart + (m_dragY - e->pos().y()) * degPerPx;
            f.spin->setValue(std::round(v * 10.0) / 10.0);  // the field's 0.1°
            return true;
        }
        if (event->type() == QEvent::MouseButtonRelease && m_dragField == static_cast<int>(i)) {
            m_dragField = -1;
            ++m_gesture;
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

}  // namespace kinema::ui
