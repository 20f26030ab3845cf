#pragma once
// Playback on the wall clock, driven by the view state: while ViewState::isPlaying(), a 15 ms timer sets
// the frame that the elapsed time x speed has reached (frames are skipped rather than slowed when drawing
// is slower than the motion). It plays the selected range when there is one (ViewState::playRange()): at
// its end it starts again at its first frame or stops (ViewState::loops()). A frame
// set by anyone else while playing (the slider, a table click) goes on from there; a speed change goes
// on from the current frame. It lives beside the view state, not in the timeline widget, so that any view
// (the chart, the live suit) may start and stop playback and no widget is needed to play.

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace kinema::ui {

class ViewState;

class Playback : public QObject {
    Q_OBJECT
public:
    /// Plays `viewState` (not owned; must outlive this).
    explicit Playback(ViewState* viewState, QObject* parent = nullptr);
    /// True while the timer runs.
    bool isRunning() const { return m_timer.isActive(); }

private:
    void onPlaybackChanged();
    void onFrameChanged(int frame);
    void restartClock();
    void tick();

    ViewState* m_viewState;
    QTimer m_timer;
    QElapsedTimer m_clock;
    double m_startFrame = 0.0;
    double m_speed = 1.0;
    bool m_ticking = false;  ///< the frame being set is the timer's own
};

}  // namespace kinema::ui
