#pragma once
// The gait cycle view: the clinical 4x3 page (pelvis, hip, knee, ankle and foot x sagittal, frontal,
// transverse), every variable over 0-100 % of the gait cycle: each cycle thin, the side's mean thick (left
// red solid, right blue dashed), the normative band grey (mean +- 1 SD), toe off as a vertical line per
// side, a second session's means dotted when one is compared, and two cursor lines, one per side, at the
// percent of the cycle the current frame falls in (the source paper's left and right cursors). A click
// moves the current frame to that percent of the cycle it is in.

#include <memory>
#include <optional>

#include <QImage>
#include <QWidget>

#include "core/Gait.h"

namespace kinema::ui {

class GaitModel;
class ViewState;

class CycleView : public QWidget {
    Q_OBJECT
public:
    CycleView(GaitModel* model, ViewState* viewState, QWidget* parent = nullptr);

    QSize sizeHint() const override { return {900, 640}; }
    QSize minimumSizeHint() const override { return {360, 300}; }

    /// The variable shown in row `row` (0..3), column `column` (0..2); nullopt for the empty cell.
    static std::optional<core::GaitVariable> variableAt(int row, int column);
    /// The cell's plot rectangle (widget coordinates) of a variable; empty when not shown.
    QRectF plotRect(core::GaitVariable variable) const;
    /// The y of `valueDeg` and the x of `percent` in that cell (for tests and picking).
    QPointF pointAt(core::GaitVariable variable, double percent, double valueDeg) const;
    /// The percent of the cycle the current frame falls in for `side` (the cursor), or nullopt.
    std::optional<double> cursorPercent(core::Side side) const;
    /// The whole page as an image at `scale` x the widget's size (Copy as image, the report).
    QImage renderImage(double scale = 1.0) const;

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;

private:
    struct Range {
        double lo = -10.0, hi = 10.0;
    };
    Range valueRange(core::GaitVariable variable) const;
    void paintPage(QPainter& p, const QRectF& area) const;
    void paintCell(QPainter& p, core::GaitVariable variable, const QRectF& cell, bool bottomRow) const;
    QRectF cellRect(int row, int column, const QRectF& area) const;

    GaitModel* m_model;
    ViewState* m_viewState;
};

}  // namespace kinema::ui
