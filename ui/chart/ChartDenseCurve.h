#pragma once
// A curve with more samples than pixel columns, drawn on a raster device as one vertical run of device
// pixels per column (ChartPainting.cpp). Each column covers its samples' [min, max] and, towards each
// neighbour, its half of the step between its end sample and the neighbour's: about the pixels of the
// one-pixel polyline through the columns' first, extreme and last samples, without Qt's stroker (which cost
// about 1 ms per 100 000-frame curve at 1920 px). Elsewhere (a PDF) the chart draws the polyline. Not part
// of the room's interface.

#include <cmath>
#include <functional>
#include <vector>

#include <QColor>
#include <QRectF>

#include "core/ColumnRanges.h"

class QPainter;

namespace kinema::ui::chart {

/// How a dense curve is drawn.
struct DenseCurveStyle {
    QColor colour;
    /// Dashed along the time axis (the right side): `dashOn` columns drawn, then `dashOff` left out.
    bool dashed = false;
    int dashOn = 4, dashOff = 2;  // Qt::DashLine's pattern for a one-pixel pen
    /// Extra device pixels below each run (the selected side, large mode): a heavier line.
    int extraPixels = 0;
};

/// The device pixel row a y (in `p`'s units) falls on: the row whose centre is nearest, as a one-pixel line
/// through it would be drawn.
inline int deviceRow(double y, double dpr) { return static_cast<int>(std::lround(y * dpr - 0.5)); }

/// Draws `columns` (one per device pixel column of `plot`, left to right) with `p`, whose device has
/// `dpr` device pixels per unit; `yOf` maps degrees to `p`'s y. Columns without samples break the curve.
void drawDenseCurve(QPainter& p, const std::vector<core::ColumnRange>& columns, const QRectF& plot, double dpr,
                    const std::function<double(double)>& yOf, const DenseCurveStyle& style);

}  // namespace kinema::ui::chart
