#include "ui/panels/TimelineWidget.h"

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

#include "ui/document/Document.h"
#include "ui/document/ViewState.h"
#include "ui/document/Vocabulary.h"

namespace kinema::ui {

TimelineWidget::TimelineWidget(ViewState* viewState, QWidget* parent) : QWidget(parent), m_viewState(viewState) {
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
    connect(back, &QToolButton::clicked, viewState, [viewState] { viewState->stepFrames(-1); });
    connect(forward, &QToolButton::clicked, viewState, [viewState] { viewState->stepFrames(1); });
    connect(m_play, &QToolButton::clicked, viewState, &ViewState::togglePlaying);

    m_slider = new QSlider(Qt::Horizontal, this);
    m_slider->setObjectName(QStringLiteral("frameSlider"));
    m_slider->setRange(0, 0);
    row->addWidget(m_slider, 1);
    connect(m_slider, &QSlider::valueChanged, viewState, &ViewState::setFrame);

    m_label = new QLabel(this);
    m_label->setObjectName(QStringLiteral("frameLabel"));
    m_label->setMinimumWidth(190);
    m_label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    row->addWidget(m_label);

    m_loop = new QCheckBox(tr("Loop"), this);
    m_loop->setObjectName(QStringLiteral("loop"));
    row->addWidget(m_loop);
    connect(m_loop, &QCheckBox::toggled, viewState, &ViewState::setLoop);
    m_speed = new QComboBox(this);
    m_speed->setObjectName(QStringLiteral("speed"));
    m_speed->setToolTip(tr("Playback speed"));
    for (double s : {0.1, 0.25, 0.5, 1.0, 1.5, 2.0, 4.0}) m_speed->addItem(QStringLiteral("%1×").arg(QLocale().toString(s)), s);
    row->addWidget(m_speed);
    connect(m_speed, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this](int i) { m_viewState->setSpeed(m_speed->itemData(i).toDouble()); });

    connect(&viewState->document(), &Document::contentReset, this, &TimelineWidget::onContentReset);
    connect(viewState, &ViewState::frameChanged, this, &TimelineWidget::showFrame);
    connect(viewState, &ViewState::playbackChanged, this, &TimelineWidget::showPlayback);
    onContentReset();
    showPlayback();
}

void TimelineWidget::onContentReset() {
    {
        const QSignalBlocker block(m_slider);
        m_slider->setRange(0, std::max(0, m_viewState->frameCount() - 1));
    }
    showFrame();
}

void TimelineWidget::showFrame() {
    {
        const QSignalBlocker block(m_slider);
        m_slider->setValue(m_viewState->frame());
    }
    m_label->setText(frameText());
}

QString TimelineWidget::frameText() const {
    const Document& doc = m_viewState->document();
    const double frameTime = doc.frameTimeSeconds();
    return tr("frame %1 / %2   %3 s / %4 s")
        .arg(m_viewState->frame() + 1)
        .arg(doc.frameCount())
        .arg(localNumber(m_viewState->frame() * frameTime, 3), localNumber(doc.frameCount() * frameTime, 2));
}

void TimelineWidget::showPlayback() {
    m_play->setIcon(style()->standardIcon(m_viewState->isPlaying() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    {
        const QSignalBlocker block(m_loop);
        m_loop->setChecked(m_viewState->loops());
    }
    int best = 0;
    for (int i = 0; i < m_speed->count(); ++i)
        if (std::abs(m_speed->itemData(i).toDouble() - m_viewState->speed()) <
            std::abs(m_speed->itemData(best).toDouble() - m_viewState->speed()))
            best = i;
    const QSignalBlocker block(m_speed);
    m_speed->setCurrentIndex(best);
}

}  // namespace kinema::ui
