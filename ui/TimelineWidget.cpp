#include "ui/TimelineWidget.h"

#include <algorithm>
#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>

namespace kinema::ui {

TimelineWidget::TimelineWidget(QWidget* parent) : QWidget(parent) {
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(6, 2, 6, 2);
    auto button = [this, row](QStyle::StandardPixmap icon, const QString& tip, const QString& name) {
        auto* b = new QToolButton(this);
        b->setIcon(style()->standardIcon(icon));
        b->setToolTip(tip);
        b->setObjectName(name);
        b->setAutoRaise(true);
        row->addWidget(b);
        return b;
    };
    auto* back = button(QStyle::SP_MediaSeekBackward, tr("Step back one frame"), QStringLiteral("stepBack"));
    m_play = button(QStyle::SP_MediaPlay, tr("Play / pause (Space)"), QStringLiteral("play"));
    auto* forward = button(QStyle::SP_MediaSeekForward, tr("Step forward one frame"), QStringLiteral("stepForward"));
    connect(back, &QToolButton::clicked, this, &TimelineWidget::stepBackward);
    connect(forward, &QToolButton::clicked, this, &TimelineWidget::stepForward);
    connect(m_play, &QToolButton::clicked, this, &TimelineWidget::togglePlay);

    m_slider = new QSlider(Qt::Horizontal, this);
    m_slider->setObjectName(QStringLiteral("frameSlider"));
    m_slider->setRange(0, 0);
    row->addWidget(m_slider, 1);
    connect(m_slider, &QSlider::valueChanged, this, &TimelineWidget::setFrame);

    m_label = new QLabel(this);
    m_label->setObjectName(QStringLiteral("frameLabel"));
    m_label->setMinimumWidth(190);
    m_label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    row->addWidget(m_label);

    m_loop = new QCheckBox(tr("Loop"), this);
    m_loop->setChecked(true);
    row->addWidget(m_loop);
    m_speed = new QComboBox(this);
    m_speed->setObjectName(QStringLiteral("speed"));
    m_speed->setToolTip(tr("Playback speed"));
    for (double s : {0.1, 0.25, 0.5, 1.0, 1.5, 2.0, 4.0}) m_speed->addItem(QStringLiteral("%1×").arg(s), s);
    m_speed->setCurrentIndex(3);
    row->addWidget(m_speed);
    connect(m_speed, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
        if (isPlaying()) play();  // restart the clock at the new speed
    });

    m_timer.setInterval(15);
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &TimelineWidget::tick);
    updateLabels();
}

void TimelineWidget::setMotion(int frameCount, double frameTimeSeconds) {
    pause();
    m_frameCount = std::max(0, frameCount);
    m_frameTime = frameTimeSeconds > 0.0 ? frameTimeSeconds : 1.0 / 30.0;
    {
        QSignalBlocker block(m_slider);
        m_slider->setRange(0, std::max(0, m_frameCount - 1));
        m_slider->setValue(0);
    }
    m_frame = -1;
    setFrame(0);
}

bool TimelineWidget::loops() const { return m_loop->isChecked(); }

double TimelineWidget::speed() const { return m_speed->currentData().toDouble(); }

void TimelineWidget::setSpeed(double factor) {
    int best = 0;
    for (int i = 0; i < m_speed->count(); ++i)
        if (std::abs(m_speed->itemData(i).toDouble() - factor) < std::abs(m_speed->itemData(best).toDouble() - factor))
            best = i;
    m_speed->setCurrentIndex(best);
}

void TimelineWidget::setLoop(bool loop) { m_loop->setChecked(loop); }

void TimelineWidget::setFrame(int frame) {
    frame = std::clamp(frame, 0, std::max(0, m_frameCount - 1));
    if (frame == m_frame) return;
    m_frame = frame;
    {
        QSignalBlocker block(m_slider);
        m_slider->setValue(frame);
    }
    updateLabels();
    emit frameChanged(frame);
}

void TimelineWidget::play() {
    if (m_frameCount < 2) return;
    if (m_frame >= m_frameCount - 1) setFrame(0);
    m_playStartFrame = m_frame;
    m_clock.start();
    const bool was = m_timer.isActive();
    m_timer.start();
    m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
    if (!was) emit playingChanged(true);
}

void TimelineWidget::pause() {
    if (!m_timer.isActive()) return;
    m_timer.stop();
    m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    emit playingChanged(false);
}

void TimelineWidget::togglePlay() { isPlaying() ? pause() : play(); }

void TimelineWidget::stepForward() {
    pause();
    setFrame(m_frame + 1);
}

void TimelineWidget::stepBackward() {
    pause();
    setFrame(m_frame - 1);
}

void TimelineWidget::tick() {
    const double elapsed = static_cast<double>(m_clock.nsecsElapsed()) * 1e-9;
    const double position = m_playStartFrame + elapsed * speed() / m_frameTime;
    int next = static_cast<int>(std::floor(position));
    if (next >= m_frameCount) {
        if (!loops()) {
            setFrame(m_frameCount - 1);
            pause();
            return;
        }
        next %= m_frameCount;
        m_playStartFrame = next;
        m_clock.start();
    }
    setFrame(next);
}

void TimelineWidget::updateLabels() {
    const double t = std::max(0, m_frame) * m_frameTime;
    const double total = m_frameCount * m_frameTime;
    m_label->setText(tr("frame %1 / %2   %3 s / %4 s")
                         .arg(std::max(0, m_frame) + 1)
                         .arg(m_frameCount)
                         .arg(t, 0, 'f', 3)
                         .arg(total, 0, 'f', 2));
}

}  // namespace kinema::ui
