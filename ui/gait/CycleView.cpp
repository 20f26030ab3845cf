#include "ui/gait/CycleView.h"

#include <algorithm>
#include <cmath>

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include "core/GaitAnalysis.h"
#include "ui/document/GaitModel.h"
#include "ui/document/ViewState.h"
#include "ui/document/ViewStyle.h"
#include "ui/document/Vocabulary.h"

namespace kinema::ui {

namespace {

using core::GaitVariable;
using core::Side;

constexpr int kRows = 4, kColumns = 3;
// The clinical page: rows pelvis, hip, knee, ankle/foot; columns sagittal, frontal, transverse.
constexpr std::optional<GaitVariable> kPage[kRows][kColumns] = {
    {GaitVariable::PelvisTilt, GaitVariable::PelvisObliquity, GaitVariable::PelvisRotation},
    {GaitVariable::HipFlexion, GaitVariable::HipAdduction, GaitVariable::HipRotation},
    {GaitVariable::KneeFlexion, GaitVariable::KneeAdduction, GaitVariable::KneeRotation},
    {GaitVariable::AnkleDorsiflexion, std::nullopt, GaitVariable::FootProgression}};

// The cells that carry the percent labels: the bottom row's, and the knee's frontal cell above the empty one.
bool labelsPercent(int row, int column) { return !(row + 1 < kRows && kPage[row + 1][column]); }

QString label(GaitVariable v) { return shownGaitVariable(v); }

QString positive(GaitVariable v) { return QStringLiteral("+ ") + vocabulary(core::gaitVariablePositive(v)); }

QPen sidePen(Side side, double width, bool mean) {
    QColor c = sideColour(side);
    if (!mean) c.setAlpha(110);
    QPen pen(c, width);
    pen.setCapStyle(Qt::FlatCap);
    if (mean && side == Side::Right) pen.setStyle(Qt::DashLine);
    return pen;
}

double meanFootOff(const core::GaitAnalysis& a, Side side) {
    double sum = 0.0;
    int n = 0;
    for (const core::GaitCycle& c : a.cycles)
        if (c.side == side) sum += c.footOffPercent(), ++n;
    return n ? sum / n : std::nan("");
}

}  // namespace

CycleView::CycleView(GaitModel* model, ViewState* viewState, QWidget* parent)
    : QWidget(parent), m_model(model), m_viewState(viewState) {
    setObjectName(QStringLiteral("gaitCycleView"));
    setAttribute(Qt::WA_OpaquePaintEvent);
    setToolTip(tr("Every gait variable over the gait cycle: thin lines are single cycles, thick lines the "
                  "side's mean (left red, right blue dashed), grey the normal band (mean ± 1 SD), vertical "
                  "lines toe off. Click to go to that percent of the current cycle."));
    auto repaint = [this] { update(); };
    connect(model, &GaitModel::analysisChanged, this, repaint);
    connect(model, &GaitModel::comparisonChanged, this, repaint);
    connect(model, &GaitModel::busyChanged, this, repaint);
    connect(viewState, &ViewState::frameChanged, this, repaint);
}

std::optional<GaitVariable> CycleView::variableAt(int row, int column) {
    if (row < 0 || row >= kRows || column < 0 || column >= kColumns) return std::nullopt;
    return kPage[row][column];
}

QRectF CycleView::cellRect(int row, int column, const QRectF& area) const {
    const double header = fontMetrics().height() * 1.5;
    const double w = area.width() / kColumns, h = (area.height() - header) / kRows;
    return {area.left() + column * w, area.top() + header + row * h, w, h};
}

namespace {
// The plot inside a cell: room for the angle labels on the left and a little air; the title is written
// inside the plot's top, the percent labels below the bottom row only (every row shares them), so that the
// page stays readable in a dock a third of the screen high.
QRectF plotIn(const QRectF& cell, const QFontMetricsF& fm, bool bottomRow) {
    const double left = fm.horizontalAdvance(QStringLiteral("-180°")) + 8.0;
    return cell.adjusted(left, 3.0, -8.0, bottomRow ? -fm.height() * 1.3 : -4.0);
}
}  // namespace

QRectF CycleView::plotRect(GaitVariable variable) const {
    for (int r = 0; r < kRows; ++r)
        for (int c = 0; c < kColumns; ++c)
            if (kPage[r][c] == variable) return plotIn(cellRect(r, c, QRectF(rect())), QFontMetricsF(font()), labelsPercent(r, c));
    return {};
}

CycleView::Range CycleView::valueRange(GaitVariable v) const {
    double lo = INFINITY, hi = -INFINITY;
    auto add = [&](double x) {
        if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
    };
    const auto vi = static_cast<std::size_t>(v);
    for (const auto& a : {m_model->analysis(), m_model->comparison()}) {
        if (!a) continue;
        for (std::size_t s = 0; s < 2; ++s) {
            for (const core::CycleCurve& c : a->curves[s][vi])
                for (double x : c) add(x);
            for (double x : a->statistics[s][vi].mean) add(x);
        }
        if (a->band)
            if (const core::GaitBandCurve* b = a->band->curve(v))
                for (int i = 0; i < core::kCyclePoints; ++i) add(b->mean[i] - b->sd[i]), add(b->mean[i] + b->sd[i]);
    }
    if (!(hi >= lo)) return {};
    if (hi - lo < 10.0) {
        const double mid = 0.5 * (lo + hi);
        lo = mid - 5.0, hi = mid + 5.0;
    }
    const double pad = 0.08 * (hi - lo);
    return {lo - pad, hi + pad};
}

QPointF CycleView::pointAt(GaitVariable variable, double percent, double valueDeg) const {
    const QRectF r = plotRect(variable);
    const Range range = valueRange(variable);
    return {r.left() + r.width() * percent / 100.0,
            r.bottom() - r.height() * (valueDeg - range.lo) / (range.hi - range.lo)};
}

std::optional<double> CycleView::cursorPercent(Side side) const {
    const auto a = m_model->analysis();
    if (!a) return std::nullopt;
    const core::GaitCycle* c = a->cycleAt(side, static_cast<double>(m_viewState->frame()));
    if (!c) return std::nullopt;
    return c->percentOf(static_cast<double>(m_viewState->frame()));
}

void CycleView::paintCell(QPainter& p, GaitVariable v, const QRectF& cell, bool bottomRow) const {
    const QFontMetricsF fm(font());
    const QRectF plot = plotIn(cell, fm, bottomRow);
    const Range range = valueRange(v);
    const auto vi = static_cast<std::size_t>(v);
    auto x = [&](double pct) { return plot.left() + plot.width() * pct / 100.0; };
    auto y = [&](double deg) { return plot.bottom() - plot.height() * (deg - range.lo) / (range.hi - range.lo); };

    p.fillRect(plot, Qt::white);
    // Angle grid and labels.
    const double step = niceStep(range.hi - range.lo, std::max(2.0, plot.height() / (fm.height() * 2.2)));
    p.setPen(QColor(0xE4, 0xE4, 0xE4));
    for (double t = std::ceil(range.lo / step) * step; t <= range.hi; t += step) {
        p.setPen(std::abs(t) < 1e-9 ? QColor(0xA0, 0xA0, 0xA0) : QColor(0xE4, 0xE4, 0xE4));
        p.drawLine(QPointF(plot.left(), y(t)), QPointF(plot.right(), y(t)));
        p.setPen(QColor(0x50, 0x50, 0x50));
        p.drawText(QRectF(cell.left(), y(t) - fm.height() / 2, plot.left() - cell.left() - 4.0, fm.height()),
                   Qt::AlignRight | Qt::AlignVCenter, QString::number(core::withoutNegativeZero(t)) + QChar(0x00B0));
    }
    // Percent ticks (labelled under the bottom row).
    for (int pct = 0; pct <= 100; pct += 20) {
        p.setPen(QColor(0xEC, 0xEC, 0xEC));
        p.drawLine(QPointF(x(pct), plot.top()), QPointF(x(pct), plot.bottom()));
        if (!bottomRow) continue;
        p.setPen(QColor(0x50, 0x50, 0x50));
        p.drawText(QRectF(x(pct) - 20.0, plot.bottom() + 1.0, 40.0, fm.height()), Qt::AlignHCenter | Qt::AlignTop,
                   pct == 100 ? QStringLiteral("100 %") : QString::number(pct));
    }
    // The title inside the plot's top, on the white.
    QFont bold = font();
    bold.setBold(true);
    p.setFont(bold);
    p.setPen(palette().color(QPalette::WindowText));
    const QRectF titleBox(plot.left() + 4.0, plot.top() + 1.0, plot.width() - 8.0, fm.height());
    p.drawText(titleBox, Qt::AlignLeft | Qt::AlignTop, label(v));
    p.setFont(font());
    p.setPen(QColor(0x60, 0x60, 0x60));
    p.drawText(titleBox, Qt::AlignRight | Qt::AlignTop, positive(v));

    const auto a = m_model->analysis();
    if (!a) return;
    // The band.
    if (a->band)
        if (const core::GaitBandCurve* b = a->band->curve(v)) {
            QPainterPath band;
            for (int i = 0; i < core::kCyclePoints; ++i) {
                const QPointF pt(x(i), y(b->mean[i] + b->sd[i]));
                i == 0 ? band.moveTo(pt) : band.lineTo(pt);
            }
            for (int i = core::kCyclePoints - 1; i >= 0; --i) band.lineTo(x(i), y(b->mean[i] - b->sd[i]));
            band.closeSubpath();
            p.fillPath(band, QColor(0, 0, 0, 38));
        }
    auto curvePath = [&](const core::CycleCurve& c) {
        QPainterPath path;
        bool pen = false;
        for (int i = 0; i < core::kCyclePoints; ++i) {
            if (!std::isfinite(c[i])) {
                pen = false;
                continue;
            }
            const QPointF pt(x(i), y(c[i]));
            pen ? path.lineTo(pt) : path.moveTo(pt);
            pen = true;
        }
        return path;
    };
    p.save();
    p.setClipRect(plot);
    p.setRenderHint(QPainter::Antialiasing);
    p.setBrush(Qt::NoBrush);
    for (Side side : core::kBothSides) {
        const auto s = static_cast<std::size_t>(side);
        p.setPen(sidePen(side, 1.0, false));
        for (const core::CycleCurve& c : a->curves[s][vi]) p.drawPath(curvePath(c));
    }
    if (const auto other = m_model->comparison())
        for (Side side : core::kBothSides) {
            const core::CycleStatistics& st = other->statistics[static_cast<std::size_t>(side)][vi];
            if (st.count == 0) continue;
            QPen pen(sideColour(side).darker(140), 2.0, Qt::DotLine);
            p.setPen(pen);
            p.drawPath(curvePath(st.mean));
        }
    for (Side side : core::kBothSides) {
        const core::CycleStatistics& st = a->statistics[static_cast<std::size_t>(side)][vi];
        if (st.count == 0) continue;
        p.setPen(sidePen(side, 2.6, true));
        p.drawPath(curvePath(st.mean));
        const double off = meanFootOff(*a, side);
        if (std::isfinite(off)) {
            QPen pen(sideColour(side), 1.2, side == Side::Left ? Qt::SolidLine : Qt::DashLine);
            p.setPen(pen);
            p.drawLine(QPointF(x(off), plot.top()), QPointF(x(off), plot.top() + plot.height() * 0.18));
        }
        if (const auto cursor = cursorPercent(side)) {
            QPen pen(sideColour(side), 1.6);
            p.setPen(pen);
            p.drawLine(QPointF(x(*cursor), plot.top()), QPointF(x(*cursor), plot.bottom()));
        }
    }
    p.restore();
    p.setPen(QColor(0xB0, 0xB0, 0xB0));
    p.drawRect(plot);
}

void CycleView::paintPage(QPainter& p, const QRectF& area) const {
    p.fillRect(area, palette().color(QPalette::Window));
    const QFontMetricsF fm(font());
    const auto a = m_model->analysis();
    // The legend line.
    QString legend = tr("Left red, right blue dashed · thin: each cycle, thick: the side's mean · ticks at the top: toe off");
    if (a && a->band)
        legend += tr(" · grey: %1 (mean ± 1 SD)").arg(vocabulary(a->band->name));
    if (m_model->comparison()) legend += tr(" · dotted: %1").arg(m_model->comparisonName());
    p.setPen(palette().color(QPalette::WindowText));
    p.drawText(QRectF(area.left() + 6.0, area.top(), area.width() - 12.0, fm.height() * 1.5),
               Qt::AlignLeft | Qt::AlignVCenter, fm.elidedText(legend, Qt::ElideRight, area.width() - 12.0));
    for (int r = 0; r < kRows; ++r)
        for (int c = 0; c < kColumns; ++c)
            if (kPage[r][c]) paintCell(p, *kPage[r][c], cellRect(r, c, area), labelsPercent(r, c));
    if (!a || !a->hasCycles()) {
        QString text;
        if (m_model->isBusy() || !a)
            text = tr("Finding the gait cycles…");
        else
            text = a->messages.empty() ? tr("No gait cycles in this motion.")
                                       : QString::fromStdString(a->messages.front());
        const QRectF box = area.adjusted(area.width() * 0.15, area.height() * 0.4, -area.width() * 0.15,
                                         -area.height() * 0.4);
        p.fillRect(box, QColor(255, 255, 255, 230));
        p.setPen(QColor(0x30, 0x30, 0x30));
        p.drawText(box, Qt::AlignCenter | Qt::TextWordWrap, text);
    }
}

void CycleView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    paintPage(p, QRectF(rect()));
}

