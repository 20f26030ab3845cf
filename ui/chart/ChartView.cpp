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
#include "ui/document/GaitModel.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/RangeStateStyle.h"
#include "ui/document/SetDofCurveCommand.h"
#include "ui/document/SetGaitSetCommand.h"
#include "ui/document/ViewState.h"
#include "ui/document/Vocabulary.h"
#include "ui/chart/ChartSupport.h"

namespace kinema::ui {
using namespace chart;

ChartView::ChartView(Document* document, ViewState* viewState, QWidget* parent)
    : QWidget(parent), m_document(document), m_viewState(viewState), m_curveCache(std::make_unique<CurveCache>()) {
    setObjectName(QStringLiteral("chartView"));
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setMinimumSize(320, 200);
    setAttribute(Qt::WA_OpaquePaintEvent);
    m_large = QSettings().value(QStringLiteral("chart/large"), false).toBool();
    m_cursorLock = QSettings().value(QStringLiteral("chart/cursorLock"), true).toBool();
    setToolTip(QString());  // tooltips come from event()
    connect(document, &Document::contentReset, this, &ChartView::onContentReset);
    connect(document, &Document::analysisChanged, this, &ChartView::onEditsOrAnalysis);
    connect(document, &Document::framesChanged, this, &ChartView::updateAfterEdit);
    m_editRepaint.setSingleShot(true);
    connect(&m_editRepaint, &QTimer::timeout, this, qOverload<>(&QWidget::update));
    connect(document->undoStack(), &QUndoStack::indexChanged, this, [this] {
        if (m_applying || !m_edit || draggingCurve()) return;
        if (m_edit->setMode) return reloadFromSet();  // the set follows undo: its keys are still the motion's
        stopEditing();
        setMessage(tr("Curve editing ended: an undo or redo changed the motion. Press E to edit again."));
    });
    connect(viewState, &ViewState::frameChanged, this, [this] {
        if (m_cyclePercent) showCycleWindow();
        update();
    });
    connect(viewState, &ViewState::selectionChanged, this, [this] { update(); });
    connect(viewState, &ViewState::normSetChanged, this, [this] { update(); });
    onContentReset();
}

ChartView::~ChartView() = default;

void ChartView::onContentReset() {
    ++m_analysisGeneration;
    stopEditing();
    m_angleZoom.clear();
    m_viewStart = 0.0;
    m_viewEnd = std::max(clipSeconds(), frameTime());
    if (m_cyclePercent) cycleWindow() ? showCycleWindow() : leaveCycleAxis();
    update();
}

void ChartView::onEditsOrAnalysis() {
    // A new analysis may live where the one it replaced did (AnalysisUpdater reuses its memory): the caches
    // are keyed on this count, not on the analysis' address.
    ++m_analysisGeneration;
    m_editRepaint.stop();
    update();
}

void ChartView::updateAfterEdit() {
    if (draggingCurve() && m_document->analysis() && !m_document->isLive())
        m_editRepaint.start(kEditRepaintWaitMs);
    else
        update();
}

double ChartView::frameTime() const { return m_document->frameTimeSeconds(); }

double ChartView::clipSeconds() const {
    return m_document->hasContent() ? std::max(0, m_document->frameCount() - 1) * frameTime() : 1.0;
}

double ChartView::scale() const { return m_large ? 1.6 : 1.0; }

void ChartView::setLarge(bool large) {
    if (large == m_large) return;
    m_large = large;
    QSettings().setValue(QStringLiteral("chart/large"), large);
    update();
}

void ChartView::setMessage(const QString& message) {
    if (message == m_message) return;
    m_message = message;
    emit messageChanged(message);
}

std::vector<ChartView::Lane> ChartView::lanes() const {
    std::vector<Lane> out;
    const Selection& s = m_viewState->selection();
    if (s.clinical) {
        for (int slot = 0; slot < 3; ++slot) out.push_back({s.clinical->joint, slot});
        return out;
    }
    for (core::ClinicalJoint j : kPaperJoints) out.push_back({j, 0});
    return out;
}

void ChartView::setTimeView(double start, double end) {
    leaveCycleAxis();
    const double clip = std::max(clipSeconds(), frameTime());
    const double minSpan = 2.0 * frameTime();
    double span = std::clamp(end - start, minSpan, clip);
    start = std::clamp(start, 0.0, clip - span);
    m_viewStart = start;
    m_viewEnd = start + span;
    update();
}

void ChartView::frameAll() {
    m_angleZoom.clear();
    setTimeView(0.0, clipSeconds());
}

void ChartView::frameSelection() {
    const FrameRange r = m_viewState->range();
    if (r.isEmpty()) return frameAll();
    setTimeView(r.first * frameTime(), r.last * frameTime());
}

void ChartView::zoomTime(double factor, double aroundSeconds) {
    const double start = aroundSeconds - (aroundSeconds - m_viewStart) * factor;
    const double end = aroundSeconds + (m_viewEnd - aroundSeconds) * factor;
    setTimeView(start, end);
}

// ---- geometry ----


QRectF ChartView::plotRect(int index) const {
    const std::vector<Lane> ls = lanes();
    if (index < 0 || index >= static_cast<int>(ls.size())) return {};
    const Metrics& m = metrics();
    const chart::Layout& l = m.layout;
    const double top = l.legend;
    const double bottom = height() - l.axis;
    const double laneHeight = (bottom - top) / static_cast<double>(ls.size());
    // Short lanes (a low dock, five lanes) draw their title inside the plot instead of above it.
    const double title = m.compact ? 0.0 : l.title;
    const double y0 = top + index * laneHeight + title;
    const double h = std::max(10.0, laneHeight - title - l.gap);
    return QRectF(l.left, y0, std::max(10.0, width() - l.left - l.right), h);
}

bool ChartView::compactTitles() const { return metrics().compact; }

const ChartView::Metrics& ChartView::metrics() const {
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * scale());
    const std::size_t laneCount = std::max<std::size_t>(1, lanes().size());
    if (m_metrics && m_metrics->size == size() && m_metrics->lanes == laneCount && m_metrics->font == f)
        return *m_metrics;
    const QFontMetricsF fm(f);
    Metrics m;
    m.layout = chart::layoutFor(fm);
    const double laneHeight = (height() - m.layout.axis - m.layout.legend) / static_cast<double>(laneCount);
    m.compact = laneHeight < 5.0 * fm.height();
    m.font = f;
    m.size = size();
    m.lanes = laneCount;
    m_metrics = std::move(m);
    return *m_metrics;
}

