#pragma once
// Exact decimation of a sampled series for drawing: the minimum and maximum of the samples that fall in
// each pixel column, so that a curve of 100 000 frames drawn in 1 000 columns never skips a peak.

#include <cstddef>
#include <vector>

namespace kinema::core {

/// The samples of one column: their minimum and maximum, and the first and last (to join the columns in
/// the order the curve runs). `count` is 0 for a column no sample falls in (or only NaN samples).
struct ColumnRange {
    double min = 0.0;
    double max = 0.0;
    double first = 0.0;
    double last = 0.0;
    std::size_t count = 0;
};

/// A series of `count` samples: sample i is values[i * stride] at time x0 + i * dx (dx > 0). The view
/// [viewStart, viewEnd) is cut into `columns` equal columns; sample i belongs to column
/// floor((x_i - viewStart) / (viewEnd - viewStart) * columns), and samples outside the view to none. NaN
/// samples are skipped. Every sample in the view counts in exactly one column. Empty when columns <= 0,
/// count is 0, or the view is empty.
std::vector<ColumnRange> columnRanges(const double* values, std::size_t stride, std::size_t count, double x0,
                                      double dx, double viewStart, double viewEnd, int columns);

/// The same for several series interleaved in rows (series k of sample i is rows[i * stride + offsets[k]]),
/// in one pass over the rows: a chart's curves read each frame of an angle series once, not once per curve
/// (at 100 000 frames, ten passes over 24 MB cost 20 ms). One result per offset.
std::vector<std::vector<ColumnRange>> columnRanges(const double* rows, std::size_t stride, std::size_t count,
                                                   const std::vector<std::size_t>& offsets, double x0, double dx,
                                                   double viewStart, double viewEnd, int columns);

}  // namespace kinema::core
