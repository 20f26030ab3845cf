// ChartView: copying and pasting keys, dragging a key's handles, unifying tangents (see ChartView.h).
#include "ui/chart/ChartView.h"

#include <algorithm>
#include <cmath>

#include "core/CurveEdit.h"
#include "ui/document/Document.h"
#include "ui/document/ViewState.h"
#include "ui/document/Vocabulary.h"
#include "ui/chart/ChartSupport.h"

namespace kinema::ui {
using namespace chart;

namespace {
/// A pasted key replaces a key closer than this (a fraction of a frame, or of 1 % of a cycle).
constexpr double kSameTimeFraction = 0.5;
}  // namespace

// ---- copy and paste ----

bool ChartView::copySelectedKeys() {
    if (!m_edit || m_selectedKeys.empty()) {
        setMessage(tr("Select keys of the edited curve to copy them."));
        return false;
    }
    const auto& keys = m_edit->curve.keys();
    m_copiedKeys.clear();
    const double t0 = keys[*m_selectedKeys.begin()].time;
    for (std::size_t i : m_selectedKeys) {
        core::Key k = keys[i];
        k.id = 0;
        k.time -= t0;
        m_copiedKeys.push_back(k);
    }
    m_copiedTimeBase = m_edit->curve.timeBase();
    setMessage(tr("%n key(s) copied. Ctrl+V pastes them at the current time.", "", static_cast<int>(m_copiedKeys.size())));
    emit editingChanged();
    return true;
}

bool ChartView::canPasteKeys() const {
    return m_edit && !m_copiedKeys.empty() && m_copiedTimeBase == m_edit->curve.timeBase();
}

double ChartView::currentCurveTime() const {
    const double t = m_viewState->frame() * frameTime();
    if (!m_edit->setMode) return t;
    const double p = std::fmod(t / m_edit->cycleSeconds * core::kCyclePercent - m_edit->phasePercent, core::kCyclePercent);
    return p < 0.0 ? p + core::kCyclePercent : p;
}

bool ChartView::pasteKeys() {
    if (!canPasteKeys()) {
        setMessage(m_copiedKeys.empty() ? tr("Copy keys first (select them and press Ctrl+C).")
                                        : tr("The copied keys are of another kind of curve (seconds of a capture or % of a "
                                             "gait cycle): paste them onto a curve of the same kind."));
        return false;
    }
    const bool periodic = m_edit->setMode;
    const double at = currentCurveTime();
    const double same = kSameTimeFraction * (periodic ? 1.0 : frameTime());
    const double lo = periodic ? 0.0 : m_edit->first * frameTime(), hi = periodic ? core::kCyclePercent : m_edit->last * frameTime();
    std::vector<core::Key> pasted;
    for (core::Key k : m_copiedKeys) {
        k.time += at;
        if (periodic) k.time = std::fmod(k.time, core::kCyclePercent);
        if (k.time < lo || k.time > hi) continue;  // beyond the edited frames
        pasted.push_back(k);
    }
    if (pasted.empty()) {
        setMessage(tr("The copied keys would lie beyond the edited frames: move the current frame."));
        return false;
    }
    std::vector<core::Key> keys;
    for (const core::Key& k : m_edit->curve.keys()) {
        const bool replaced = std::any_of(pasted.begin(), pasted.end(), [&](const core::Key& p) {
            double d = std::abs(p.time - k.time);
            if (periodic) d = std::min(d, core::kCyclePercent - d);
            return d < same;
        });
        if (!replaced) keys.push_back(k);
    }
    keys.insert(keys.end(), pasted.begin(), pasted.end());
    std::sort(keys.begin(), keys.end(), [](const core::Key& a, const core::Key& b) { return a.time < b.time; });
    try {
        const core::Curve curve(m_edit->curve.timeBase(), keys, m_edit->curve.handleMode());
        std::set<std::size_t> selection;
        for (std::size_t i = 0; i < curve.size(); ++i)
            for (const core::Key& p : pasted)
                if (curve.keys()[i].time == p.time) selection.insert(i);
        applyCurve(curve, tr("Paste keys"), 0);
        m_selectedKeys = selection;
        setMessage(tr("%n key(s) pasted at the current time.", "", static_cast<int>(pasted.size())));
    } catch (const std::exception& e) {
        setMessage(tr("The keys could not be pasted: %1").arg(QString::fromStdString(e.what())));
        return false;
    }
    emit editingChanged();
    update();
    return true;
}

// ---- tangents and handles ----

void ChartView::unifySelectedTangents() {
    if (!m_edit || m_selectedKeys.empty()) return;
    core::Curve curve = m_edit->curve;
    for (std::size_t i : m_selectedKeys)
        if (i < curve.size()) curve = core::setHandleType(curve, i, core::HandleType::Aligned);
    applyCurve(curve, tr("Unify tangents"), 0);
    emit editingChanged();
}

std::vector<QPointF> ChartView::handlePositions(std::size_t index, core::HandleSide side) const {
    std::vector<QPointF> out;
    const int lane = editedLane();
    if (lane < 0 || index >= m_edit->curve.size()) return out;
    // As drawn (ChartPainting.cpp): a third of the neighbouring segment along the key's slope.
    const core::Curve& curve = m_edit->curve;
    const auto& keys = curve.keys();
    const std::size_t n = keys.size();
    const bool setMode = m_edit->setMode;
    const double span = setMode ? core::kCyclePercent : 0.0;
    const double prevGap = index > 0 ? keys[index].time - keys[index - 1].time
                                     : (setMode && n > 1 ? keys[0].time + span - keys[n - 1].time : 0.0);
    const double nextGap = index + 1 < n ? keys[index + 1].time - keys[index].time
                                         : (setMode && n > 1 ? keys[0].time + span - keys[index].time : 0.0);
    const auto [inSlope, outSlope] = curve.keySlopes(index);
    const double len = side == core::HandleSide::In ? (prevGap > 0 ? prevGap : nextGap) / 3.0
                                                    : (nextGap > 0 ? nextGap : prevGap) / 3.0;
    const double dt = side == core::HandleSide::In ? -len : len;
    const double dv = side == core::HandleSide::In ? -inSlope * len : outSlope * len;
    const double dtSeconds = setMode ? dt / core::kCyclePercent * m_edit->cycleSeconds : dt;
    for (double t : keyDisplayTimes(keys[index].time)) out.push_back(toPixel(lane, t + dtSeconds, keys[index].value + dv));
    return out;
}

std::optional<QPointF> ChartView::keyHandlePosition(std::size_t index, core::HandleSide side) const {
    if (!m_edit || !m_selectedKeys.count(index)) return std::nullopt;
    const std::vector<QPointF> at = handlePositions(index, side);
    if (at.empty()) return std::nullopt;
    return at.front();
}

std::optional<std::pair<std::size_t, core::HandleSide>> ChartView::handleAt(QPointF p) const {
    if (!m_edit) return std::nullopt;
    std::optional<std::pair<std::size_t, core::HandleSide>> best;
    double bestDistance = kPickPixels * scale();
    for (std::size_t i : m_selectedKeys)
        for (core::HandleSide side : {core::HandleSide::In, core::HandleSide::Out})
            for (const QPointF& h : handlePositions(i, side)) {
                const double d = std::hypot(h.x() - p.x(), h.y() - p.y());
                if (d <= bestDistance) bestDistance = d, best = std::pair{i, side};
            }
    return best;
}

void ChartView::beginCurveDrag(Drag drag) {
    m_drag = drag;
    m_edit->atPress = m_edit->curve;
    m_edit->before.reset();
    m_edit->dirty = {0, -1};
    m_gestureId = m_nextGesture++;
}

void ChartView::dragHandleTo(QPointF p, bool breakTangent) {
    const int lane = editedLane();
    const auto [index, side] = m_draggedHandle;
    if (lane < 0 || index >= m_edit->atPress.size()) return;
    const core::Key& k = m_edit->atPress.keys()[index];
    // The key's showing nearest to the pointer (a curve set's keys show in every cycle).
    const double seconds = secondsAt(p.x());
    double nearest = seconds;
    double bestGap = std::numeric_limits<double>::infinity();
    for (double t : keyDisplayTimes(k.time))
        if (std::abs(t - seconds) < bestGap) bestGap = std::abs(t - seconds), nearest = t;
    core::HandleOffset offset{keyTimeDelta(seconds - nearest), degreesAt(lane, p.y()) - k.value};
    // The handle keeps to its side of the key (a handle dragged across it would flip the tangent).
    const double minDx = 1e-6 * (m_edit->setMode ? core::kCyclePercent : frameTime());
    if (side == core::HandleSide::In) offset.dx = std::min(offset.dx, -minDx);
    else offset.dx = std::max(offset.dx, minDx);
    previewCurve(core::setHandle(m_edit->atPress, index, side, offset, breakTangent));
    setMessage(breakTangent ? tr("Alt: the tangent is broken (handle type Free); Chart ▸ Unify tangents aligns it again.")
                            : tr("Dragging a handle turns the tangent (Aligned); Alt breaks it; Esc cancels."));
    updateAfterEdit();
}

}  // namespace kinema::ui