std::pair<double, double> ChartView::angleRange(int index) const {
    const std::vector<Lane> ls = lanes();
    const Lane lane = ls.at(static_cast<std::size_t>(index));
    for (const auto& [z, range] : m_angleZoom)
        if (z == lane) return range;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    if (const auto analysis = m_document->analysis()) {
        const core::DeviationReport& report = analysis->report();
        for (const auto* rows : {&report.rows, &report.unassessed})
            for (const core::DeviationRow& r : *rows)
                if (r.dof.joint == lane.joint && r.dof.slot == lane.slot) {
                    lo = std::min(lo, r.minDeg);
                    hi = std::max(hi, r.maxDeg);
                }
        // A normal limit near the data is shown (so is how close the curve comes to it); one far from it
        // would squash the curve into a line: the title names it instead.
        if (std::isfinite(lo)) {
            const double span = std::max(10.0, hi - lo);
            const core::NormLimit lim = analysis->norms().effectiveLimit(lane.joint, lane.slot);
            for (const auto& limit : {lim.minDeg, lim.maxDeg})
                if (limit && *limit > lo - 0.5 * span && *limit < hi + 0.5 * span)
                    lo = std::min(lo, *limit), hi = std::max(hi, *limit);
        }
    }
    if (m_edit && m_edit->dof.joint == lane.joint && m_edit->dof.slot == lane.slot) {
        // The keys, and the ghost behind them (the curve as it was when editing began).
        for (const core::Key& k : m_edit->curve.keys()) lo = std::min(lo, k.value), hi = std::max(hi, k.value);
        lo = std::min(lo, m_edit->ghostRange.first), hi = std::max(hi, m_edit->ghostRange.second);
    }
    if (!std::isfinite(lo) || !std::isfinite(hi)) return {-10.0, 10.0};
    const double pad = std::max(2.0, 0.08 * (hi - lo));
    return {lo - pad, hi + pad};
}

QPointF ChartView::toPixel(int index, double seconds, double degrees) const {
    const QRectF r = plotRect(index);
    const auto [lo, hi] = angleRange(index);
    const double x = r.left() + (seconds - m_viewStart) / (m_viewEnd - m_viewStart) * r.width();
    const double y = r.bottom() - (degrees - lo) / (hi - lo) * r.height();
    return {x, y};
}

