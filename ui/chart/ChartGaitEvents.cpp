// The gait events in the chart (ChartView.h): a thin line per event through every lane (left red, right
// blue; foot strike solid, foot off dotted) with a handle at the top of the first lane, which drags the
// event; right-click adds a foot strike or foot off at the frame under the mouse or deletes the event whose
// handle is there. The edits go through the GaitModel (one undo step each, saved beside the capture).

#include <cmath>

#include <QContextMenuEvent>
#include <QMenu>
#include <QPainter>
#include <QPainterPath>

#include "ui/chart/ChartSupport.h"
#include "ui/document/Document.h"
#include "ui/document/GaitModel.h"
#include "ui/document/ViewState.h"

namespace kinema::ui {

namespace {
constexpr double kHandlePixels = 6.0;
}

void ChartView::setGaitModel(GaitModel* model) {
    m_gait = model;
    connect(model, &GaitModel::eventsChanged, this, [this] { update(); });
    // A capture's cycles come with the gait analysis: the % axis shows the new ones.
    connect(model, &GaitModel::analysisChanged, this, [this] {
        if (m_cyclePercent) cycleWindow() ? showCycleWindow() : leaveCycleAxis();
        update();
    });
}

QPointF ChartView::gaitEventHandle(std::size_t index) const {
    if (!m_gait || index >= m_gait->events().size() || lanes().empty()) return {};
    const core::GaitEvent& e = m_gait->events()[index];
    const double frame = m_drag == Drag::MoveEvent && index == m_draggedEvent ? m_draggedEventFrame : e.frame;
    const QRectF plot = plotRect(0);
    return {toPixel(0, frame * frameTime(), 0.0).x(), plot.top() + (e.side == core::Side::Left ? 5.0 : 13.0)};
}

std::optional<std::size_t> ChartView::gaitEventAt(const QPointF& pos) const {
    if (!m_gait || lanes().empty()) return std::nullopt;
    std::optional<std::size_t> best;
    double bestDistance = kHandlePixels;
    for (std::size_t i = 0; i < m_gait->events().size(); ++i) {
        const QPointF h = gaitEventHandle(i);
        if (std::abs(pos.y() - h.y()) > kHandlePixels) continue;
        const double d = std::abs(pos.x() - h.x());
        if (d <= bestDistance) bestDistance = d, best = i;
    }
    return best;
}

void ChartView::paintGaitEvents(QPainter& p) const {
    if (!m_gait || m_gait->events().empty()) return;
    const std::vector<Lane> ls = lanes();
    if (ls.empty()) return;
    const double t0 = m_viewStart, t1 = m_viewEnd;
    p.save();
    for (std::size_t i = 0; i < m_gait->events().size(); ++i) {
        const core::GaitEvent& e = m_gait->events()[i];
        const double frame = m_drag == Drag::MoveEvent && i == m_draggedEvent ? m_draggedEventFrame : e.frame;
        const double t = frame * frameTime();
        if (t < t0 || t > t1) continue;
        QColor c = sideColour(e.side);
        c.setAlpha(110);
        p.setPen(QPen(c, 1.0, e.kind == core::GaitEventKind::FootStrike ? Qt::SolidLine : Qt::DotLine));
        for (std::size_t l = 0; l < ls.size(); ++l) {
            const QRectF plot = plotRect(static_cast<int>(l));
            const double x = toPixel(static_cast<int>(l), t, 0.0).x();
            p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
        }
        const QPointF h = gaitEventHandle(i);
        const double s = 4.5 * scale();
        QPainterPath mark;  // foot strike points down (the foot comes down), foot off up
        const double dir = e.kind == core::GaitEventKind::FootStrike ? 1.0 : -1.0;
        mark.moveTo(h.x() - s, h.y() - dir * s);
        mark.lineTo(h.x() + s, h.y() - dir * s);
        mark.lineTo(h.x(), h.y() + dir * s);
        mark.closeSubpath();
        p.setPen(QPen(sideColour(e.side).darker(150), 1.0));
        p.setBrush(e.manual ? QColor(Qt::white) : sideColour(e.side));
        p.drawPath(mark);
    }
    p.restore();
}

void ChartView::contextMenuEvent(QContextMenuEvent* event) {
    if (!m_gait || !m_document->hasContent() || m_edit) {
        QWidget::contextMenuEvent(event);
        return;
    }
    const double frame = std::round(std::max(0.0, secondsAt(event->pos().x()) / frameTime()));
    QMenu menu(this);
    m_gait->addEditActions(menu, frame, std::nullopt, gaitEventAt(event->pos()));
    menu.exec(event->globalPos());
}

}  // namespace kinema::ui
