// The chart's drawing of a curve with more samples than pixel columns (ui/chart/ChartDenseCurve.h): on a
// 100 000-sample series with isolated one-sample spikes, every pixel column is coloured from its samples'
// true maximum to their true minimum (no peak skipped), nothing beyond the half-steps to its neighbours,
// at device pixel ratios 1 and 2; dashed, the left-out columns stay empty.

#include <cmath>
#include <vector>

#include <QImage>
#include <QPainter>
#include <gtest/gtest.h>

#include "core/ColumnRanges.h"
#include "ui/chart/ChartDenseCurve.h"

using namespace kinema;

namespace {

constexpr std::size_t kSamples = 100000;

/// A walking-like series with a spike of +-40 degrees every 997 samples (narrower than a column).
std::vector<double> series() {
    std::vector<double> v(kSamples);
    for (std::size_t i = 0; i < kSamples; ++i) {
        v[i] = 30.0 * std::sin(static_cast<double>(i) * 0.0021) + 5.0 * std::sin(static_cast<double>(i) * 0.05);
        if (i % 997 == 0) v[i] += (i % 2 == 0 ? 40.0 : -40.0);
    }
    return v;
}

struct Drawn {
    QImage image;
    std::vector<core::ColumnRange> columns;
    QRectF plot;
    double dpr;
    double lo = -90.0, hi = 90.0;
    double yOf(double v) const { return plot.bottom() - (v - lo) / (hi - lo) * plot.height(); }
    /// Device row of value v.
    int row(double v) const { return ui::chart::deviceRow(yOf(v), dpr); }
    bool coloured(int x, int y) const { return image.pixel(x, y) == qRgb(200, 0, 0); }
};

Drawn draw(double dpr, bool dashed) {
    Drawn d;
    d.dpr = dpr;
    d.plot = QRectF(40.0, 20.0, 900.0, 400.0);
    d.image = QImage(static_cast<int>(1000 * dpr), static_cast<int>(450 * dpr), QImage::Format_ARGB32_Premultiplied);
    d.image.setDevicePixelRatio(dpr);
    d.image.fill(Qt::white);
    const std::vector<double> v = series();
    const int columns = static_cast<int>(std::lround(d.plot.width() * dpr));
    d.columns = core::columnRanges(v.data(), 1, v.size(), 0.0, 1.0, 0.0, static_cast<double>(kSamples), columns);
    QPainter p(&d.image);
    ui::chart::DenseCurveStyle style;
    style.colour = QColor(200, 0, 0);
    style.dashed = dashed;
    ui::chart::drawDenseCurve(p, d.columns, d.plot, dpr, [&d](double deg) { return d.yOf(deg); }, style);
    return d;
}

}  // namespace

class ChartDenseCurveTest : public ::testing::TestWithParam<double> {};

TEST_P(ChartDenseCurveTest, EveryColumnRunsFromItsTrueMaximumToItsTrueMinimum) {
    const Drawn d = draw(GetParam(), false);
    const int left = static_cast<int>(std::floor(d.plot.left() * d.dpr));
    ASSERT_EQ(d.columns.size(), static_cast<std::size_t>(std::lround(d.plot.width() * d.dpr)));
    int spikes = 0;
    for (std::size_t c = 0; c < d.columns.size(); ++c) {
        const core::ColumnRange& cr = d.columns[c];
        ASSERT_GT(cr.count, 0u);
        const int x = left + static_cast<int>(c);
        if (cr.max - cr.min > 30.0) ++spikes;
        // The true extremes are drawn, and every pixel between them.
        for (int y = d.row(cr.max); y <= d.row(cr.min); ++y) ASSERT_TRUE(d.coloured(x, y)) << "column " << c << " row " << y;
        // Nothing beyond the extremes and the half-steps to the neighbours.
        double lo = cr.min, hi = cr.max;
        if (c > 0) lo = std::min(lo, 0.5 * (d.columns[c - 1].last + cr.first)), hi = std::max(hi, 0.5 * (d.columns[c - 1].last + cr.first));
        if (c + 1 < d.columns.size())
            lo = std::min(lo, 0.5 * (cr.last + d.columns[c + 1].first)), hi = std::max(hi, 0.5 * (cr.last + d.columns[c + 1].first));
        EXPECT_FALSE(d.coloured(x, d.row(hi) - 1)) << "column " << c;
        EXPECT_FALSE(d.coloured(x, d.row(lo) + 1)) << "column " << c;
    }
    EXPECT_GT(spikes, 50) << "the one-sample spikes fall in columns of their own and are drawn";
    // Nothing left or right of the plot.
    for (int y = 0; y < d.image.height(); ++y) {
        EXPECT_FALSE(d.coloured(left - 1, y));
        EXPECT_FALSE(d.coloured(left + static_cast<int>(d.columns.size()), y));
    }
}

TEST_P(ChartDenseCurveTest, DashedTheLeftOutColumnsStayEmpty) {
    const Drawn d = draw(GetParam(), true);
    const ui::chart::DenseCurveStyle style;
    const int left = static_cast<int>(std::floor(d.plot.left() * d.dpr));
    int drawn = 0, empty = 0;
    for (std::size_t c = 0; c < d.columns.size(); ++c) {
        const int x = left + static_cast<int>(c);
        const bool on = static_cast<int>(c % static_cast<std::size_t>(style.dashOn + style.dashOff)) < style.dashOn;
        const bool any = d.coloured(x, d.row(d.columns[c].max));
        EXPECT_EQ(any, on) << "column " << c;
        (on ? drawn : empty) += 1;
    }
    EXPECT_GT(drawn, empty);
    EXPECT_GT(empty, 0);
}

TEST_P(ChartDenseCurveTest, AGentleSlopeIsOnePixelTallInEachColumnAndUnbroken) {
    // A ramp of one device pixel per column, one sample per column: each column one pixel, each a row
    // lower than the last (a one-pixel line, not a two-pixel staircase).
    const double dpr = GetParam();
    QImage image(static_cast<int>(200 * dpr), static_cast<int>(200 * dpr), QImage::Format_ARGB32_Premultiplied);
    image.setDevicePixelRatio(dpr);
    image.fill(Qt::white);
    const QRectF plot(10.0, 10.0, 100.0, 150.0);
    const int columns = static_cast<int>(std::lround(plot.width() * dpr));
    std::vector<core::ColumnRange> cols(static_cast<std::size_t>(columns));
    for (int c = 0; c < columns; ++c) {
        const double v = 0.5 + c;  // degrees; yOf maps one degree to one device pixel, down
        cols[static_cast<std::size_t>(c)] = {v, v, v, v, 1};
    }
    QPainter p(&image);
    ui::chart::DenseCurveStyle style;
    style.colour = QColor(200, 0, 0);
    ui::chart::drawDenseCurve(p, cols, plot, dpr, [&](double v) { return plot.top() + v / dpr; }, style);
    p.end();
    const int left = static_cast<int>(std::floor(plot.left() * dpr));
    int previous = -1;
    for (int c = 0; c < columns; ++c) {
        std::vector<int> rows;
        for (int y = 0; y < image.height(); ++y)
            if (image.pixel(left + c, y) == qRgb(200, 0, 0)) rows.push_back(y);
        ASSERT_EQ(rows.size(), 1u) << "column " << c;
        if (previous >= 0) {
            EXPECT_EQ(rows.front(), previous + 1) << "column " << c;
        }
        previous = rows.front();
    }
}

INSTANTIATE_TEST_SUITE_P(DevicePixelRatio, ChartDenseCurveTest, ::testing::Values(1.0, 2.0));
