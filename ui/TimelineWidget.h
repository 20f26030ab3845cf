#pragma once
// The timeline: play/pause, step, loop, speed (0.1x to 4x), a frame slider, frame and time display.
// Playback follows the wall clock (frames are skipped when rendering is slower than the motion).

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace kinema::ui {

class TimelineWidget : public QWidget {
    Q_OBJECT
public:
    explicit TimelineWidget(QWidget* parent = nullptr);

    /// New motion: frameCount frames of frameTimeSeconds; goes to frame 0 and stops.
    void setMotion(int frameCount, double frameTimeSeconds);
    int frame() const { return m_frame; }
    int frameCount() const { return m_frameCount; }
    bool isPlaying() const { return m_timer.isActive(); }
    bool loops() const;
    /// Speed factor, 0.1 to 4.
    double speed() const;
    void setSpeed(double factor);
    void setLoop(bool loop);

public slots:
    /// Goes to `frame` (clamped) and emits frameChanged when it changed.
    void setFrame(int frame);
    void play();
    void pause();
    void togglePlay();
    void stepForward();
    void stepBackward();

signals:
    void frameChanged(int frame);
    void playingChanged(bool playing);

private:
    void tick();
    void updateLabels();

    int m_frame = 0;
    int m_frameCount = 0;
    double m_frameTime = 1.0 / 30.0;
    double m_playStartFrame = 0.0;
    QTimer m_timer;
    QElapsedTimer m_clock;
    QToolButton* m_play = nullptr;
    QSlider* m_slider = nullptr;
    QLabel* m_label = nullptr;
    QCheckBox* m_loop = nullptr;
    QComboBox* m_speed = nullptr;
};

}  // namespace kinema::ui
