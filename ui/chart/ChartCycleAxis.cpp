// ChartView: the time axis in % of the gait cycle (see ChartView.h). The view is one gait cycle and follows
// the current frame from cycle to cycle; the axis reads 0-100 % of that cycle.
#include "ui/chart/ChartView.h"

#include <algorithm>
#include <cmath>

#include <QPainter>

#include "core/GaitAnalysis.h"
#include "ui/document/Document.h"
#include "ui/document/GaitModel.h"
#include "ui/document/ViewState.h"
#include "ui/document/ViewStyle.h"
#include "ui/chart/ChartSupport.h"

namespace kinema::ui {
using namespace chart;

namespace {
/// Times closer than this (seconds) are the same: a cycle's end is the next cycle's start.
constexpr double kSameTime = 1e-9;
}  // namespace

std::optional<std::pair<double, double>> ChartView::cycleWindow() const {
    if (!m_document->hasContent()) return std::nullopt;
    const double t = m_viewState->frame() * frameTime();
    if (m_document->gaitSet()) {
        // A gait baked from a curve set repeats every cycle from time 0: the whole cycle holding the frame
        // (the last whole one after the clip's last complete cycle).
        const double c = m_document->gaitCycleSeconds();
        const double whole = std::floor(clipSeconds() / c + kSameTime);
        if (!(c > 0.0) || whole < 1.0) return std::nullopt;
        const double k = std::clamp(std::floor(t / c + kSameTime), 0.0, whole - 1.0);
        return std::pair{k * c, (k + 1.0) * c};
    }
    // A capture: the left foot's cycles the gait analysis found (turns and stops left out).
    const auto gait = m_gait ? m_gait->analysis() : nullptr;
    if (!gait) return std::nullopt;
    std::optional<std::pair<double, double>> nearest;
    double nearestDistance = 0.0;
    for (const core::GaitCycle& cycle : gait->cycles) {
        if (cycle.side != core::Side::Left) continue;
        const double a = cycle.start * frameTime(), b = cycle.end * frameTime();
        if (t >= a - kSameTime && t < b - kSameTime) return std::pair{a, b};
        const double d = t < a ? a - t : t - b;
        if (!nearest || d < nearestDistance) nearest = std::pair{a, b}, nearestDistance = d;
    }
    return nearest;
}

bool ChartView::setCyclePercent(bool on) {
    if (on == m_cyclePercent) return true;
    if (on && !cycleWindow()) {
        setMessage(m_document->gaitSet() || !m_document->hasContent()
                       ? tr("The clip holds no whole gait cycle to show in %.")
                       : tr("No gait cycle of the left foot was found: the Gait tab says why. The time axis stays in seconds."));
        return false;
    }
    m_cyclePercent = on;
    if (on) {
        m_viewBeforeCycle = {m_viewStart, m_viewEnd};
        showCycleWindow();
        setMessage(tr("Time axis in % of the gait cycle: the view follows the current frame's cycle. Home goes back to seconds."));
    } else {
        setMessage(tr("Time axis in seconds."));
        setTimeView(m_viewBeforeCycle.first, m_viewBeforeCycle.second);
    }
    emit cursorsChanged();
    update();
    return true;
}

void ChartView::showCycleWindow() {
    const auto w = cycleWindow();
    if (!w || (std::abs(w->first - m_viewStart) < kSameTime && std::abs(w->second - m_viewEnd) < kSameTime)) return;
    m_showingCycle = true;
    setTimeView(w->first, w->second);
    m_showingCycle = false;
}

void ChartView::leaveCycleAxis() {
    if (!m_cyclePercent || m_showingCycle) return;
    m_cyclePercent = false;
    setMessage(tr("Time axis in seconds."));
    emit cursorsChanged();
}

double ChartView::wrapIntoCycleWindow(double seconds) const {
    if (!m_cyclePercent) return seconds;
    const auto w = cycleWindow();
    if (!w) return seconds;
    const double c = w->second - w->first;
    while (seconds >= w->second - kSameTime && seconds - c >= 0.0) seconds -= c;
    while (seconds < w->first - kSameTime) seconds += c;
    return seconds;
}

void ChartView::paintCycleAxis(QPainter& p, double y) const {
    const QRectF r = plotRect(0);
    const QFontMetricsF fm(p.font());
    const double step = niceStep(core::kCyclePercent, std::max(2.0, r.width() / (fm.horizontalAdvance(QStringLiteral("100 %")) * 2.5)));
    // The unit at the widget's right edge; a tick label it would overlap (the "100 %" in a narrow margin)
    // is left out, its tick kept.
    const QString unit = m_document->gaitSet() ? tr("cycle") : tr("left cycle");
    const double unitX = width() - fm.horizontalAdvance(unit) - 4.0;
    for (double percent = 0.0; percent <= core::kCyclePercent + kSameTime; percent += step) {
        const double x = r.left() + percent / core::kCyclePercent * r.width();
        p.drawLine(QPointF(x, y - 4.0), QPointF(x, y));
        const QString label = QStringLiteral("%1 %").arg(QLocale().toString(percent, 'f', 0));
        const double labelX = x - fm.horizontalAdvance(label) / 2.0;
        if (labelX + fm.horizontalAdvance(label) + 6.0 <= unitX) p.drawText(QPointF(labelX, y + fm.ascent() + 1.0), label);
    }
    p.drawText(QPointF(unitX, y + fm.ascent() + 1.0), unit);
}

}  // namespace kinema::ui
