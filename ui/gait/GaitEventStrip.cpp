#include "ui/gait/GaitEventStrip.h"

#include <algorithm>
#include <cmath>

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include "core/GaitAnalysis.h"
#include "ui/document/Document.h"
#include "ui/document/GaitModel.h"
#include "ui/document/ViewState.h"
#include "ui/document/ViewStyle.h"
#include "ui/document/Vocabulary.h"

namespace kinema::ui {

namespace {

using core::GaitEvent;
using core::GaitEventKind;
using core::Side;

}  // namespace

GaitEventStrip::GaitEventStrip(GaitModel* model, ViewState* viewState, QWidget* parent)
    : QWidget(parent), m_model(model), m_viewState(viewState) {
    setObjectName(QStringLiteral("gaitEventStrip"));
    setFocusPolicy(Qt::ClickFocus);
    setMouseTracking(true);
    setToolTip(tr("Gait events: bars are each foot's stance (foot strike to foot off), left red, right blue. "
                  "Drag a handle to move its event; right-click to add or delete one; Delete removes the "
                  "selected event. Each edit is one undo step and is saved beside the capture."));
    auto repaint = [this] { update(); };
    connect(model, &GaitModel::eventsChanged, this, [this] {
        m_selected.reset();
        update();
    });
    connect(model, &GaitModel::analysisChanged, this, repaint);
    connect(viewState, &ViewState::frameChanged, this, repaint);
}

QSize GaitEventStrip::sizeHint() const { return {400, static_cast<int>(fontMetrics().height() * 2.6)}; }

QRectF GaitEventStrip::track() const {
    const QString space(QLatin1Char(' '));
    const double label = std::max(fontMetrics().horizontalAdvance(tr("L", "left side, one letter") + space),
                                  fontMetrics().horizontalAdvance(tr("R", "right side, one letter") + space)) + 8.0;
    return QRectF(rect()).adjusted(label, 1.0, -8.0, -1.0);
}

double GaitEventStrip::xOfFrame(double frame) const {
    const QRectF t = track();
    const double last = std::max(1, m_viewState->frameCount() - 1);
    return t.left() + t.width() * frame / last;
}

double GaitEventStrip::frameOfX(double x) const {
    const QRectF t = track();
    const double last = std::max(1, m_viewState->frameCount() - 1);
    return std::clamp((x - t.left()) / t.width() * last, 0.0, last);
}

double GaitEventStrip::rowCentre(Side side) const {
    const QRectF t = track();
    return t.top() + t.height() * (side == Side::Left ? 0.25 : 0.75);
}

std::optional<std::size_t> GaitEventStrip::eventAt(const QPointF& pos) const {
    const auto& events = m_model->events();
    const double rowHalf = track().height() / 4.0;
    std::optional<std::size_t> best;
    double bestDistance = 6.0;
    for (std::size_t i = 0; i < events.size(); ++i) {
        if (std::abs(pos.y() - rowCentre(events[i].side)) > rowHalf) continue;
        const double d = std::abs(pos.x() - xOfFrame(events[i].frame));
        if (d <= bestDistance) bestDistance = d, best = i;
    }
    return best;
}

void GaitEventStrip::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), palette().color(QPalette::Base));
    const QRectF t = track();
    const double rowHeight = t.height() / 2.0;
    p.setPen(palette().color(QPalette::WindowText));
    for (Side side : core::kBothSides)
        p.drawText(QRectF(2.0, rowCentre(side) - rowHeight / 2, t.left() - 4.0, rowHeight), Qt::AlignRight | Qt::AlignVCenter,
                   side == Side::Left ? tr("L", "left side, one letter") : tr("R", "right side, one letter"));
    if (const auto a = m_model->analysis())
        for (const core::GaitSpan& s : a->detection.excluded) {
            const QRectF span(xOfFrame(static_cast<double>(s.first)), t.top(),
                              xOfFrame(static_cast<double>(s.last)) - xOfFrame(static_cast<double>(s.first)), t.height());
            p.fillRect(span, QBrush(QColor(0x90, 0x90, 0x90, 120), Qt::BDiagPattern));
        }
    // Stance bars: from each foot strike to the next foot off of that foot.
    std::vector<GaitEvent> events = m_model->events();
    if (m_dragging && *m_dragging < events.size()) events[*m_dragging].frame = m_dragFrame;
    for (Side side : core::kBothSides) {
        const double cy = rowCentre(side);
        double strike = -1.0;  // the open stance's foot strike, -1 when none
        for (const GaitEvent& e : events) {
            if (e.side != side) continue;
            if (e.kind == GaitEventKind::FootStrike) {
                strike = e.frame;
            } else if (strike >= 0.0) {
                QColor c = sideColour(side);
                c.setAlpha(side == Side::Left ? 150 : 110);
                p.fillRect(QRectF(xOfFrame(strike), cy - rowHeight * 0.3, xOfFrame(e.frame) - xOfFrame(strike), rowHeight * 0.6),
                           QBrush(c, side == Side::Left ? Qt::SolidPattern : Qt::Dense3Pattern));
                strike = -1.0;
            }
        }
    }
    p.setRenderHint(QPainter::Antialiasing);
    for (std::size_t i = 0; i < events.size(); ++i) {
        const GaitEvent& e = events[i];
        const double x = xOfFrame(e.frame), cy = rowCentre(e.side), h = rowHeight * 0.42;
        QPainterPath mark;
        if (e.kind == GaitEventKind::FootStrike) {  // a downward triangle: the foot comes down
            mark.moveTo(x - h * 0.6, cy - h);
            mark.lineTo(x + h * 0.6, cy - h);
            mark.lineTo(x, cy + h);
        } else {  // upward: the foot leaves the floor
            mark.moveTo(x - h * 0.6, cy + h);
            mark.lineTo(x + h * 0.6, cy + h);
            mark.lineTo(x, cy - h);
        }
        mark.closeSubpath();
        const bool selected = m_selected == i;
        p.setPen(QPen(selected ? Qt::black : sideColour(e.side).darker(150), selected ? 2.0 : 1.0));
        p.setBrush(e.manual ? QColor(Qt::white) : sideColour(e.side));
        p.drawPath(mark);
    }
    const double now = xOfFrame(static_cast<double>(m_viewState->frame()));
    p.setPen(QPen(palette().color(QPalette::Highlight), 1.5));
    p.drawLine(QPointF(now, t.top()), QPointF(now, t.bottom()));
}

