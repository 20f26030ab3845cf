// ChartView: Bézier editing of a capture's curve or of a gait curve set's (see ChartView.h).
#include "ui/chart/ChartView.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QHelpEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QSettings>
#include <QToolTip>
#include <QUndoStack>
#include <QWheelEvent>

#include "core/ColumnRanges.h"
#include "core/CurveEdit.h"
#include "core/CurveFit.h"
#include "core/Error.h"
#include "core/Rounding.h"
#include "ui/document/Document.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/RangeStateStyle.h"
#include "ui/document/SetDofCurveCommand.h"
#include "ui/document/SetGaitSetCommand.h"
#include "ui/document/ViewState.h"
#include "ui/document/Vocabulary.h"
#include "ui/chart/ChartSupport.h"

namespace kinema::ui {
using namespace chart;

std::optional<std::size_t> ChartView::keyAt(QPointF p) const {
    const int lane = editedLane();
    if (lane < 0) return std::nullopt;
    std::optional<std::size_t> best;
    double bestDistance = kPickPixels * scale() + 2.0;
    const auto& keys = m_edit->curve.keys();
    for (std::size_t i = 0; i < keys.size(); ++i)
        for (double t : keyDisplayTimes(keys[i].time)) {
            const QPointF k = toPixel(lane, t, keys[i].value);
            const double d = std::hypot(k.x() - p.x(), k.y() - p.y());
            if (d <= bestDistance) bestDistance = d, best = i;
        }
    return best;
}

std::vector<double> ChartView::keyDisplayTimes(double keyTime) const {
    if (!m_edit->setMode) return {keyTime};
    // Every cycle in view: cycle k shows percent p at (k * 100 + p + phase) / 100 cycles.
    std::vector<double> out;
    const double c = m_edit->cycleSeconds;
    const int k0 = static_cast<int>(std::floor(m_viewStart / c)) - 1, k1 = static_cast<int>(std::ceil(m_viewEnd / c)) + 1;
    for (int k = k0; k <= k1; ++k) {
        const double t = (k * core::kCyclePercent + keyTime + m_edit->phasePercent) / core::kCyclePercent * c;
        if (t >= m_viewStart - 1e-9 && t <= m_viewEnd + 1e-9 && t >= 0.0 && t <= clipSeconds() + 1e-9) out.push_back(t);
    }
    return out;
}

double ChartView::keyTimeDelta(double dtSeconds) const {
    return m_edit && m_edit->setMode ? dtSeconds / m_edit->cycleSeconds * core::kCyclePercent : dtSeconds;
}

std::shared_ptr<const core::CurveSet> ChartView::setWithCurve(const core::Curve& curve) const {
    auto set = std::make_shared<core::CurveSet>(*m_document->gaitSet());
    const core::CurveEntry* old = set->find(m_edit->setJoint, m_edit->setSide, m_edit->setDof);
    core::CurveEntry entry = old ? *old : core::CurveEntry{};
    entry.joint = m_edit->setJoint;
    entry.side = m_edit->setSide;
    entry.dof = m_edit->setDof;
    entry.curve = curve;
    entry.edited = true;
    set->set(std::move(entry));
    return set;
}

void ChartView::reloadFromSet() {
    const auto set = m_document->gaitSet();
    const core::CurveEntry* e = set ? set->find(m_edit->setJoint, m_edit->setSide, m_edit->setDof) : nullptr;
    if (!e || e->side != m_edit->setSide) {
        stopEditing();
        setMessage(tr("Curve editing ended: the curve is no longer in the gait's curve set."));
        return;
    }
    if (e->curve.size() != m_edit->curve.size()) m_selectedKeys.clear();
    m_edit->curve = e->curve;
    emit editingChanged();
    update();
}

void ChartView::previewCurve(const core::Curve& moved) {
    // A live preview in the edit layer (the body, the table and the editor follow); the release makes it one
    // undo step, Esc takes it back.
    try {
        if (m_edit->setMode) {
            const auto set = setWithCurve(moved);
            const core::EditRegion region = m_document->gaitSetEdit(*set);
            if (!m_edit->before) {
                m_edit->before = m_document->editRegion(region.columns, region.first, region.last);
                m_edit->setBefore = m_document->gaitSet();
            }
            m_document->applyEdits(region);
            m_applying = true;
            m_document->setGaitSet(set);
            m_applying = false;
        } else {
            // Only the frames the moved keys change (and those an earlier step of the drag changed) are
            // solved and posed: a step stays cheap on a long clip.
            const std::pair<int, int> changed = changedFrames(m_edit->atPress, moved);
            auto& d = m_edit->dirty;
            if (changed.second >= changed.first)
                d = d.second < d.first ? changed : std::pair{std::min(d.first, changed.first), std::max(d.second, changed.second)};
            if (d.second >= d.first) {
                const core::EditRegion region = m_document->dofCurveEdit(m_edit->dof, d.first, valuesFor(moved, d.first, d.second));
                if (!m_edit->before)
                    m_edit->before = m_document->editRegion(region.columns, static_cast<std::size_t>(m_edit->first),
                                                            static_cast<std::size_t>(m_edit->last));
                m_document->applyEdits(region);
            }
        }
        m_edit->curve = moved;
    } catch (const std::exception& e) {
        setMessage(tr("The curve could not be applied: %1").arg(QString::fromStdString(e.what())));
    }
}

void ChartView::takeBackPreview() {
    if (!m_edit || !m_edit->before) return;
    m_document->applyEdits(*m_edit->before);
    m_edit->before.reset();
    if (m_edit->setMode && m_edit->setBefore) {
        m_applying = true;
        m_document->setGaitSet(m_edit->setBefore);
        m_applying = false;
        m_edit->setBefore.reset();
    }
}

// ---- editing ----

bool ChartView::startEditing() {
    const auto analysis = m_document->analysis();
    const Selection& s = m_viewState->selection();
    if (!analysis) {
        setMessage(tr("Curves can be edited once the analysis is there."));
        return false;
    }
    if (!s.clinical) {
        setMessage(tr("Choose a joint first (click its curve, its row in the table or the joint in the 3D view)."));
        return false;
    }
    const core::DofId dof = s.dof().value_or(core::DofId{s.clinical->joint, s.clinical->side, 0});
    if (!analysis->angles().available(dof.joint, dof.side)) {
        setMessage(tr("The %1 has no clinical angles in this motion.").arg(shownJointSide(dof.joint, dof.side)));
        return false;
    }
    if (const auto set = m_document->gaitSet()) return startEditingSet(*set, dof);
    const int frames = m_document->frameCount();
    int first = std::clamp(static_cast<int>(std::ceil(m_viewStart / frameTime() - 1e-9)), 0, frames - 1);
    int last = std::clamp(static_cast<int>(std::floor(m_viewEnd / frameTime() + 1e-9)), 0, frames - 1);
    if (last - first + 1 > kMaxEditFrames) {
        setMessage(tr("Zoom in to at most %1 frames to edit a curve (%2 are in view).").arg(kMaxEditFrames).arg(last - first + 1));
        return false;
    }
    if (last - first < 2) {
        setMessage(tr("At least three frames must be in view to edit a curve."));
        return false;
    }
    std::vector<double> times, values;
    for (int f = first; f <= last; ++f) {
        const double v = analysis->angles().value(static_cast<std::size_t>(f), dof);
        if (std::isnan(v)) continue;
        times.push_back(f * frameTime());
        values.push_back(v);
    }
    try {
        core::FitResult fit = core::fitCurve(times, values, core::TimeBase::ClipSeconds);
        auto edit = std::make_unique<EditState>();
        edit->dof = dof;
        edit->first = first;
        edit->last = last;
        edit->curve = fit.curve;
        for (int f = first; f <= last; ++f) {
            edit->ghost.push_back(analysis->angles().value(static_cast<std::size_t>(f), dof));
            edit->fitted.push_back(fit.curve.evaluate(f * frameTime()));
        }
        const int carrier = core::channelJoint(analysis->calibration(), dof.joint, dof.side);
        edit->ghostIsCaptured = true;
        if (carrier >= 0) {
            const core::Joint& j = m_document->skeleton().joints()[static_cast<std::size_t>(carrier)];
            for (const core::ChannelSpan& span : m_document->edits().spans())
                if (span.column >= j.firstChannel && span.column < j.firstChannel + static_cast<int>(j.channels.size()))
                    edit->ghostIsCaptured = false;
        }
        for (double v : edit->ghost)
            if (!std::isnan(v)) edit->ghostRange = {std::min(edit->ghostRange.first, v), std::max(edit->ghostRange.second, v)};
        m_edit = std::move(edit);
        m_selectedKeys.clear();
        m_viewState->selectDof(dof);
        emit editingChanged();
        setMessage(tr("Editing the %1 %2: %3 keys fitted within %4° (RMS %5°). Drag keys; Shift locks the axis, "
                      "Ctrl moves finely, Ctrl-click adds a key, Delete removes, Esc cancels a drag.")
                       .arg(shownJointSide(dof.joint, dof.side),
                            shownDofName(dof.joint, dof.slot))
                       .arg(fit.statistics.keyCount)
                       .arg(fit.statistics.maxErrorDeg, 0, 'f', 2)
                       .arg(fit.statistics.rmsDeg, 0, 'f', 2));
    } catch (const std::exception& e) {
        setMessage(tr("Could not fit keys to this curve: %1").arg(QString::fromStdString(e.what())));
        return false;
    }
    update();
    return true;
}

bool ChartView::startEditingSet(const core::CurveSet& set, const core::DofId& dof) {
    const std::string joint(core::toString(dof.joint)), side(core::toString(dof.side)), dofName(core::dofName(dof.joint, dof.slot));
    auto edit = std::make_unique<EditState>();
    edit->setMode = true;
    edit->dof = dof;
    edit->first = 0;
    edit->last = m_document->frameCount() - 1;
    edit->setJoint = joint;
    edit->setDof = dofName;
    edit->cycleSeconds = m_document->gaitCycleSeconds();
    QString origin;
    if (const core::CurveEntry* e = set.find(joint, side, dofName)) {
        edit->setSide = e->side;
        edit->curve = e->curve;
        edit->phasePercent = (e->side == "both" && dof.side == core::Side::Right) ? 0.5 * core::kCyclePercent : 0.0;
        origin = e->side == "both" ? tr("the set's curve for both sides (the right half a cycle later)") : tr("the set's curve");
    } else {
        // Not in the set: keys fitted to the first cycle of the angles, added to the set by the first edit.
        const auto analysis = m_document->analysis();
        std::vector<double> times, values;
        const double dt = frameTime();
        for (int f = 0; f < m_document->frameCount() && f * dt < edit->cycleSeconds; ++f) {
            const double v = analysis->angles().value(static_cast<std::size_t>(f), dof);
            if (std::isnan(v)) continue;
            times.push_back(f * dt / edit->cycleSeconds * core::kCyclePercent);
            values.push_back(v);
        }
        try {
            edit->curve = core::fitCurve(times, values, core::TimeBase::GaitCyclePercent).curve;
        } catch (const std::exception& e) {
            setMessage(tr("Could not fit keys to this curve: %1").arg(QString::fromStdString(e.what())));
            return false;
        }
        edit->setSide = side;
        origin = tr("keys fitted to its first cycle (the set does not drive it yet)");
    }
    edit->startCurve = edit->curve;
    edit->ghostIsCaptured = true;
    for (int i = 0; i <= 200; ++i) {
        const double v = edit->curve.evaluate(i * core::kCyclePercent / 200.0);
        edit->ghostRange = {std::min(edit->ghostRange.first, v), std::max(edit->ghostRange.second, v)};
    }
    m_edit = std::move(edit);
    m_selectedKeys.clear();
    m_viewState->selectDof(dof);
    emit editingChanged();
    setMessage(tr("Editing the %1 %2 of the gait's curve set: %3, %4 keys over the cycle, shown in every cycle. "
                  "Drag keys; Shift locks the axis, Ctrl moves finely, Ctrl-click adds a key, Delete removes, "
                  "Esc cancels a drag.")
                   .arg(shownJointSide(dof.joint, dof.side),
                        shownDofName(dof.joint, dof.slot), origin)
                   .arg(m_edit->curve.size()));
    update();
    return true;
}

void ChartView::stopEditing() {
    if (m_edit && draggingCurve()) takeBackPreview();
    m_edit.reset();
    m_selectedKeys.clear();
    if (draggingCurve() || m_drag == Drag::Box) m_drag = Drag::None;
    emit editingChanged();
    update();
}

const core::Curve* ChartView::editedCurve() const { return m_edit ? &m_edit->curve : nullptr; }

std::optional<core::DofId> ChartView::editedDof() const {
    return m_edit ? std::optional<core::DofId>(m_edit->dof) : std::nullopt;
}

std::pair<int, int> ChartView::changedFrames(const core::Curve& from, const core::Curve& to) const {
    const std::pair<int, int> all{m_edit->first, m_edit->last};
    if (from.size() != to.size()) return all;
    std::optional<std::size_t> lo, hi;
    for (std::size_t i = 0; i < from.size(); ++i) {
        const core::Key& a = from.keys()[i];
        const core::Key& b = to.keys()[i];
        if (a.time != b.time || a.value != b.value || from.keySlopes(i) != to.keySlopes(i) ||
            a.interpolation != b.interpolation) {
            if (!lo) lo = i;
            hi = i;
        }
    }
    if (!lo) return {0, -1};
    // The segments on either side of the changed keys, in either curve.
    const std::size_t k0 = *lo == 0 ? 0 : *lo - 1, k1 = std::min(from.size() - 1, *hi + 1);
    const double t0 = std::min(from.keys()[k0].time, to.keys()[k0].time);
    const double t1 = std::max(from.keys()[k1].time, to.keys()[k1].time);
    const int f0 = *lo == 0 ? m_edit->first : static_cast<int>(std::floor(t0 / frameTime()));
    const int f1 = *hi + 1 >= from.size() ? m_edit->last : static_cast<int>(std::ceil(t1 / frameTime()));
    return {std::clamp(f0, m_edit->first, m_edit->last), std::clamp(f1, m_edit->first, m_edit->last)};
}

std::vector<double> ChartView::valuesFor(const core::Curve& curve, int a, int b) const {
    // What the keys changed, added to the angles as they were: the captured detail stays, and a frame
    // whose curve did not change keeps its angle.
    std::vector<double> v;
    v.reserve(static_cast<std::size_t>(b - a + 1));
    for (int f = a; f <= b; ++f) {
        const auto i = static_cast<std::size_t>(f - m_edit->first);
        const double c = curve.evaluate(f * frameTime());
        const double base = m_edit->ghost[i];
        v.push_back(std::isnan(base) ? c : base + (c - m_edit->fitted[i]));
    }
    return v;
}

void ChartView::applyCurve(const core::Curve& curve, const QString& text, int gestureId,
                           std::pair<int, int> alsoFrames) {
    if (!m_edit) return;
    if (m_edit->setMode) {
        m_applying = true;
        try {
            m_document->undoStack()->push(new SetGaitSetCommand(m_document, setWithCurve(curve), text, gestureId));
            m_edit->curve = curve;
        } catch (const std::exception& e) {
            setMessage(tr("The curve could not be applied: %1").arg(QString::fromStdString(e.what())));
        }
        m_applying = false;
        update();
        return;
    }
    std::pair<int, int> span = changedFrames(m_edit->curve, curve);
    if (alsoFrames.second >= alsoFrames.first)
        span = span.second < span.first ? alsoFrames
                                        : std::pair{std::min(span.first, alsoFrames.first), std::max(span.second, alsoFrames.second)};
    if (span.second < span.first) {  // the same curve: nothing to edit
        m_edit->curve = curve;
        update();
        return;
    }
    m_applying = true;
    try {
        m_document->undoStack()->push(new SetDofCurveCommand(m_document, m_edit->dof, span.first,
                                                             valuesFor(curve, span.first, span.second), text, gestureId));
        m_edit->curve = curve;
    } catch (const std::exception& e) {
        setMessage(tr("The curve could not be applied: %1").arg(QString::fromStdString(e.what())));
    }
    m_applying = false;
    update();
}


void ChartView::moveSelectedKeys(double dtSeconds, double dDegrees, const QString& text, int gestureId) {
    if (!m_edit || m_selectedKeys.empty()) return;
    applyCurve(movedKeys(m_edit->curve, m_selectedKeys, dtSeconds, dDegrees), text, gestureId);
}

void ChartView::deleteSelectedKeys() {
    if (!m_edit || m_selectedKeys.empty()) return;
    core::Curve curve = m_edit->curve;
    for (auto it = m_selectedKeys.rbegin(); it != m_selectedKeys.rend(); ++it) {
        if (curve.size() <= 2) {
            setMessage(tr("A curve keeps at least two keys."));
            break;
        }
        curve = core::deleteKey(curve, *it);
    }
    m_selectedKeys.clear();
    emit editingChanged();
    applyCurve(curve, tr("Delete keys"), 0);
}

bool ChartView::editsGaitCycle() const { return m_edit && m_edit->setMode; }

bool ChartView::canCopyLeftToRight() const {
    if (!m_edit || !m_edit->setMode || !m_document->gaitSet()) return false;
    const core::CurveEntry* left = m_document->gaitSet()->find(m_edit->setJoint, "left", m_edit->setDof);
    return left && left->side == "left";
}

bool ChartView::copyLeftToRight() {
    if (!canCopyLeftToRight()) {
        setMessage(m_edit && m_edit->setSide == "both"
                       ? tr("Both sides already share this curve (the right half a cycle later).")
                       : tr("Copy left to right needs a gait curve set with a curve of its own for each side."));
        return false;
    }
    const auto set = m_document->gaitSet();
    core::CurveEntry right = *set->find(m_edit->setJoint, "left", m_edit->setDof);
    right.side = "right";
    right.curve = core::copyLeftToRight(right.curve, 0.5 * core::kCyclePercent);
    right.edited = true;
    auto copied = std::make_shared<core::CurveSet>(*set);
    copied->set(right);
    m_applying = true;
    try {
        m_document->undoStack()->push(new SetGaitSetCommand(m_document, copied, tr("Copy left to right")));
    } catch (const std::exception& e) {
        setMessage(tr("The curve could not be copied: %1").arg(QString::fromStdString(e.what())));
    }
    m_applying = false;
    if (m_edit->setSide == "right") {
        m_selectedKeys.clear();
        m_edit->curve = right.curve;
    }
    emit editingChanged();
    update();
    return true;
}

void ChartView::setSelectedHandleType(core::HandleType type) {
    if (!m_edit || m_selectedKeys.empty()) return;
    core::Curve curve = m_edit->curve;
    for (std::size_t i : m_selectedKeys)
        if (i < curve.size()) curve = core::setHandleType(curve, i, type);
    applyCurve(curve, tr("Handle type %1").arg(vocabulary(core::toString(type))), 0);
}

bool ChartView::setSelectedKey(double time, double valueDeg) {
    if (!m_edit || m_selectedKeys.size() != 1 || !std::isfinite(time) || !std::isfinite(valueDeg)) return false;
    const std::size_t i = *m_selectedKeys.begin();
    applyCurve(core::moveKey(m_edit->curve, i, time, valueDeg), tr("Key value"), 0);
    return true;
}

}  // namespace kinema::ui
