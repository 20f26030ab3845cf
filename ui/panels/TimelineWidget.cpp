#include "ui/panels/TimelineWidget.h"

#include <algorithm>
#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QVBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStyle>
#include <QToolButton>

#include "ui/document/Document.h"
#include "ui/document/ViewState.h"
#include "ui/document/Vocabulary.h"
#include "ui/panels/FrameSlider.h"

namespace kinema::ui {

namespace {
constexpr int kTimeDecimals = 3;  ///< the time field: milliseconds, finer than any capture's frame time
}  // namespace

TimelineWidget::TimelineWidget(ViewState* viewState, QWidget* parent) : QWidget(parent), m_viewState(viewState) {
    // Two rows: the buttons and the bar over the whole width, then the fields, the range, loop and speed.
    auto* rows = new QVBoxLayout(this);
    rows->setContentsMargins(6, 2, 6, 2);
    rows->setSpacing(0);
    auto* top = new QHBoxLayout;
    auto* bottom = new QHBoxLayout;
    top->setSpacing(4);
    bottom->setSpacing(4);
    rows->addLayout(top);
    rows->addLayout(bottom);
    QHBoxLayout* row = top;
    auto button = [this, &row](QStyle::StandardPixmap icon, const QString& tip, const QString& name) {
        auto* b = new QToolButton(this);
        b->setIcon(style()->standardIcon(icon));
        b->setToolTip(tip);
        b->setObjectName(name);
        b->setAutoRaise(true);
        row->addWidget(b);
        m_needMotion.push_back(b);
        return b;
    };
    auto* start = button(QStyle::SP_MediaSkipBackward, tr("Go to the first frame (Home)"), QStringLiteral("goToStart"));
    auto* back = button(QStyle::SP_MediaSeekBackward, tr("Step back one frame (,)"), QStringLiteral("stepBack"));
    m_play = button(QStyle::SP_MediaPlay, tr("Play / pause (Space)"), QStringLiteral("play"));
    auto* forward = button(QStyle::SP_MediaSeekForward, tr("Step forward one frame (.)"), QStringLiteral("stepForward"));
    auto* end = button(QStyle::SP_MediaSkipForward, tr("Go to the last frame (End)"), QStringLiteral("goToEnd"));
    connect(start, &QToolButton::clicked, viewState, &ViewState::goToStart);
    connect(back, &QToolButton::clicked, viewState, [viewState] { viewState->stepFrames(-1); });
    connect(forward, &QToolButton::clicked, viewState, [viewState] { viewState->stepFrames(1); });
    connect(end, &QToolButton::clicked, viewState, &ViewState::goToEnd);
    connect(m_play, &QToolButton::clicked, viewState, &ViewState::togglePlaying);

    m_slider = new FrameSlider(viewState, this);
    m_slider->setObjectName(QStringLiteral("frameSlider"));
    m_slider->setRange(0, 0);
    m_slider->setToolTip(tr("Click to go to a frame, drag to scrub; Shift+drag selects a range of frames.\n"
                            "Home / End: first / last frame; PageUp / PageDown: one second back / forward."));
    row->addWidget(m_slider, 1);
    m_needMotion.push_back(m_slider);
    connect(m_slider, &QSlider::valueChanged, viewState, &ViewState::setFrame);
    row = bottom;

    m_frameField = new QSpinBox(this);
    m_frameField->setObjectName(QStringLiteral("frameField"));
    m_frameField->setToolTip(tr("Frame number (the first frame is 1): type one and press Enter"));
    m_frameField->setKeyboardTracking(false);
    m_frameField->setPrefix(tr("frame "));
    row->addWidget(m_frameField);
    m_frameCount = new QLabel(this);
    m_frameCount->setObjectName(QStringLiteral("frameCount"));
    row->addWidget(m_frameCount);
    connect(m_frameField, qOverload<int>(&QSpinBox::valueChanged), viewState, [viewState](int shown) {
        viewState->setFrame(shown - 1);
    });
    m_timeField = new QDoubleSpinBox(this);
    m_timeField->setObjectName(QStringLiteral("timeField"));
    m_timeField->setToolTip(tr("Time in seconds (the first frame is at 0 s): type one and press Enter"));
    m_timeField->setKeyboardTracking(false);
    m_timeField->setDecimals(kTimeDecimals);
    m_timeField->setSuffix(tr(" s"));
    row->addWidget(m_timeField);
    m_duration = new QLabel(this);
    m_duration->setObjectName(QStringLiteral("duration"));
    row->addWidget(m_duration);
    connect(m_timeField, qOverload<double>(&QDoubleSpinBox::valueChanged), viewState, [viewState](double seconds) {
        const double t = viewState->document().frameTimeSeconds();
        if (t > 0.0) viewState->setFrame(static_cast<int>(std::lround(seconds / t)));
    });
    m_needMotion << m_frameField << m_timeField;

    auto* in = button(QStyle::SP_ArrowRight, tr("The selected range starts at this frame"), QStringLiteral("rangeIn"));
    in->setText(tr("In"));
    in->setToolButtonStyle(Qt::ToolButtonTextOnly);
    in->setAutoRaise(false);
    auto* out = button(QStyle::SP_ArrowLeft, tr("The selected range ends at this frame"), QStringLiteral("rangeOut"));
    out->setText(tr("Out"));
    out->setToolButtonStyle(Qt::ToolButtonTextOnly);
    out->setAutoRaise(false);
    connect(in, &QToolButton::clicked, viewState, [viewState] {
        const FrameRange r = viewState->range();
        const int f = viewState->frame();
        viewState->setRange({f, r.isEmpty() ? viewState->frameCount() - 1 : std::max(f, r.last)});
    });
    connect(out, &QToolButton::clicked, viewState, [viewState] {
        const FrameRange r = viewState->range();
        const int f = viewState->frame();
        viewState->setRange({r.isEmpty() ? 0 : std::min(f, r.first), f});
    });
    m_range = new QLabel(this);
    m_range->setObjectName(QStringLiteral("rangeLabel"));
    m_range->setToolTip(tr("The selected range: playback loops in it. Shift+drag on the bar, or In / Out."));
    row->addWidget(m_range);
    m_clearRange = button(QStyle::SP_DialogCloseButton, tr("Clear the selected range"), QStringLiteral("clearRange"));
    connect(m_clearRange, &QToolButton::clicked, viewState, &ViewState::clearRange);

    row->addStretch(1);
    m_loop = new QCheckBox(tr("Loop"), this);
    m_loop->setObjectName(QStringLiteral("loop"));
    m_loop->setToolTip(tr("Start again at the first frame (of the range) after the last"));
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
    connect(viewState, &ViewState::rangeChanged, this, &TimelineWidget::showRange);
    onContentReset();
    showPlayback();
}

QSlider& TimelineWidget::slider() { return *m_slider; }

void TimelineWidget::onContentReset() {
    const Document& doc = m_viewState->document();
    const int frames = doc.frameCount();
    const bool has = frames > 0;
    for (QWidget* w : m_needMotion) w->setEnabled(has);
    {
        const QSignalBlocker block(m_slider);
        m_slider->setRange(0, std::max(0, frames - 1));
        m_slider->setPageStep(m_viewState->framesPerSecond());
    }
    {
        const QSignalBlocker block(m_frameField);
        m_frameField->setRange(has ? 1 : 0, std::max(0, frames));
        m_frameField->setSpecialValueText(has ? QString() : tr("no motion"));
    }
    {
        const QSignalBlocker block(m_timeField);
        m_timeField->setRange(0.0, has ? (frames - 1) * doc.frameTimeSeconds() : 0.0);
        m_timeField->setSingleStep(doc.frameTimeSeconds());
        m_timeField->setSpecialValueText(has ? QString() : QStringLiteral("–"));
    }
    m_frameCount->setText(has ? QStringLiteral("/ %1").arg(frames) : QString());
    m_duration->setText(has ? tr("/ %1 s").arg(localNumber(doc.frameCount() * doc.frameTimeSeconds(), 2)) : QString());
    showFrame();
    showRange();
}

void TimelineWidget::showFrame() {
    const bool has = m_viewState->frameCount() > 0;
    {
        const QSignalBlocker block(m_slider);
        m_slider->setValue(m_viewState->frame());
    }
    {
        const QSignalBlocker block(m_frameField);
        m_frameField->setValue(has ? m_viewState->frame() + 1 : 0);
    }
    {
        const QSignalBlocker block(m_timeField);
        m_timeField->setValue(m_viewState->frame() * m_viewState->document().frameTimeSeconds());
    }
    m_slider->setAccessibleDescription(frameText());
}

QString TimelineWidget::frameText() const {
    const Document& doc = m_viewState->document();
    if (doc.frameCount() == 0) return tr("no motion open");
    const double frameTime = doc.frameTimeSeconds();
    return tr("frame %1 / %2   %3 s / %4 s")
        .arg(m_viewState->frame() + 1)
        .arg(doc.frameCount())
        .arg(localNumber(m_viewState->frame() * frameTime, 3), localNumber(doc.frameCount() * frameTime, 2));
}

QString TimelineWidget::rangeText() const {
    const FrameRange r = m_viewState->range();
    if (r.isEmpty()) return tr("no range");
    return tr("range %1–%2 (%3 s)")
        .arg(r.first + 1)
        .arg(r.last + 1)
        .arg(localNumber(r.count() * m_viewState->document().frameTimeSeconds(), 2));
}

void TimelineWidget::showRange() {
    m_range->setText(rangeText());
    m_range->setEnabled(!m_viewState->range().isEmpty());
    m_clearRange->setEnabled(!m_viewState->range().isEmpty());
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