double ChartView::secondsAt(double x) const {
    const QRectF r = plotRect(0);
    if (r.isEmpty()) return 0.0;
    return m_viewStart + (x - r.left()) / r.width() * (m_viewEnd - m_viewStart);
}

double ChartView::degreesAt(int index, double y) const {
    const QRectF r = plotRect(index);
    const auto [lo, hi] = angleRange(index);
    return lo + (r.bottom() - y) / r.height() * (hi - lo);
}

int ChartView::laneAt(QPointF p) const {
    const int n = static_cast<int>(lanes().size());
    for (int i = 0; i < n; ++i) {
        const QRectF r = plotRect(i);
        if (p.y() >= r.top() - 4.0 && p.y() <= r.bottom() + 4.0) return i;
    }
    return -1;
}

std::optional<core::DofId> ChartView::curveAt(QPointF p) const {
    const auto analysis = m_document->analysis();
    const int lane = laneAt(p);
    if (!analysis || lane < 0) return std::nullopt;
    const Lane l = lanes()[static_cast<std::size_t>(lane)];
    const core::ClinicalAngleSeries& angles = analysis->angles();
    if (angles.frameCount() == 0) return std::nullopt;
    // The samples under a few pixels around the pointer: the curve is near when one of them is.
    const double t0 = secondsAt(p.x() - kPickPixels), t1 = secondsAt(p.x() + kPickPixels);
    const auto f0 = static_cast<std::size_t>(std::clamp(std::floor(t0 / frameTime()), 0.0, double(angles.frameCount() - 1)));
    const auto f1 = static_cast<std::size_t>(std::clamp(std::ceil(t1 / frameTime()), 0.0, double(angles.frameCount() - 1)));
    std::optional<core::DofId> best;
    double bestDistance = kPickPixels;
    for (core::Side side : {core::Side::Left, core::Side::Right}) {
        if (!angles.available(l.joint, side)) continue;
        const core::DofId dof{l.joint, side, l.slot};
        for (std::size_t f = f0; f <= f1; ++f) {
            const double v = angles.value(f, dof);
            if (std::isnan(v)) continue;
            const double d = std::abs(toPixel(lane, static_cast<double>(f) * frameTime(), v).y() - p.y());
            if (d <= bestDistance) bestDistance = d, best = dof;
        }
    }
    return best;
}

int ChartView::editedLane() const {
    if (!m_edit) return -1;
    const std::vector<Lane> ls = lanes();
    for (std::size_t i = 0; i < ls.size(); ++i)
        if (ls[i].joint == m_edit->dof.joint && ls[i].slot == m_edit->dof.slot) return static_cast<int>(i);
    return -1;
}

QString ChartView::episodesText(const core::DofId& dof) const {
    const auto analysis = m_document->analysis();
    if (!analysis) return {};
    QString name = tr("%1 %2", "joint-side, degree of freedom: Left hip flexion")
                       .arg(capitalised(shownJointSide(dof.joint, dof.side).toStdString()), shownDofName(dof.joint, dof.slot));
    for (const core::DeviationRow& r : analysis->report().rows) {
        if (!(r.dof == dof)) continue;
        QStringList lines{name + tr(": %1 … %2, normal %3 … %4")
                                     .arg(degreesText(r.minDeg), degreesText(r.maxDeg),
                                          r.effective.minDeg ? degreesText(*r.effective.minDeg) : QStringLiteral("–"),
                                          r.effective.maxDeg ? degreesText(*r.effective.maxDeg) : QStringLiteral("–"))};
        if (r.episodes.empty()) lines << tr("within the normal range throughout");
        const double dt = analysis->report().frameTimeSeconds;
        for (std::size_t i = 0; i < r.episodes.size() && i < 12; ++i) {
            const core::DeviationEpisode& e = r.episodes[i];
            const bool above = r.effective.maxDeg && e.peakValueDeg > *r.effective.maxDeg;
            lines << tr("%1 normal %2–%3 s, %4%5 at %6 s")
                         .arg(above ? tr("above") : tr("below"))
                         .arg(localNumber(static_cast<double>(e.startFrame) * dt, 2))
                         .arg(localNumber(static_cast<double>(e.endFrame) * dt, 2))
                         .arg(above ? QStringLiteral("+") : QStringLiteral("-"))
                         .arg(degreesText(e.peakExceedanceDeg))
                         .arg(localNumber(static_cast<double>(e.peakFrame) * dt, 2));
        }
        if (r.episodes.size() > 12) lines << tr("… and %1 more").arg(r.episodes.size() - 12);
        return lines.join(QLatin1Char('\n'));
    }
    return name + tr(": no normal range in this norm set");
}

