#include "ui/chart/ChartDenseCurve.h"

#include <algorithm>
#include <cmath>

#include <QImage>
#include <QPaintDevice>
#include <QPainter>
#include <QRect>

namespace kinema::ui::chart {

void drawDenseCurve(QPainter& p, const std::vector<core::ColumnRange>& columns, const QRectF& plot, double dpr,
                    const std::function<double(double)>& yOf, const DenseCurveStyle& style) {
    const std::size_t n = columns.size();
    // One run per column, in device pixels.
    std::vector<QRect> runs;
    runs.reserve(n);
    const int left = static_cast<int>(std::floor(plot.left() * dpr));
    const int period = std::max(1, style.dashOn + style.dashOff);
    for (std::size_t c = 0; c < n; ++c) {
        const core::ColumnRange& cr = columns[c];
        if (cr.count == 0) continue;
        if (style.dashed && static_cast<int>(c % static_cast<std::size_t>(period)) >= style.dashOn) continue;
        // In pixels (y down): the samples' [max, min], and towards each neighbour with samples the step
        // between this column's end sample and the neighbour's, up to half a pixel short of its middle (so
        // that the two columns share its rows, each row once, as a one-pixel line is drawn).
        double yTop = yOf(cr.max), yBottom = yOf(cr.min);
        const double halfPixel = 0.5 / dpr;
        const auto reach = [&](double own, double other) {
            const double a = yOf(own), m = 0.5 * (a + yOf(other));
            const double e = m > a ? std::max(a, m - halfPixel) : std::min(a, m + halfPixel);
            yTop = std::min(yTop, e), yBottom = std::max(yBottom, e);
        };
        if (c > 0 && columns[c - 1].count > 0) reach(cr.first, columns[c - 1].last);
        if (c + 1 < n && columns[c + 1].count > 0) reach(cr.last, columns[c + 1].first);
        const int top = deviceRow(yTop, dpr);
        const int bottom = deviceRow(yBottom, dpr) + style.extraPixels;
        runs.emplace_back(left + static_cast<int>(c), top, 1, bottom - top + 1);
    }
    // Into the chart's layer (a premultiplied ARGB QImage, untransformed), an opaque colour: the pixels
    // written directly. For ten 100 000-frame curves at 1920 px: about 2 ms, against 6 ms for a fillRect per
    // run and 9.5 ms for the one-pixel polylines through Qt's cosmetic stroker.
    QImage* image = p.device() && p.device()->devType() == QInternal::Image ? static_cast<QImage*>(p.device()) : nullptr;
    if (image && image->format() == QImage::Format_ARGB32_Premultiplied && style.colour.alpha() == 255 &&
        p.worldTransform().isIdentity()) {
        const int rowMin = std::max(0, static_cast<int>(std::ceil(plot.top() * dpr)));
        const int rowMax = std::min(image->height() - 1, static_cast<int>(std::floor(plot.bottom() * dpr)));
        const int width = image->width();
        uchar* bits = image->bits();  // detaches once, before the writes
        const qsizetype stride = image->bytesPerLine();
        const QRgb pixel = qPremultiply(style.colour.rgba());
        for (const QRect& run : runs) {
            if (run.x() < 0 || run.x() >= width) continue;
            const int y1 = std::min(run.bottom(), rowMax);
            for (int y = std::max(run.top(), rowMin); y <= y1; ++y)
                reinterpret_cast<QRgb*>(bits + y * stride)[run.x()] = pixel;
        }
        return;
    }
    p.save();
    p.setRenderHint(QPainter::Antialiasing, false);
    p.scale(1.0 / dpr, 1.0 / dpr);  // device pixels (the painter of a QImage with a device pixel ratio scales by it)
    for (const QRect& run : runs) p.fillRect(run, style.colour);
    p.restore();
}

}  // namespace kinema::ui::chart
