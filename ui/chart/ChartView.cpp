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

namespace kinema::ui {
namespace {

constexpr core::ClinicalJoint kPaperJoints[] = {core::ClinicalJoint::Hip, core::ClinicalJoint::Knee,
                                                core::ClinicalJoint::Ankle, core::ClinicalJoint::Shoulder,
                                                core::ClinicalJoint::Elbow};
/// The clinical convention: left red, right blue (and solid / dashed, so colour is never the only cue).
const QColor kLeftColour(0xC0, 0x1C, 0x28);
const QColor kRightColour(0x1A, 0x5F, 0xB4);
/// At most this many frames are fitted for editing (a few seconds of fitting at most).
constexpr int kMaxEditFrames = 20000;
constexpr double kPickPixels = 6.0;

QColor sideColour(core::Side side) { return side == core::Side::Left ? kLeftColour : kRightColour; }

QString capitalised(std::string_view s) {
    QString q = QString::fromUtf8(s.data(), static_cast<int>(s.size()));
    if (!q.isEmpty()) q[0] = q[0].toUpper();
    return q;
}

/// A tick step of 1, 2 or 5 times a power of ten giving about `target` ticks over `span`.
double niceStep(double span, double target) {
    if (!(span > 0.0)) return 1.0;
    const double raw = span / std::max(1.0, target);
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 2.5, 5.0})
        if (raw <= m * power) return m * power;
    return 10.0 * power;
}

QString degreesText(double v) { return QString::number(core::withoutNegativeZero(v), 'f', 1) + QChar(0x00B0); }

}  // namespace

/// The column ranges of the lanes' curves for one view (see denseColumns).
struct ChartView::CurveCache {
    std::uint64_t analysis = ~std::uint64_t{0};  ///< the analysis generation (see m_analysisGeneration)
    double viewStart = 0.0, viewEnd = 0.0;
    int columns = 0;
    std::vector<std::size_t> offsets;
    std::vector<std::vector<core::ColumnRange>> ranges;
};

/// The curve being edited: a DOF over frames [first, last], its keys in seconds.
struct ChartView::EditState {
    core::DofId dof;
    int first = 0;
    int last = 0;
    core::Curve curve;
    core::Curve atPress;                       ///< the curve when the drag began (Esc goes back to it)
    std::optional<core::EditRegion> before;    ///< the edit layer there before a live drag's first step
    std::pair<int, int> dirty{0, -1};          ///< the frames a live drag has changed so far (empty: none)
    std::vector<double> ghost;                 ///< the DOF's angles at frames [first, last] when editing began
    std::vector<double> fitted;                ///< the fitted curve at those frames (what the keys were fitted to)
    bool ghostIsCaptured = false;              ///< no edit had touched its joint then: the ghost is as captured
    // A gait made from a curve set (a demo, a .cset): the set's curve is edited, over the gait cycle in %,
    // and the whole gait is baked again; its keys show in every cycle.
    bool setMode = false;
    std::string setJoint, setSide, setDof;     ///< the set's entry (side "both": it drives both sides)
    double phasePercent = 0.0;                 ///< where the edited side reads the curve (right of "both": 50)
    double cycleSeconds = 1.0;
    core::Curve startCurve;                    ///< the set's curve when editing began (the ghost)
    std::shared_ptr<const core::CurveSet> setBefore;  ///< the set before a live drag's first step
    /// The ghost's lowest and highest angle (the lane's angle range includes it).
    std::pair<double, double> ghostRange{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
};

ChartView::ChartView(Document* document, ViewState* viewState, QWidget* parent)
    : QWidget(parent), m_document(document), m_viewState(viewState), m_curveCache(std::make_unique<CurveCache>()) {
    setObjectName(QStringLiteral("chartView"));
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setMinimumSize(320, 200);
    setAttribute(Qt::WA_OpaquePaintEvent);
    m_large = QSettings().value(QStringLiteral("chart/large"), false).toBool();
    setToolTip(QString());  // tooltips come from event()
    connect(document, &Document::contentReset, this, &ChartView::onContentReset);
    connect(document, &Document::analysisChanged, this, &ChartView::onEditsOrAnalysis);
    connect(document, &Document::framesChanged, this, [this] { update(); });
    connect(document->undoStack(), &QUndoStack::indexChanged, this, [this] {
        if (m_applying || !m_edit || m_drag == Drag::MoveKeys) return;
        if (m_edit->setMode) return reloadFromSet();  // the set follows undo: its keys are still the motion's
        stopEditing();
        setMessage(tr("Curve editing ended: an undo or redo changed the motion. Press E to edit again."));
    });
    connect(viewState, &ViewState::frameChanged, this, [this] { update(); });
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
    update();
}

void ChartView::onEditsOrAnalysis() {
    // A new analysis may live where the one it replaced did (AnalysisUpdater reuses its memory): the caches
    // are keyed on this count, not on the analysis' address.
    ++m_analysisGeneration;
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

namespace {
struct Layout {
    double legend = 0.0, axis = 0.0, left = 0.0, right = 0.0, title = 0.0, gap = 0.0;
};
Layout layoutFor(const QFontMetricsF& fm) {
    Layout l;
    l.legend = fm.height() * 1.6;
    l.axis = fm.height() * 1.8;
    l.left = fm.horizontalAdvance(QStringLiteral("-180°")) + 10.0;
    l.right = fm.horizontalAdvance(QStringLiteral("R -180.0°")) + 12.0;
    l.title = fm.height() * 1.2;
    l.gap = fm.height() * 0.4;
    return l;
}
}  // namespace

QRectF ChartView::plotRect(int index) const {
    const std::vector<Lane> ls = lanes();
    if (index < 0 || index >= static_cast<int>(ls.size())) return {};
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * scale());
    const Layout l = layoutFor(QFontMetricsF(f));
    const double top = l.legend;
    const double bottom = height() - l.axis;
    const double laneHeight = (bottom - top) / static_cast<double>(ls.size());
    // Short lanes (a low dock, five lanes) draw their title inside the plot instead of above it.
    const double title = compactTitles() ? 0.0 : l.title;
    const double y0 = top + index * laneHeight + title;
    const double h = std::max(10.0, laneHeight - title - l.gap);
    return QRectF(l.left, y0, std::max(10.0, width() - l.left - l.right), h);
}

bool ChartView::compactTitles() const {
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * scale());
    const QFontMetricsF fm(f);
    const Layout l = layoutFor(fm);
    const double laneHeight = (height() - l.axis - l.legend) / static_cast<double>(std::max<std::size_t>(1, lanes().size()));
    return laneHeight < 5.0 * fm.height();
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
        setMessage(tr("The %1 has no clinical angles in this motion.").arg(QString::fromStdString(core::clinicalName(dof.joint, dof.side))));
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
                       .arg(QString::fromStdString(core::clinicalName(dof.joint, dof.side)),
                            QString::fromStdString(core::dofLabel(dof.joint, dof.slot)))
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
                   .arg(QString::fromStdString(core::clinicalName(dof.joint, dof.side)),
                        QString::fromStdString(core::dofLabel(dof.joint, dof.slot)), origin)
                   .arg(m_edit->curve.size()));
    update();
    return true;
}

