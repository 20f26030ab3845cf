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
    const int count = m_viewState->frameCount();
    if (!m_viewState->isPlaying() || count < 2) return;
    const double t = m_viewState->document().frameTimeSeconds();
    const double frameTime = t > 0.0 ? t : 1.0 / 30.0;
    const double elapsed = static_cast<double>(m_clock.nsecsElapsed()) * 1e-9;
    int next = static_cast<int>(std::floor(m_startFrame + elapsed * m_speed / frameTime));
    m_ticking = true;
    if (next >= count) {
        if (!m_viewState->loops()) {
            m_viewState->setFrame(count - 1);
            m_ticking = false;
            m_viewState->setPlaying(false);
            return;
        }
        next %= count;
        m_startFrame = next;
        m_clock.start();
    }
    m_viewState->setFrame(next);
    m_ticking = false;
}

}  // namespace kinema::ui
