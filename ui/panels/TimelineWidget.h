#pragma once
// The timeline, a view of the view state: go to start / step back / play-pause / step forward / go to end,
// the frame bar (FrameSlider: click to jump, drag, Shift+drag to select a range), a frame field (1-based,
// as every text a person reads) and a time field (seconds) to type in, the selected range with In / Out /
// Clear buttons, loop and speed (0.1x to 4x). Its controls set the view state; it shows what the view
// state says. The clock that plays is Playback's (ui/document/Playback.h), not this widget's. Without a
// motion every control is disabled and the fields are empty.

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;
class QSpinBox;
class QToolButton;

namespace kinema::ui {

class FrameSlider;
class ViewState;

class TimelineWidget : public QWidget {
    Q_OBJECT
public:
    /// Shows and sets `viewState` (not owned; must outlive this); the frame count and frame time come
    /// from its document.
    explicit TimelineWidget(ViewState* viewState, QWidget* parent = nullptr);

    QSlider& slider();
    FrameSlider& frameSlider() { return *m_slider; }
    QToolButton& playButton() { return *m_play; }
    QCheckBox& loopBox() { return *m_loop; }
    QComboBox& speedChooser() { return *m_speed; }
    /// The frame field: 1-based frame numbers; typing one (Enter) goes there.
    QSpinBox& frameField() { return *m_frameField; }
    /// The time field: seconds from the first frame (frame 1 is at 0 s); typing one goes to the nearest frame.
    QDoubleSpinBox& timeField() { return *m_timeField; }
    /// "frame 12 / 300   0.367 s / 10.00 s" (1-based frame numbers); "no motion open" without one.
    QString frameText() const;
    /// "range 41–90 (0.817 s)" (1-based, inclusive) or "no range".
    QString rangeText() const;

private:
    void onContentReset();
    void showFrame();
    void showPlayback();
    void showRange();

    ViewState* m_viewState;
    QToolButton* m_play = nullptr;
    FrameSlider* m_slider = nullptr;
    QSpinBox* m_frameField = nullptr;
    QLabel* m_frameCount = nullptr;
    QDoubleSpinBox* m_timeField = nullptr;
    QLabel* m_duration = nullptr;
    QLabel* m_range = nullptr;
    QToolButton* m_clearRange = nullptr;
    QCheckBox* m_loop = nullptr;
    QComboBox* m_speed = nullptr;
    QList<QWidget*> m_needMotion;  ///< disabled without a motion
};

}  // namespace kinema::ui
