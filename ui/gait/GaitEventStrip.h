#pragma once
// The gait events under the timeline: a row per foot (left red, right blue) with its stance phases as bars
// from foot strike to foot off, the events as handles, spans left out of the analysis hatched, and the
// current frame. Editing (each one undo step, saved beside the capture by the GaitModel): drag a handle to
// move its event, right-click to add a foot strike or foot off there or delete the event under the mouse,
// Delete removes the selected event. A click elsewhere moves the current frame.

#include <optional>
#include <vector>

#include <QWidget>

#include "core/Gait.h"

namespace kinema::ui {

class GaitModel;
class ViewState;

class GaitEventStrip : public QWidget {
    Q_OBJECT
public:
    GaitEventStrip(GaitModel* model, ViewState* viewState, QWidget* parent = nullptr);

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override { return sizeHint(); }

    /// The x of `frame` and the row's vertical centre of `side` (tests and the drag).
    double xOfFrame(double frame) const;
    double rowCentre(core::Side side) const;
    /// The event whose handle is under `pos` (index into the model's events), or nullopt.
    std::optional<std::size_t> eventAt(const QPointF& pos) const;
    /// The selected event (index), if any.
    std::optional<std::size_t> selectedEvent() const { return m_selected; }

    /// Edits as the mouse makes them (one undo step each).
    void moveGaitEvent(std::size_t index, double frame);
    void addGaitEvent(core::Side side, core::GaitEventKind kind, double frame);
    void deleteGaitEvent(std::size_t index);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    double frameOfX(double x) const;
    QRectF track() const;

    GaitModel* m_model;
    ViewState* m_viewState;
    std::optional<std::size_t> m_selected;
    std::optional<std::size_t> m_dragging;
    double m_dragFrame = 0.0;
};

}  // namespace kinema::ui