void GaitEventStrip::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    m_selected = eventAt(event->localPos());
    if (m_selected) {
        m_dragging = m_selected;
        m_dragFrame = m_model->events()[*m_selected].frame;
    } else {
        m_viewState->setFrame(static_cast<int>(std::lround(frameOfX(event->localPos().x()))));
    }
    update();
}

void GaitEventStrip::mouseMoveEvent(QMouseEvent* event) {
    if (m_dragging) {
        m_dragFrame = std::round(frameOfX(event->localPos().x()));
        m_viewState->setFrame(static_cast<int>(m_dragFrame));
        update();
        return;
    }
    setCursor(eventAt(event->localPos()) ? Qt::SizeHorCursor : Qt::ArrowCursor);
}

void GaitEventStrip::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !m_dragging) return;
    const std::size_t index = *m_dragging;
    m_dragging.reset();
    if (index < m_model->events().size() && m_model->events()[index].frame != m_dragFrame)
        moveGaitEvent(index, m_dragFrame);
    update();
}

void GaitEventStrip::keyPressEvent(QKeyEvent* event) {
    if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && m_selected) {
        deleteGaitEvent(*m_selected);
        return;
    }
    QWidget::keyPressEvent(event);
}

void GaitEventStrip::contextMenuEvent(QContextMenuEvent* event) {
    const QPointF pos = event->pos();
    const Side side = pos.y() < (rowCentre(Side::Left) + rowCentre(Side::Right)) / 2 ? Side::Left : Side::Right;
    const double frame = std::round(frameOfX(pos.x()));
    QMenu menu(this);
    m_model->addEditActions(menu, frame, side, eventAt(pos));
    menu.exec(event->globalPos());
}

void GaitEventStrip::moveGaitEvent(std::size_t index, double frame) { m_model->moveEvent(index, frame); }

void GaitEventStrip::addGaitEvent(Side side, GaitEventKind kind, double frame) { m_model->addEvent(side, kind, frame); }

void GaitEventStrip::deleteGaitEvent(std::size_t index) {
    m_selected.reset();
    m_model->deleteEvent(index);
}

}  // namespace kinema::ui
