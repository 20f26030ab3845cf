#pragma once
// The timeline's frame bar: a slider of frames that also shows and sets the view state's selected range.
// A click puts the frame where it was clicked (not a page towards it) and a drag moves it; Shift+drag
// selects the range of frames dragged over, Shift+click the range from the current frame to the clicked
// one. Keys: Left / Right one frame, PageUp / PageDown one second back / forward, Home / End the first /
// last frame. The selected range is drawn over the groove.

#include <QColor>
#include <QSlider>

namespace kinema::ui {

class ViewState;

class FrameSlider : public QSlider {
    Q_OBJECT
public:
    /// Shows and sets `viewState` (not owned; must outlive this). The slider's values are 0-based frames.
    explicit FrameSlider(ViewState* viewState, QWidget* parent = nullptr);
    /// The frame under x (widget pixels), clamped to the slider's range.
    int frameAt(int x) const;
    /// The x (widget pixels) of the centre of frame `frame` on the groove.
    int xOf(int frame) const;

protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void paintEvent(QPaintEvent* event) override;

private:
    QRect grooveRect() const;
    int handleLength() const;

    enum class Drag { None, Frame, Range };
    ViewState* m_viewState;
    Drag m_drag = Drag::None;
    int m_anchor = 0;     ///< the frame a range drag started at
    bool m_moved = false; ///< the range drag went over another frame than its anchor
    QColor m_rangeColour; ///< the palette's highlight, before the groove's fill was made neutral
};

}  // namespace kinema::ui
