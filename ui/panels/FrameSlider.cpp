#include "ui/panels/FrameSlider.h"

#include <algorithm>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QStyle>
#include <QStyleOptionSlider>

#include "ui/document/ViewState.h"

namespace kinema::ui {

namespace {
constexpr int kRangeAlpha = 90;  ///< the range band over the groove: see-through, the groove stays visible
}  // namespace

FrameSlider::FrameSlider(ViewState* viewState, QWidget* parent)
    : QSlider(Qt::Horizontal, parent), m_viewState(viewState) {
    setFocusPolicy(Qt::StrongFocus);
    // The range in the highlight colour; the groove's own fill up to the handle (Fusion's) in a neutral
    // one, so that the two never look alike.
    QPalette p = palette();
    m_rangeColour = p.color(QPalette::Highlight);
    p.setColor(QPalette::Highlight, p.color(QPalette::Mid));
    setPalette(p);
    connect(viewState, &ViewState::rangeChanged, this, qOverload<>(&QWidget::update));
}

QRect FrameSlider::grooveRect() const {
    QStyleOptionSlider opt;
    initStyleOption(&opt);
    return style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderGroove, this);
}

int FrameSlider::handleLength() const {
    QStyleOptionSlider opt;
    initStyleOption(&opt);
    return style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, this).width();
}

int FrameSlider::frameAt(int x) const {
    const QRect groove = grooveRect();
    const int handle = handleLength();
    const int span = std::max(1, groove.width() - handle);
    QStyleOptionSlider opt;
    initStyleOption(&opt);
    return QStyle::sliderValueFromPosition(minimum(), maximum(), x - groove.x() - handle / 2, span, opt.upsideDown);
}

int FrameSlider::xOf(int frame) const {
    const QRect groove = grooveRect();
    const int handle = handleLength();
    QStyleOptionSlider opt;
    initStyleOption(&opt);
    return groove.x() + handle / 2 +
           QStyle::sliderPositionFromValue(minimum(), maximum(), frame, std::max(1, groove.width() - handle), opt.upsideDown);
}

void FrameSlider::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || maximum() <= minimum()) return QSlider::mousePressEvent(event);
    event->accept();
    setFocus(Qt::MouseFocusReason);
    const int frame = frameAt(event->pos().x());
    if (event->modifiers() & Qt::ShiftModifier) {
        m_drag = Drag::Range;
        m_anchor = frame;
        m_moved = false;
        return;
    }
    m_drag = Drag::Frame;
    setSliderDown(true);
    setValue(frame);
}

void FrameSlider::mouseMoveEvent(QMouseEvent* event) {
    if (m_drag == Drag::None) return QSlider::mouseMoveEvent(event);
    event->accept();
    const int frame = frameAt(event->pos().x());
    if (m_drag == Drag::Frame) {
        setValue(frame);
        return;
    }
    if (frame == m_anchor && !m_moved) return;
    m_moved = true;
    m_viewState->setRange({std::min(m_anchor, frame), std::max(m_anchor, frame)});
    setValue(frame);  // the pose at the end being dragged
}

void FrameSlider::mouseReleaseEvent(QMouseEvent* event) {
    if (m_drag == Drag::None) return QSlider::mouseReleaseEvent(event);
    event->accept();
    if (m_drag == Drag::Range && !m_moved) {
        const int from = m_viewState->frame();
        if (from != m_anchor) m_viewState->setRange({std::min(from, m_anchor), std::max(from, m_anchor)});
    }
    if (m_drag == Drag::Frame) setSliderDown(false);
    m_drag = Drag::None;
}

void FrameSlider::keyPressEvent(QKeyEvent* event) {
    switch (event->key()) {
    case Qt::Key_Home: m_viewState->goToStart(); break;
    case Qt::Key_End: m_viewState->goToEnd(); break;
    case Qt::Key_PageUp: m_viewState->stepSeconds(-1.0); break;
    case Qt::Key_PageDown: m_viewState->stepSeconds(1.0); break;
    case Qt::Key_Left: m_viewState->stepFrames(-1); break;
    case Qt::Key_Right: m_viewState->stepFrames(1); break;
    default: return QSlider::keyPressEvent(event);
    }
    event->accept();
}

void FrameSlider::paintEvent(QPaintEvent* event) {
    QSlider::paintEvent(event);
    const FrameRange range = m_viewState->range();
    if (range.isEmpty() || maximum() <= minimum()) return;
    QPainter p(this);
    const QRect groove = grooveRect();
    const int x0 = xOf(range.first), x1 = xOf(range.last);
    const int h = std::max(groove.height() + 4, height() - 4);
    const QRect band(x0, groove.center().y() - h / 2, std::max(2, x1 - x0), h);
    QColor fill = m_rangeColour;
    fill.setAlpha(kRangeAlpha);
    p.fillRect(band, fill);
    p.setPen(QPen(m_rangeColour, 2));
    p.drawLine(band.topLeft(), band.bottomLeft());
    p.drawLine(band.topRight(), band.bottomRight());
}

}  // namespace kinema::ui
