// ChartView: the paper's two gait-cycle cursor lines on a gait made from a curve set (see ChartView.h).
#include "ui/chart/ChartView.h"

#include <algorithm>
#include <cmath>

#include <QPainter>
#include <QSettings>

#include "ui/document/Document.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/ViewState.h"
#include "ui/document/Vocabulary.h"
#include "ui/chart/ChartSupport.h"

namespace kinema::ui {
using namespace chart;

namespace {
/// The baked gait's right side is half a cycle behind the left (io::bakeGaitOnDefaultSkeleton).
constexpr double kRightPhasePercent = 50.0;
/// The lock's offset: "right = left + 50 %".
constexpr double kLockedOffsetPercent = 50.0;

double wrapPercent(double p) {
    p = std::fmod(p, core::kCyclePercent);
    return p < 0.0 ? p + core::kCyclePercent : p;
}
}  // namespace

bool ChartView::showsCycleCursors() const {
    return m_document->hasContent() && m_document->gaitSet() != nullptr && m_document->analysis() != nullptr;
}

void ChartView::setCursorsLocked(bool locked) {
    if (locked == m_cursorLock) return;
    m_cursorLock = locked;
    if (locked) m_rightCursorOffset = kLockedOffsetPercent;
    QSettings().setValue(QStringLiteral("chart/cursorLock"), locked);
    emit cursorsChanged();
    update();
}

double ChartView::cycleCursorSeconds(core::Side side) const {
    const double t = m_viewState->frame() * frameTime();
    if (side == core::Side::Left) return t;
    const double c = m_document->gaitCycleSeconds();
    double r = t + m_rightCursorOffset / core::kCyclePercent * c;
    if (r > clipSeconds() + 1e-9 && r - c >= 0.0) r -= c;
    return wrapIntoCycleWindow(r);
}

double ChartView::cycleCursorPercent(core::Side side) const {
    const double c = m_document->gaitCycleSeconds();
    const double p = cycleCursorSeconds(side) / c * core::kCyclePercent;
    return wrapPercent(side == core::Side::Left ? p : p - kRightPhasePercent);
}

std::optional<double> ChartView::cycleCursorAngle(core::Side line, int index, core::Side curve) const {
    const auto analysis = m_document->analysis();
    const std::vector<Lane> ls = lanes();
    if (!analysis || index < 0 || index >= static_cast<int>(ls.size())) return std::nullopt;
    const core::ClinicalAngleSeries& angles = analysis->angles();
    const Lane lane = ls[static_cast<std::size_t>(index)];
    if (!angles.available(lane.joint, curve) || angles.frameCount() == 0) return std::nullopt;
    // Between frames the curve is drawn as a straight piece: the line crosses it there.
    const double f = std::clamp(cycleCursorSeconds(line) / frameTime(), 0.0, static_cast<double>(angles.frameCount() - 1));
    const auto f0 = static_cast<std::size_t>(std::floor(f));
    const std::size_t f1 = std::min(f0 + 1, angles.frameCount() - 1);
    const core::DofId dof{lane.joint, curve, lane.slot};
    const double a = angles.value(f0, dof), b = angles.value(f1, dof);
    const double s = f - static_cast<double>(f0);
    const double v = s == 0.0 ? a : a + (b - a) * s;
    if (std::isnan(v)) return std::nullopt;
    return v;
}

std::optional<core::Side> ChartView::cycleCursorAt(const QPointF& pos) const {
    if (!showsCycleCursors() || laneAt(pos) < 0) return std::nullopt;
    const QRectF r = plotRect(0);
    std::optional<core::Side> best;
    double bestDistance = kPickPixels * scale();
    for (core::Side side : {core::Side::Left, core::Side::Right}) {
        const double t = cycleCursorSeconds(side);
        if (t < m_viewStart || t > m_viewEnd) continue;
        const double x = r.left() + (t - m_viewStart) / (m_viewEnd - m_viewStart) * r.width();
        if (std::abs(x - pos.x()) <= bestDistance) bestDistance = std::abs(x - pos.x()), best = side;
    }
    return best;
}

void ChartView::dragCursorTo(double x) {
    const double c = m_document->gaitCycleSeconds();
    const double t = std::clamp(secondsAt(x), 0.0, clipSeconds());
    const auto frameAt = [&](double seconds) {
        if (seconds < 0.0) seconds += c;  // the left line half a cycle before the clip: a cycle later
        return static_cast<int>(std::lround(seconds / frameTime()));
    };
    if (m_draggedCursor == core::Side::Left) {
        m_viewState->setFrame(frameAt(t));
    } else if (m_cursorLock) {
        m_viewState->setFrame(frameAt(t - kLockedOffsetPercent / core::kCyclePercent * c));
    } else {
        // Unlocked, the right line moves alone: the right side read at another part of its cycle.
        m_rightCursorOffset = wrapPercent((t - cycleCursorSeconds(core::Side::Left)) / c * core::kCyclePercent);
        update();
    }
}

void ChartView::moveRightCursor(double percent) {
    if (!showsCycleCursors()) return;
    if (m_cursorLock) {
        const double c = m_document->gaitCycleSeconds();
        m_viewState->setFrame(m_viewState->frame() + static_cast<int>(std::lround(percent / core::kCyclePercent * c / frameTime())));
        return;
    }
    m_rightCursorOffset = wrapPercent(m_rightCursorOffset + percent);
    update();
}

void ChartView::paintCycleCursors(QPainter& p, int index, const Lane& lane) const {
    const QRectF r = plotRect(index);
    const QFontMetricsF fm(p.font());
    double labelY = r.top() + fm.ascent() + 2.0;
    for (core::Side line : {core::Side::Left, core::Side::Right}) {
        const double t = cycleCursorSeconds(line);
        if (t < m_viewStart || t > m_viewEnd) continue;
        const double x = r.left() + (t - m_viewStart) / (m_viewEnd - m_viewStart) * r.width();
        const QColor colour = sideColour(line);
        p.setPen(QPen(colour.darker(115), 1.6 * scale(), line == core::Side::Left ? Qt::SolidLine : Qt::DashLine));
        p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
        if (index + 1 == static_cast<int>(lanes().size())) {  // the side's percent of its cycle, under the last lane
            const QString head = (line == core::Side::Left ? tr("L %1 %") : tr("R %1 %")).arg(localNumber(cycleCursorPercent(line), 0));
            const double w = fm.horizontalAdvance(head) + 6.0;
            QColor ground = palette().color(QPalette::Base);
            ground.setAlpha(220);
            const QRectF box(std::min(x + 3.0, r.right() - w), r.bottom() + 1.0, w, fm.height());
            p.fillRect(box, ground);
            p.setPen(colour.darker(130));
            p.drawText(box, Qt::AlignCenter, head);
        }
        const auto [lo, hi] = angleRange(index);
        // Each curve's crossing: a dot and its angle beside it; the line's own side in the margin too.
        for (core::Side curve : {core::Side::Left, core::Side::Right}) {
            const auto v = cycleCursorAngle(line, index, curve);
            if (!v) continue;
            const QPointF q(x, r.bottom() - (*v - lo) / (hi - lo) * r.height());
            if (!r.contains(q)) continue;
            p.setPen(QPen(sideColour(curve), 1.5));
            p.setBrush(palette().base());
            p.drawEllipse(q, 3.5 * scale(), 3.5 * scale());
            const QString text = degreesText(*v);
            const double w = fm.horizontalAdvance(text);
            // The left curve's angle left of the line, the right's right of it: two crossings close together
            // stay readable.
            const bool before = curve == core::Side::Left ? x - 6.0 - w > r.left() : x + 6.0 + w > r.right();
            const double tx = before ? x - 6.0 - w : x + 6.0;
            p.setPen(sideColour(curve).darker(130));
            p.drawText(QPointF(tx, std::clamp(q.y() - 4.0, r.top() + fm.ascent(), r.bottom() - 2.0)), text);
            if (curve == line) {
                p.drawText(QPointF(r.right() + 6.0, labelY), (line == core::Side::Left ? tr("L %1") : tr("R %1")).arg(text));
                labelY += fm.height();
            }
        }
    }
    (void)lane;
}

}  // namespace kinema::ui