QImage CycleView::renderImage(double scale) const {
    QImage image((QSizeF(size()) * scale).toSize(), QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter p(&image);
    p.scale(scale, scale);
    paintPage(p, QRectF(rect()));
    return image;
}

void CycleView::mousePressEvent(QMouseEvent* event) {
    const auto a = m_model->analysis();
    if (!a || !a->hasCycles() || event->button() != Qt::LeftButton) return;
    for (int r = 0; r < kRows; ++r)
        for (int c = 0; c < kColumns; ++c) {
            if (!kPage[r][c]) continue;
            const QRectF plot = plotIn(cellRect(r, c, QRectF(rect())), QFontMetricsF(font()), labelsPercent(r, c));
            if (!plot.contains(event->pos())) continue;
            const double pct = std::clamp(100.0 * (event->pos().x() - plot.left()) / plot.width(), 0.0, 100.0);
            // The left cycle the current frame is in, else the first one.
            const double now = static_cast<double>(m_viewState->frame());
            const core::GaitCycle* cycle = a->cycleAt(Side::Left, now);
            if (!cycle) cycle = a->cycleAt(Side::Right, now);
            if (!cycle) cycle = &a->cycles.front();
            m_viewState->setFrame(static_cast<int>(std::lround(cycle->start + pct / 100.0 * (cycle->end - cycle->start))));
            return;
        }
}

}  // namespace kinema::ui