void ChartView::stopEditing() {
    if (m_edit && m_drag == Drag::MoveKeys) takeBackPreview();
    m_edit.reset();
    m_selectedKeys.clear();
    if (m_drag == Drag::MoveKeys || m_drag == Drag::Box) m_drag = Drag::None;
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

namespace {
/// `curve` with the keys `selected` moved by (dt, dv); moving right, the rightmost goes first so that no
/// key is held back by a neighbour that moves too.
core::Curve movedKeys(core::Curve curve, const std::set<std::size_t>& selected, double dt, double dv) {
    std::vector<std::size_t> order(selected.begin(), selected.end());
    if (dt > 0.0) std::reverse(order.begin(), order.end());
    for (std::size_t i : order) {
        if (i >= curve.size()) continue;
        const core::Key& k = curve.keys()[i];
        curve = core::moveKey(curve, i, k.time + dt, k.value + dv);
    }
    return curve;
}
}  // namespace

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
    applyCurve(curve, tr("Handle type %1").arg(QString::fromLatin1(core::toString(type))), 0);
}

bool ChartView::setSelectedKey(double time, double valueDeg) {
    if (!m_edit || m_selectedKeys.size() != 1 || !std::isfinite(time) || !std::isfinite(valueDeg)) return false;
    const std::size_t i = *m_selectedKeys.begin();
    applyCurve(core::moveKey(m_edit->curve, i, time, valueDeg), tr("Key value"), 0);
    return true;
}