// ---- events ----

void ChartView::mousePressEvent(QMouseEvent* event) {
    setFocus(Qt::MouseFocusReason);
    const std::set<std::size_t> keysBefore = m_selectedKeys;
    struct Announce {  // the selected keys changed: the menu's Delete follows
        ChartView* view;
        const std::set<std::size_t>& before;
        ~Announce() {
            if (view->m_selectedKeys != before) emit view->editingChanged();
        }
    } announce{this, keysBefore};
    m_pressPos = m_lastPos = event->localPos();
    if (event->button() == Qt::MiddleButton) {
        m_drag = Drag::Pan;
        return;
    }
    if (event->button() != Qt::LeftButton) return;
    if (m_edit) {
        if (const auto handle = handleAt(event->localPos())) {  // a selected key's handle: turn its tangent
            m_draggedHandle = *handle;
            beginCurveDrag(Drag::MoveHandle);
            update();
            return;
        }
    }
    if (const auto line = cycleCursorAt(event->localPos()); line && !(m_edit && keyAt(event->localPos()))) {
        m_drag = Drag::MoveCursor;  // a gait-cycle cursor line: drag it (scrubs)
        m_draggedCursor = *line;
        m_viewState->setPlaying(false);
        return;
    }
    if (m_edit) {
        if (const auto key = keyAt(event->localPos())) {
            if (event->modifiers() & Qt::ShiftModifier) {
                if (!m_selectedKeys.erase(*key)) m_selectedKeys.insert(*key);
            } else if (!m_selectedKeys.count(*key)) {
                m_selectedKeys = {*key};
            }
            if (!m_selectedKeys.empty()) beginCurveDrag(Drag::MoveKeys);
            update();
            return;
        }
        if ((event->modifiers() & Qt::ControlModifier) && laneAt(event->localPos()) == editedLane()) {
            const double seconds = secondsAt(event->localPos().x());
            const double t = m_edit->setMode ? std::fmod(seconds / m_edit->cycleSeconds * core::kCyclePercent -
                                                             m_edit->phasePercent + 2.0 * core::kCyclePercent,
                                                         core::kCyclePercent)
                                             : seconds;
            const auto [lo, hi] = m_edit->curve.domain();
            if (t > lo && t < hi) {
                try {
                    const core::KeyInsertion ins = core::insertKey(m_edit->curve, t);
                    // The same shape: the motion does not change (a curve set keeps the key: an undo step).
                    if (m_edit->setMode) applyCurve(ins.curve, tr("Add key"), 0);
                    else m_edit->curve = ins.curve;
                    m_selectedKeys = {ins.index};
                    setMessage(tr("Key added at %1 s.").arg(t, 0, 'f', 3));
                } catch (const std::exception& e) {
                    setMessage(QString::fromStdString(e.what()));
                }
                update();
                return;
            }
        }
        if (!(event->modifiers() & Qt::ShiftModifier)) m_selectedKeys.clear();
        m_drag = Drag::Box;
        update();
        return;
    }
    if (const auto gaitEvent = gaitEventAt(event->localPos())) {  // a gait event's handle: drag the event
        m_drag = Drag::MoveEvent;
        m_draggedEvent = *gaitEvent;
        m_draggedEventFrame = m_gait->events()[*gaitEvent].frame;
        return;
    }
    if (const auto dof = curveAt(event->localPos())) m_viewState->selectDof(*dof);
    m_drag = Drag::Scrub;
    m_viewState->setPlaying(false);
    m_viewState->setFrame(static_cast<int>(std::lround(secondsAt(event->localPos().x()) / frameTime())));
}

