#pragma once
// The timeline, a view of the view state: play/pause, step, loop, speed (0.1x to 4x), a frame slider,
// frame and time display. Its controls set the view state; it shows what the view state says. The clock
// that plays is Playback's (ui/document/Playback.h), not this widget's.

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace kinema::ui {

class ViewState;

class TimelineWidget : public QWidget {
    Q_OBJECT
public:
    /// Shows and sets `viewState` (not owned; must outlive this); the frame count and frame time come
    /// from its document.
    explicit TimelineWidget(ViewState* viewState, QWidget* parent = nullptr);

    QSlider& slider() { return *m_slider; }
    QToolButton& playButton() { return *m_play; }
    QCheckBox& loopBox() { return *m_loop; }
    QComboBox& speedChooser() { return *m_speed; }
    /// "frame 12 / 300   0.367 s / 10.00 s"
    QString frameText() const;

private:
    void onContentReset();
    void showFrame();
    void showPlayback();

    ViewState* m_viewState;
    QToolButton* m_play = nullptr;
    QSlider* m_slider = nullptr;
    QLabel* m_label = nullptr;
    QCheckBox* m_loop = nullptr;
    QComboBox* m_speed = nullptr;
};

}  // namespace kinema::ui