QString ChartView::episodesText(const core::DofId& dof) const {
    const auto analysis = m_document->analysis();
    if (!analysis) return {};
    QString name = capitalised(core::clinicalName(dof.joint, dof.side)) + QLatin1Char(' ') +
                   QString::fromStdString(core::dofLabel(dof.joint, dof.slot));
    for (const core::DeviationRow& r : analysis->report().rows) {
        if (!(r.dof == dof)) continue;
        QStringList lines{name + QStringLiteral(": %1 … %2, normal %3 … %4")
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
                         .arg(e.startFrame * dt, 0, 'f', 2)
                         .arg(e.endFrame * dt, 0, 'f', 2)
                         .arg(above ? QStringLiteral("+") : QStringLiteral("-"))
                         .arg(degreesText(e.peakExceedanceDeg))
                         .arg(e.peakFrame * dt, 0, 'f', 2);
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
        if (const auto key = keyAt(event->localPos())) {
            if (event->modifiers() & Qt::ShiftModifier) {
                if (!m_selectedKeys.erase(*key)) m_selectedKeys.insert(*key);
            } else if (!m_selectedKeys.count(*key)) {
                m_selectedKeys = {*key};
            }
            if (!m_selectedKeys.empty()) {
                m_drag = Drag::MoveKeys;
                m_edit->atPress = m_edit->curve;
                m_edit->before.reset();
                m_edit->dirty = {0, -1};
                m_gestureId = m_nextGesture++;
            }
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
            update();
            break;
        }
    }
    m_lastPos = p;
}

void ChartView::mouseReleaseEvent(QMouseEvent* event) {
    const Drag drag = m_drag;
    m_drag = Drag::None;
    if (drag == Drag::MoveKeys && m_edit && m_edit->before) {
        // Back to the state before the drag, then the whole drag as one undo command.
        takeBackPreview();
        const core::Curve moved = m_edit->curve;
        m_edit->curve = m_edit->atPress;
        applyCurve(moved, tr("Move keys"), 0, m_edit->dirty);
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
    switch (event->key()) {
        case Qt::Key_Home: frameAll(); return;
        case Qt::Key_F: frameSelection(); return;
        case Qt::Key_Plus:
        case Qt::Key_Equal: zoomTime(0.8, 0.5 * (m_viewStart + m_viewEnd)); return;
        case Qt::Key_Minus: zoomTime(1.25, 0.5 * (m_viewStart + m_viewEnd)); return;
        case Qt::Key_E:
            if (m_edit) stopEditing(), setMessage(tr("Curve editing ended."));
            else startEditing();
            return;
        case Qt::Key_Escape:
            if (m_drag == Drag::MoveKeys && m_edit) {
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
                                                                                          QString::fromLatin1(core::toString(k.handleType)));
            }
        }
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

void ChartView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * scale());
    p.setFont(f);
    p.setRenderHint(QPainter::Antialiasing, true);
    if (!m_document->hasContent()) return;
    const auto analysis = m_document->analysis();
    if (!analysis) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        const QString why = m_document->analysisError().isEmpty() ? tr("Analysing…") : m_document->analysisError();
        p.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap, why);
        return;
    }
    // What changes only with the analysis, the edits, the view, the size or the selection (the legend,
    // the lanes with their bands, curves and marks, the time axis) is drawn once into a layer; a repaint for
    // the moving frame (playback: 60 a second) draws the layer, the cursor line and the edited curve.
    const std::vector<Lane> ls = lanes();
    const Selection& sel = m_viewState->selection();
    // Not keyed on the edits: every edit brings a new analysis, and a drag's steps would draw it twice.
    LayerKey key{m_analysisGeneration, m_viewStart, m_viewEnd, size(), devicePixelRatioF(),
                 m_large, sel.clinical ? static_cast<int>(sel.clinical->joint) * 2 + static_cast<int>(sel.clinical->side) : -1,
                 sel.dofSlot, m_edit ? m_edit->ghostRange : std::pair<double, double>{}, m_edit ? m_edit->curve.size() : 0};
    if (!(key == m_layerKey) || m_layer.isNull()) {
        if (m_layer.isNull() || m_layer.size() != size() * devicePixelRatioF()) {
            // The format of a raster backing store: drawn over it without a conversion.
            m_layer = QImage(size() * devicePixelRatioF(), QImage::Format_ARGB32_Premultiplied);
            m_layer.setDevicePixelRatio(devicePixelRatioF());
        }
        m_layer.fill(palette().color(QPalette::Base));
        QPainter lp(&m_layer);
        lp.setFont(f);
        lp.setRenderHint(QPainter::Antialiasing, true);
        paintLegend(lp);
        for (std::size_t i = 0; i < ls.size(); ++i) paintLane(lp, static_cast<int>(i), ls[i]);
        paintTimeAxis(lp);
        m_layerKey = key;
    }
    p.drawImage(0, 0, m_layer);
    for (std::size_t i = 0; i < ls.size(); ++i) paintCursor(p, static_cast<int>(i), ls[i]);
    paintEditedCurve(p);
    if (m_drag == Drag::Box) {
        p.setPen(QPen(palette().color(QPalette::Highlight), 1.0, Qt::DashLine));
        p.setBrush(QColor(palette().color(QPalette::Highlight).red(), palette().color(QPalette::Highlight).green(),
                          palette().color(QPalette::Highlight).blue(), 40));
        p.drawRect(QRectF(m_pressPos, m_lastPos).normalized());
    }
}

void ChartView::paintLegend(QPainter& p) const {
    const QFontMetricsF fm(p.font());
    double x = 8.0;
    const double y = fm.height() * 0.8;
    auto item = [&](const QString& text, auto drawSwatch) {
        drawSwatch(QRectF(x, y - fm.ascent() * 0.5 - 4.0, 22.0 * scale(), 8.0));
        x += 26.0 * scale();
        p.setPen(palette().color(QPalette::Text));
        p.drawText(QPointF(x, y + fm.ascent() * 0.35), text);
        x += fm.horizontalAdvance(text) + 16.0;
    };
    auto line = [&](const QColor& c, Qt::PenStyle style) {
        return [&, c, style](QRectF r) {
            p.setPen(QPen(c, 2.0 * scale(), style));
            p.drawLine(QPointF(r.left(), r.center().y()), QPointF(r.right(), r.center().y()));
        };
    };
    auto box = [&](const QColor& c) {
        return [&, c](QRectF r) {
            p.setPen(Qt::NoPen);
            p.setBrush(c);
            p.drawRect(r);
        };
    };
    item(tr("Left"), line(kLeftColour, Qt::SolidLine));
    item(tr("Right"), line(kRightColour, Qt::DashLine));
    const auto analysis = m_document->analysis();
    item(tr("Normal range (%1)").arg(QString::fromStdString(analysis->norms().name)), box(QColor(0x00, 0x9E, 0x73, 50)));
    QColor border = rangeStateColor(RangeState::Borderline);
    border.setAlpha(150);
    item(tr("%1 borderline").arg(rangeStateMark(RangeState::Borderline)), box(border));
    QColor outside = rangeStateColor(RangeState::Outside);
    outside.setAlpha(150);
    item(tr("%1 outside").arg(rangeStateMark(RangeState::Outside)), box(outside));
}

