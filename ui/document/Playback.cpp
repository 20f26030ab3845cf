#include "ui/document/Playback.h"

#include <cmath>

#include "ui/document/Document.h"
#include "ui/document/ViewState.h"

namespace kinema::ui {

Playback::Playback(ViewState* viewState, QObject* parent) : QObject(parent), m_viewState(viewState) {
    m_timer.setInterval(15);
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &Playback::tick);
    connect(viewState, &ViewState::playbackChanged, this, &Playback::onPlaybackChanged);
    connect(viewState, &ViewState::frameChanged, this, &Playback::onFrameChanged);
    onPlaybackChanged();
}

void Playback::onPlaybackChanged() {
    if (!m_viewState->isPlaying()) {
        m_timer.stop();
        return;
    }
    if (!m_timer.isActive() || m_speed != m_viewState->speed()) restartClock();
    m_timer.start();
}

void Playback::onFrameChanged(int) {
    if (!m_ticking && m_timer.isActive()) restartClock();
}

void Playback::restartClock() {
    m_startFrame = m_viewState->frame();
    m_speed = m_viewState->speed();
    m_clock.start();
}

void Playback::tick() {
    const FrameRange play = m_viewState->playRange();
    if (!m_viewState->isPlaying() || play.count() < 2) return;
    const double t = m_viewState->document().frameTimeSeconds();
    const double frameTime = t > 0.0 ? t : 1.0 / 30.0;
    const double elapsed = static_cast<double>(m_clock.nsecsElapsed()) * 1e-9;
    int next = static_cast<int>(std::floor(m_startFrame + elapsed * m_speed / frameTime));
    m_ticking = true;
    if (next > play.last) {
        if (!m_viewState->loops()) {
            m_viewState->setFrame(play.last);
            m_ticking = false;
            m_viewState->setPlaying(false);
            return;
        }
        // From a frame after the range (set while playing), the range's first; else as far into the
        // range as the time has gone past its end.
        next = next - play.last - 1 < play.count() && m_startFrame <= play.last
                   ? play.first + (next - play.last - 1)
                   : play.first;
        m_startFrame = next;
        m_clock.start();
    }
    m_viewState->setFrame(next);
    m_ticking = false;
}

}  // namespace kinema::ui