void ChartView::mouseMoveEvent(QMouseEvent* event) {
    const QPointF p = event->localPos();
    switch (m_drag) {
        case Drag::None: break;
        case Drag::Scrub:
            m_viewState->setFrame(static_cast<int>(std::lround(secondsAt(p.x()) / frameTime())));
            break;
        case Drag::Pan: {
            const double dt = secondsAt(m_lastPos.x()) - secondsAt(p.x());
            setTimeView(m_viewStart + dt, m_viewEnd + dt);
            break;
        }
        case Drag::Box: update(); break;
        case Drag::MoveCursor: dragCursorTo(p.x()); break;
        case Drag::MoveHandle:
            if (m_edit) dragHandleTo(p, (event->modifiers() & Qt::AltModifier) != 0);
            break;
        case Drag::MoveEvent:
            m_draggedEventFrame = std::max(0.0, std::round(secondsAt(p.x()) / frameTime()));
            m_viewState->setFrame(static_cast<int>(m_draggedEventFrame));
            update();
            break;
        case Drag::MoveKeys: {
            const int lane = editedLane();
            if (lane < 0) break;
            double dt = secondsAt(p.x()) - secondsAt(m_pressPos.x());
            double dv = degreesAt(lane, p.y()) - degreesAt(lane, m_pressPos.y());
            if (event->modifiers() & Qt::ControlModifier) dt *= 0.1, dv *= 0.1;
            if (event->modifiers() & Qt::ShiftModifier) {
                if (std::abs(p.x() - m_pressPos.x()) > std::abs(p.y() - m_pressPos.y())) dv = 0.0;
                else dt = 0.0;
            }
            previewCurve(movedKeys(m_edit->atPress, m_selectedKeys, keyTimeDelta(dt), dv));
            updateAfterEdit();
            break;
        }
    }
    m_lastPos = p;
}

void ChartView::mouseReleaseEvent(QMouseEvent* event) {
    const Drag drag = m_drag;
    m_drag = Drag::None;
    if (drag == Drag::MoveEvent && m_gait) {
        if (m_draggedEvent < m_gait->events().size() && m_gait->events()[m_draggedEvent].frame != m_draggedEventFrame)
            m_gait->moveEvent(m_draggedEvent, m_draggedEventFrame);
        update();
    } else if ((drag == Drag::MoveKeys || drag == Drag::MoveHandle) && m_edit && m_edit->before) {
        // Back to the state before the drag, then the whole drag as one undo command.
        takeBackPreview();
        const core::Curve moved = m_edit->curve;
        m_edit->curve = m_edit->atPress;
        const bool broken = drag == Drag::MoveHandle && m_draggedHandle.first < moved.size() &&
                            moved.keys()[m_draggedHandle.first].handleType == core::HandleType::Free &&
                            m_edit->curve.keys()[m_draggedHandle.first].handleType != core::HandleType::Free;
        applyCurve(moved, drag == Drag::MoveKeys ? tr("Move keys") : broken ? tr("Break tangent") : tr("Move handle"), 0,
                   m_edit->dirty);
        emit editingChanged();
    } else if (drag == Drag::Box && m_edit) {
        const int lane = editedLane();
        const QRectF box = QRectF(m_pressPos, event->localPos()).normalized();
        const auto& keys = m_edit->curve.keys();
        const std::size_t before = m_selectedKeys.size();
        for (std::size_t i = 0; lane >= 0 && i < keys.size(); ++i)
            for (double t : keyDisplayTimes(keys[i].time))
                if (box.contains(toPixel(lane, t, keys[i].value))) m_selectedKeys.insert(i);
        if (m_selectedKeys.size() != before) emit editingChanged();
        update();
    }
}

void ChartView::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0.0) return;
    const QPointF p = event->position();
    if (event->modifiers() & Qt::ShiftModifier) {
        const double dt = -steps * 0.1 * (m_viewEnd - m_viewStart);
        setTimeView(m_viewStart + dt, m_viewEnd + dt);
    } else if (event->modifiers() & Qt::ControlModifier) {
        const int lane = laneAt(p);
        if (lane < 0) return;
        const auto [lo, hi] = angleRange(lane);
        const double around = degreesAt(lane, p.y());
        const double factor = std::pow(0.8, steps);
        const Lane l = lanes()[static_cast<std::size_t>(lane)];
        const std::pair<double, double> range{around - (around - lo) * factor, around + (hi - around) * factor};
        auto it = std::find_if(m_angleZoom.begin(), m_angleZoom.end(), [&](const auto& z) { return z.first == l; });
        if (it != m_angleZoom.end()) it->second = range;
        else m_angleZoom.push_back({l, range});
        update();
    } else {
        zoomTime(std::pow(0.8, steps), secondsAt(p.x()));
    }
    event->accept();
}