const std::vector<core::ColumnRange>& ChartView::denseColumns(const core::DofId& dof, int columns) const {
    // Every curve of the lanes in one pass over the frames (core::columnRanges), kept until the analysis, the
    // view, the width or the lanes change: a repaint for the moving cursor reads no frame.
    const auto analysis = m_document->analysis();
    const core::ClinicalAngleSeries& angles = analysis->angles();
    std::vector<std::size_t> offsets;
    for (const Lane& l : lanes())
        for (core::Side side : {core::Side::Left, core::Side::Right})
            offsets.push_back(static_cast<std::size_t>(core::DofId{l.joint, side, l.slot}.column()));
    CurveCache& c = *m_curveCache;
    if (c.analysis != m_analysisGeneration || c.viewStart != m_viewStart || c.viewEnd != m_viewEnd || c.columns != columns ||
        c.offsets != offsets) {
        const double dt = frameTime();
        c.ranges = core::columnRanges(angles.frame(0), core::kAngleColumnCount, angles.frameCount(), offsets, 0.0, dt,
                                      m_viewStart, m_viewEnd + 0.5 * dt, columns);
        c.analysis = m_analysisGeneration;
        c.viewStart = m_viewStart;
        c.viewEnd = m_viewEnd;
        c.columns = columns;
        c.offsets = offsets;
    }
    const auto it = std::find(c.offsets.begin(), c.offsets.end(), static_cast<std::size_t>(dof.column()));
    return c.ranges[static_cast<std::size_t>(it - c.offsets.begin())];
}