void ChartView::keyPressEvent(QKeyEvent* event) {
    const double span = m_viewEnd - m_viewStart;
    const bool keys = m_edit && !m_selectedKeys.empty();
    // Ctrl+C / Ctrl+V (the Chart menu's shortcuts take them first when the window is active).
    if (event->matches(QKeySequence::Copy)) {
        if (keys) copySelectedKeys();
        return;
    }
    if (event->matches(QKeySequence::Paste)) {
        pasteKeys();
        return;
    }
    switch (event->key()) {
        case Qt::Key_Home: frameAll(); return;
        case Qt::Key_F: frameSelection(); return;
        case Qt::Key_C: setCyclePercent(!m_cyclePercent); return;
        case Qt::Key_Plus:
        case Qt::Key_Equal: zoomTime(0.8, 0.5 * (m_viewStart + m_viewEnd)); return;
        case Qt::Key_Minus: zoomTime(1.25, 0.5 * (m_viewStart + m_viewEnd)); return;
        case Qt::Key_BracketLeft:
        case Qt::Key_BracketRight: moveRightCursor(event->key() == Qt::Key_BracketLeft ? -1.0 : 1.0); return;
        case Qt::Key_E:
            if (m_edit) stopEditing(), setMessage(tr("Curve editing ended."));
            else startEditing();
            return;
        case Qt::Key_Escape:
            if (draggingCurve() && m_edit) {
                takeBackPreview();
                m_edit->curve = m_edit->atPress;
                m_drag = Drag::None;
                setMessage(tr("Drag cancelled."));
                update();
            } else if (m_edit) {
                stopEditing();
                setMessage(tr("Curve editing ended."));
            }
            return;
        case Qt::Key_Delete:
        case Qt::Key_Backspace:
            if (keys) deleteSelectedKeys();
            return;
        case Qt::Key_Left:
        case Qt::Key_Right: {
            const double sign = event->key() == Qt::Key_Left ? -1.0 : 1.0;
            if (keys) moveSelectedKeys(sign * (m_edit->setMode ? 1.0 : frameTime()), 0.0, tr("Nudge keys"), 0);
            else setTimeView(m_viewStart + sign * 0.1 * span, m_viewEnd + sign * 0.1 * span);
            return;
        }
        case Qt::Key_Up:
        case Qt::Key_Down:
            if (keys) {
                const double step = (event->modifiers() & Qt::ShiftModifier) ? 0.1 : 1.0;
                moveSelectedKeys(0.0, event->key() == Qt::Key_Up ? step : -step, tr("Nudge keys"), 0);
                return;
            }
            break;
        default: break;
    }
    QWidget::keyPressEvent(event);
}

bool ChartView::event(QEvent* event) {
    if (event->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(event);
        QString text;
        if (m_edit) {
            if (const auto key = keyAt(help->pos())) {
                const core::Key& k = m_edit->curve.keys()[*key];
                text = tr("Key %1: %2 s, %3 (%4)").arg(*key + 1).arg(k.time, 0, 'f', 3).arg(degreesText(k.value),
                                                                                          vocabulary(core::toString(k.handleType)));
            }
        }
        if (text.isEmpty())
            if (const auto line = cycleCursorAt(help->pos()))
                text = (*line == core::Side::Left
                            ? tr("Left cursor line: %1 % of the left gait cycle (the current frame). Drag it to move the frame.")
                            : m_cursorLock ? tr("Right cursor line: %1 % of the right gait cycle, locked half a cycle after the "
                                                "left. Drag it to move the frame; [ and ] move it.")
                                           : tr("Right cursor line: %1 % of the right gait cycle. Drag it, or press [ and ], "
                                                "to read the right side elsewhere in its cycle."))
                           .arg(localNumber(cycleCursorPercent(*line), 1));
        if (text.isEmpty())
            if (const auto dof = curveAt(help->pos())) text = episodesText(*dof);
        if (text.isEmpty()) text = tr("Click or drag: move the current frame. Wheel: zoom in time; Ctrl+wheel: zoom the "
                                      "angle; Shift+wheel or middle-drag: pan. Home: all; F: the chosen range; E: edit the selected curve.");
        QToolTip::showText(help->globalPos(), text, this);
        return true;
    }
    return QWidget::event(event);
}

// ---- painting ----

}  // namespace kinema::ui