void ChartView::paintLane(QPainter& p, int index, const Lane& lane) const {
    const auto analysis = m_document->analysis();
    const core::ClinicalAngleSeries& angles = analysis->angles();
    const QRectF r = plotRect(index);
    const auto [lo, hi] = angleRange(index);
    const QFontMetricsF fm(p.font());
    const double margin = analysis->report().borderlineMarginDeg;
    auto yOf = [&](double v) { return r.bottom() - (v - lo) / (hi - lo) * r.height(); };

    // Title: the DOF and, per side, "edited" when the edit layer changed its joint.
    const core::Skeleton& skeleton = m_document->skeleton();
    auto edited = [&](core::Side side) {
        const int j = analysis->jointOf(lane.joint, side);
        const int carrier = core::channelJoint(analysis->calibration(), lane.joint, side);
        const int joint = carrier >= 0 ? carrier : j;
        if (joint < 0 || m_document->edits().empty()) return false;
        const core::Joint& sj = skeleton.joints()[static_cast<std::size_t>(joint)];
        const int c0 = sj.firstChannel, c1 = c0 + static_cast<int>(sj.channels.size());
        for (const core::ChannelSpan& s : m_document->edits().spans())
            if (s.column >= c0 && s.column < c1) return true;
        return false;
    };
    QString title = capitalised(core::toString(lane.joint)) + QLatin1Char(' ') +
                    QString::fromStdString(core::dofLabel(lane.joint, lane.slot)) + QStringLiteral(" (°)");
    const core::NormLimit band = analysis->norms().effectiveLimit(lane.joint, lane.slot);
    if (!band.empty())
        title += QStringLiteral("   ") + tr("normal %1 … %2")
                                           .arg(band.minDeg ? degreesText(*band.minDeg) : QStringLiteral("–"),
                                                band.maxDeg ? degreesText(*band.maxDeg) : QStringLiteral("–"));
    QStringList tags;
    if (edited(core::Side::Left)) tags << tr("left edited");
    if (edited(core::Side::Right)) tags << tr("right edited");
    const QFont normalFont = p.font();
    QFont bold = normalFont;
    bold.setBold(true);
    const bool inside = compactTitles();
    const auto drawTitle = [&] {
        p.setFont(bold);
        const double titleWidth = QFontMetricsF(bold).horizontalAdvance(title);
        const double titleY = inside ? r.top() + fm.ascent() + 1.0 : r.top() - fm.descent() - 2.0;
        if (inside) {  // over the plot, on a pale ground so the curves do not cross the words
            QColor ground = palette().color(QPalette::Base);
            ground.setAlpha(210);
            const double tagsWidth = tags.isEmpty() ? 0.0 : fm.horizontalAdvance(tags.join(QStringLiteral(", "))) + 24.0;
            p.fillRect(QRectF(r.left() + 1.0, r.top() + 1.0, titleWidth + tagsWidth + 8.0, fm.height()), ground);
        }
        p.setPen(palette().color(QPalette::Text));
        p.drawText(QPointF(r.left() + (inside ? 4.0 : 0.0), titleY), title);
        p.setFont(normalFont);
        if (!tags.isEmpty()) {
            p.setPen(rangeStateColor(RangeState::Borderline).darker(140));
            p.drawText(QPointF(r.left() + titleWidth + (inside ? 14.0 : 10.0), titleY),
                       QStringLiteral("[%1]").arg(tags.join(QStringLiteral(", "))));
        }
    };
    if (!inside) drawTitle();

    // Frame, grid and angle ticks.
    p.setPen(QPen(palette().color(QPalette::Mid), 1.0));
    p.setBrush(Qt::NoBrush);
    p.drawRect(r);
    const double step = niceStep(hi - lo, std::max(2.0, r.height() / (fm.height() * 1.3)));
    for (double v = std::ceil(lo / step) * step; v <= hi; v += step) {
        const double y = yOf(v);
        p.setPen(QPen(palette().color(QPalette::Midlight), 1.0, v == 0.0 ? Qt::SolidLine : Qt::DotLine));
        p.drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
        p.setPen(palette().color(QPalette::Text));
        p.drawText(QRectF(0.0, y - fm.height(), r.left() - 4.0, 2.0 * fm.height()), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(core::withoutNegativeZero(v), 'g', 4));
    }

    p.save();
    p.setClipRect(r);
    // The normal range, shaded.
    const core::NormLimit lim = analysis->norms().effectiveLimit(lane.joint, lane.slot);
    if (!lim.empty()) {
        const double top = lim.maxDeg ? yOf(*lim.maxDeg) : r.top();
        const double bottom = lim.minDeg ? yOf(*lim.minDeg) : r.bottom();
        p.fillRect(QRectF(QPointF(r.left(), top), QPointF(r.right(), bottom)).normalized(), QColor(0x00, 0x9E, 0x73, 40));
    }

    // The curves: exact per pixel column when there are more samples than columns.
    const double dpr = devicePixelRatioF();
    const int columns = std::max(1, static_cast<int>(std::lround(r.width() * dpr)));
    const std::size_t n = angles.frameCount();
    const double dt = frameTime();
    std::vector<std::pair<QPointF, RangeState>> marks;
    for (core::Side side : {core::Side::Left, core::Side::Right}) {
        if (!angles.available(lane.joint, side) || n == 0) continue;
        const core::DofId dof{lane.joint, side, lane.slot};
        const double* values = angles.frame(0) + dof.column();
        // The curve as polylines (a NaN breaks it). Dense (more samples than pixel columns): each column's
        // first, extreme and last samples, so no peak is skipped.
        std::vector<QPolygonF> lines(1);
        std::vector<std::pair<double, std::pair<double, double>>> spans;  // dense: x and [min, max] per column
        const double inView = (m_viewEnd - m_viewStart) / dt;
        const bool dense = inView > columns;
        if (dense) {
            const std::vector<core::ColumnRange>& cols = denseColumns(dof, columns);
            spans.reserve(cols.size());
            for (int c = 0; c < columns; ++c) {
                const core::ColumnRange& cr = cols[static_cast<std::size_t>(c)];
                if (cr.count == 0) {
                    if (!lines.back().isEmpty()) lines.emplace_back();
                    continue;
                }
                const double x = r.left() + (c + 0.5) / dpr;
                const bool rising = cr.last >= cr.first;
                QPolygonF& line = lines.back();
                line << QPointF(x, yOf(cr.first)) << QPointF(x, yOf(rising ? cr.min : cr.max))
                     << QPointF(x, yOf(rising ? cr.max : cr.min)) << QPointF(x, yOf(cr.last));
                spans.push_back({x, {cr.min, cr.max}});
            }
        } else {
            const auto f0 = static_cast<std::size_t>(std::clamp(std::floor(m_viewStart / dt) - 1.0, 0.0, double(n - 1)));
            const auto f1 = static_cast<std::size_t>(std::clamp(std::ceil(m_viewEnd / dt) + 1.0, 0.0, double(n - 1)));
            for (std::size_t f = f0; f <= f1; ++f) {
                const double v = values[f * core::kAngleColumnCount];
                if (std::isnan(v)) {
                    if (!lines.back().isEmpty()) lines.emplace_back();
                    continue;
                }
                lines.back() << QPointF(r.left() + (static_cast<double>(f) * dt - m_viewStart) / (m_viewEnd - m_viewStart) * r.width(),
                                        yOf(v));
            }
        }
        // Outside the range: a halo in the severity colours under the curve. Dense: per column, the part of
        // its [min, max] in each zone (filled rectangles: stroking a wide pen along thousands of vertical
        // zig-zags cost seconds); sparse: the polyline stroked wide, clipped to each zone.
        if (!lim.empty()) {
            QColor border = rangeStateColor(RangeState::Borderline), outside = rangeStateColor(RangeState::Outside);
            border.setAlpha(150);
            outside.setAlpha(170);
            const double halfWidth = 3.5 * scale();
            auto halo = [&](double vA, double vB, const QColor& c) {  // the zone of values [vA, vB]
                const double lo = std::min(vA, vB), hi = std::max(vA, vB);
                if (dense) {
                    // Runs of neighbouring columns that reach into the zone, each one polygon (its upper
                    // edge left to right, its lower edge back), not aliased: pixel columns.
                    p.save();
                    p.setRenderHint(QPainter::Antialiasing, false);
                    p.setPen(Qt::NoPen);
                    p.setBrush(c);
                    QPolygonF upper, lower;
                    double lastX = -1e9;
                    auto flush = [&] {
                        if (upper.isEmpty()) return;
                        upper.prepend(QPointF(upper.front().x() - halfWidth, upper.front().y()));
                        upper.append(QPointF(upper.back().x() + halfWidth, upper.back().y()));
                        lower.prepend(QPointF(lower.front().x() - halfWidth, lower.front().y()));
                        lower.append(QPointF(lower.back().x() + halfWidth, lower.back().y()));
                        std::reverse(lower.begin(), lower.end());
                        p.drawPolygon(upper + lower);
                        upper.clear();
                        lower.clear();
                    };
                    for (const auto& [x, mm] : spans) {
                        const double a = std::max(mm.first, lo), b = std::min(mm.second, hi);
                        if (a > b || x - lastX > 1.5 / dpr) flush();
                        if (a > b) continue;
                        upper << QPointF(x, yOf(b) - halfWidth);
                        lower << QPointF(x, yOf(a) + halfWidth);
                        lastX = x;
                    }
                    flush();
                    p.restore();
                    return;
                }
                const QRectF zone = QRectF(QPointF(r.left(), yOf(hi)), QPointF(r.right(), yOf(lo))).normalized().intersected(r);
                if (zone.isEmpty()) return;
                p.save();
                p.setClipRect(zone, Qt::IntersectClip);
                p.setPen(QPen(c, 2.0 * halfWidth, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
                for (const QPolygonF& line : lines) p.drawPolyline(line);
                p.restore();
            };
            const double far = 1e9;
            if (lim.maxDeg) {
                halo(*lim.maxDeg, *lim.maxDeg + margin, border);
                halo(*lim.maxDeg + margin, far, outside);
            }
            if (lim.minDeg) {
                halo(*lim.minDeg, *lim.minDeg - margin, border);
                halo(*lim.minDeg - margin, -far, outside);
            }
        }
        const bool selected = m_viewState->selection().clinical && m_viewState->selection().clinical->joint == lane.joint &&
                              m_viewState->selection().clinical->side == side;
        const QColor colour = sideColour(side);
        const Qt::PenStyle style = side == core::Side::Left ? Qt::SolidLine : Qt::DashLine;
        p.setBrush(Qt::NoBrush);
        if (dense) {
            // One device pixel wide, not aliased (the points are pixel columns' centres): Qt's fast
            // cosmetic stroker; the selected side (and large mode) again one pixel lower for weight.
            // Antialiased, the ten curves of a 100 000-frame capture took 40 ms a repaint, 10 ms so.
            p.save();
            p.setRenderHint(QPainter::Antialiasing, false);
            QPen pen(colour, 0.0, style);
            pen.setCosmetic(true);
            p.setPen(pen);
            const int passes = (selected ? 2 : 1) * static_cast<int>(std::ceil(scale()));
            for (int pass = 0; pass < passes; ++pass) {
                if (pass > 0) p.translate(0.0, 1.0 / dpr);
                for (const QPolygonF& line : lines) p.drawPolyline(line);
            }
            p.restore();
        } else {
            p.setPen(QPen(colour, (selected ? 2.4 : 1.5) * scale(), style, Qt::FlatCap, Qt::RoundJoin));
            for (const QPolygonF& line : lines) p.drawPolyline(line);
        }

        // Each episode's text mark at its peak (drawn after the clip, so a peak at the edge keeps its mark).
        for (const core::DeviationRow& row : analysis->report().rows) {
            if (!(row.dof == dof)) continue;
            for (const core::DeviationEpisode& e : row.episodes) {
                const double t = static_cast<double>(e.peakFrame) * dt;
                if (t < m_viewStart || t > m_viewEnd) continue;
                const RangeState s = e.peakExceedanceDeg <= margin ? RangeState::Borderline : RangeState::Outside;
                const QPointF q = toPixel(index, t, e.peakValueDeg);
                const bool above = lim.maxDeg && e.peakValueDeg > *lim.maxDeg;
                const double y = above ? std::max(q.y() - 6.0, r.top() + fm.ascent())
                                       : std::min(q.y() + fm.ascent() + 4.0, r.bottom() - fm.descent());
                marks.push_back({QPointF(q.x() - fm.horizontalAdvance(rangeStateMark(s)) / 2.0, y), s});
            }
        }
    }
    p.restore();
    for (const auto& [at, state] : marks) {
        p.setPen(rangeStateColor(state).darker(140));
        p.drawText(at, rangeStateMark(state));
    }
    if (inside) drawTitle();

}

void ChartView::paintCursor(QPainter& p, int index, const Lane& lane) const {
    // The current frame: a line and the angle where it crosses each curve.
    const core::ClinicalAngleSeries& angles = m_document->analysis()->angles();
    const QRectF r = plotRect(index);
    const auto [lo, hi] = angleRange(index);
    const QFontMetricsF fm(p.font());
    auto yOf = [&, lo = lo, hi = hi](double v) { return r.bottom() - (v - lo) / (hi - lo) * r.height(); };
    const double dt = frameTime();
    const std::size_t n = angles.frameCount();
    const int frame = m_viewState->frame();
    const double t = frame * dt;
    if (t >= m_viewStart && t <= m_viewEnd && static_cast<std::size_t>(frame) < n) {
        const double x = r.left() + (t - m_viewStart) / (m_viewEnd - m_viewStart) * r.width();
        p.setPen(QPen(palette().color(QPalette::Text), 1.0 * scale()));
        p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
        double labelY = r.top() + fm.ascent() + 2.0;
        for (core::Side side : {core::Side::Left, core::Side::Right}) {
            if (!angles.available(lane.joint, side)) continue;
            const double v = angles.value(static_cast<std::size_t>(frame), core::DofId{lane.joint, side, lane.slot});
            if (std::isnan(v)) continue;
            const QPointF q(x, yOf(v));
            p.setPen(QPen(sideColour(side), 1.5));
            p.setBrush(palette().base());
            if (r.contains(q)) p.drawEllipse(q, 3.5 * scale(), 3.5 * scale());
            p.setPen(sideColour(side).darker(110));
            p.drawText(QPointF(r.right() + 6.0, labelY),
                       (side == core::Side::Left ? tr("L %1") : tr("R %1")).arg(degreesText(v)));
            labelY += fm.height();
        }
    }
}

void ChartView::paintEditedCurve(QPainter& p) const {
    const int lane = editedLane();
    if (lane < 0) return;
    const QRectF r = plotRect(lane);
    const core::Curve& curve = m_edit->curve;
    const bool setMode = m_edit->setMode;
    p.save();
    p.setClipRect(r.adjusted(-8, -8, 8, 8));
    const auto [lo, hi] = angleRange(lane);
    const auto px = [&, lo = lo, hi = hi](double t, double v) {
        return QPointF(r.left() + (t - m_viewStart) / (m_viewEnd - m_viewStart) * r.width(),
                       r.bottom() - (v - lo) / (hi - lo) * r.height());
    };
    // Key time (s of the clip, or % of the cycle) in cycle k to seconds; a curve set's keys show in every
    // cycle in view.
    const double cs = m_edit->cycleSeconds;
    const auto seconds = [&](double keyTime, int k) {
        return setMode ? (k * core::kCyclePercent + keyTime + m_edit->phasePercent) / core::kCyclePercent * cs : keyTime;
    };
    std::vector<int> cycles{0};
    if (setMode) {
        cycles.clear();
        for (int k = static_cast<int>(std::floor(m_viewStart / cs)) - 1; k <= static_cast<int>(std::ceil(m_viewEnd / cs)); ++k)
            cycles.push_back(k);
    }
    // A curve's Bézier segments, each drawn exactly: a Bézier maps to a Bézier under the view's affine map.
    const auto pathOf = [&](const core::Curve& c) {
        QPainterPath path;
        for (int k : cycles) {
            for (std::size_t i = 0; i < c.segmentCount(); ++i) {
                const core::BezierSegment sg = c.segment(i);
                QPointF q[4];
                for (int j = 0; j < 4; ++j) q[j] = px(seconds(sg.x[static_cast<std::size_t>(j)], k), sg.y[static_cast<std::size_t>(j)]);
                if (i == 0) path.moveTo(q[0]);
                if (sg.interpolation == core::Interpolation::Cubic) path.cubicTo(q[1], q[2], q[3]);
                else if (sg.interpolation == core::Interpolation::Linear) path.lineTo(q[3]);
                else path.lineTo(QPointF(q[3].x(), q[0].y())), path.lineTo(q[3]);
            }
        }
        return path;
    };

    // The ghost: the curve as it was when editing began, and the RMS of the change.
    const double dt = frameTime();
    const double dpr = devicePixelRatioF();
    const int columns = std::max(1, static_cast<int>(std::lround(r.width() * dpr)));
    QColor ghostColour = palette().color(QPalette::Text);
    ghostColour.setAlpha(140);
    QPen ghostPen(ghostColour, 0.0, Qt::DotLine);
    ghostPen.setCosmetic(true);  // Qt's fast stroker: a dotted wide pen along 10 000 points cost 0.7 s
    p.setPen(ghostPen);
    p.setBrush(Qt::NoBrush);
    double sumSquares = 0.0;
    std::size_t count = 0;
    if (setMode) {
        p.drawPath(pathOf(m_edit->startCurve));
        for (int i = 0; i < 1000; ++i) {
            const double x = i * core::kCyclePercent / 1000.0;
            const double d = curve.evaluate(x) - m_edit->startCurve.evaluate(x);
            sumSquares += d * d;
            ++count;
        }
    } else {
        QPolygonF ghost;
        const double t0 = m_edit->first * dt;
        if ((m_viewEnd - m_viewStart) / dt > columns) {
            const auto cols = core::columnRanges(m_edit->ghost.data(), 1, m_edit->ghost.size(), t0, dt, m_viewStart,
                                                 m_viewEnd + 0.5 * dt, columns);
            for (int c = 0; c < columns; ++c) {
                const core::ColumnRange& cr = cols[static_cast<std::size_t>(c)];
                if (cr.count == 0) continue;
                const double x = r.left() + (c + 0.5) / dpr;
                const bool rising = cr.last >= cr.first;
                ghost << QPointF(x, px(0.0, cr.first).y()) << QPointF(x, px(0.0, rising ? cr.min : cr.max).y())
                      << QPointF(x, px(0.0, rising ? cr.max : cr.min).y()) << QPointF(x, px(0.0, cr.last).y());
            }
        } else {
            for (std::size_t i = 0; i < m_edit->ghost.size(); ++i)
                if (!std::isnan(m_edit->ghost[i])) ghost << px(t0 + static_cast<double>(i) * dt, m_edit->ghost[i]);
        }
        p.drawPolyline(ghost);
        for (std::size_t i = 0; i < m_edit->fitted.size(); ++i) {
            if (std::isnan(m_edit->ghost[i])) continue;
            const double d = curve.evaluate(t0 + static_cast<double>(i) * dt) - m_edit->fitted[i];
            sumSquares += d * d;
            ++count;
        }
    }
    const double rms = count ? std::sqrt(sumSquares / static_cast<double>(count)) : 0.0;
    const QFontMetricsF fm(p.font());
    const QString rmsText = setMode ? tr("dotted: the set's curve when editing began; RMS change %1").arg(degreesText(rms))
                            : m_edit->ghostIsCaptured ? tr("dotted: as captured; RMS change %1").arg(degreesText(rms))
                                                      : tr("dotted: before this editing; RMS change %1").arg(degreesText(rms));
    const QRectF rmsBox(r.right() - fm.horizontalAdvance(rmsText) - 8.0, r.top() + 1.0, fm.horizontalAdvance(rmsText) + 7.0,
                        fm.height());
    QColor ground = palette().color(QPalette::Base);
    ground.setAlpha(210);
    p.fillRect(rmsBox, ground);
    p.setPen(palette().color(QPalette::Text));
    p.drawText(QPointF(rmsBox.left() + 4.0, r.top() + fm.ascent() + 1.0), rmsText);

    // The keys' curve, thin over the angles it makes (a capture's differ by the fit's residual, at most its
    // tolerance). A cosmetic pen: Qt's fast stroker flattens the cubics itself; a 1.2 px pen sent the
    // path of 600 keys through the general stroker and took 200 ms a repaint.
    const QColor colour = sideColour(m_edit->dof.side);
    QPen keysPen(colour.darker(160), 0.0, Qt::SolidLine);
    keysPen.setCosmetic(true);
    p.setPen(keysPen);
    p.setBrush(Qt::NoBrush);
    p.drawPath(pathOf(curve));
    // Keys (diamonds; selected filled) and the handles of the selected ones.
    const auto& keys = curve.keys();
    const std::size_t n = keys.size();
    const double size = 5.0 * scale();
    const double span = setMode ? core::kCyclePercent : 0.0;  // a periodic curve's neighbours wrap
    for (std::size_t i = 0; i < n; ++i) {
        const bool sel = m_selectedKeys.count(i) > 0;
        const double prevGap = i > 0 ? keys[i].time - keys[i - 1].time
                                     : (setMode && n > 1 ? keys[0].time + span - keys[n - 1].time : 0.0);
        const double nextGap = i + 1 < n ? keys[i + 1].time - keys[i].time
                                         : (setMode && n > 1 ? keys[0].time + span - keys[i].time : 0.0);
        for (int k : cycles) {
            const double t = seconds(keys[i].time, k);
            if (t < m_viewStart - 1.0 || t > m_viewEnd + 1.0) continue;
            const QPointF at = px(t, keys[i].value);
            if (sel) {
                const auto [inSlope, outSlope] = curve.keySlopes(i);
                const double lenIn = (prevGap > 0 ? prevGap : nextGap) / 3.0, lenOut = (nextGap > 0 ? nextGap : prevGap) / 3.0;
                const QPointF hin = px(seconds(keys[i].time - lenIn, k), keys[i].value - inSlope * lenIn);
                const QPointF hout = px(seconds(keys[i].time + lenOut, k), keys[i].value + outSlope * lenOut);
                p.setPen(QPen(palette().color(QPalette::Text), 1.0));
                p.drawLine(hin, at);
                p.drawLine(at, hout);
                p.setBrush(palette().base());
                p.drawEllipse(hin, 3.0 * scale(), 3.0 * scale());
                p.drawEllipse(hout, 3.0 * scale(), 3.0 * scale());
            }
            QPolygonF diamond({QPointF(at.x(), at.y() - size), QPointF(at.x() + size, at.y()), QPointF(at.x(), at.y() + size),
                               QPointF(at.x() - size, at.y())});
            p.setPen(QPen(colour.darker(150), 1.2));
            p.setBrush(sel ? palette().color(QPalette::Highlight) : palette().color(QPalette::Base));
            p.drawPolygon(diamond);
        }
    }
    p.restore();
}

void ChartView::paintTimeAxis(QPainter& p) const {
    const QRectF r = plotRect(0);
    if (r.isEmpty()) return;
    const QFontMetricsF fm(p.font());
    const double y = height() - layoutFor(fm).axis + 4.0;
    const double span = m_viewEnd - m_viewStart;
    const double step = niceStep(span, std::max(2.0, r.width() / (fm.horizontalAdvance(QStringLiteral("000.00 s")) * 1.5)));
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    p.setPen(palette().color(QPalette::Text));
    for (double t = std::ceil(m_viewStart / step) * step; t <= m_viewEnd + 1e-12; t += step) {
        const double x = r.left() + (t - m_viewStart) / span * r.width();
        p.drawLine(QPointF(x, y - 4.0), QPointF(x, y));
        const QString label = QString::number(t, 'f', decimals);
        p.drawText(QPointF(x - fm.horizontalAdvance(label) / 2.0, y + fm.ascent() + 1.0), label);
    }
    const QString unit = tr("time (s)");
    p.drawText(QPointF(r.right() + 6.0, y + fm.ascent() + 1.0), unit);
}

}  // namespace kinema::ui
