#include "core/ColumnRanges.h"

#include <algorithm>
#include <cmath>

namespace kinema::core {

std::vector<std::vector<ColumnRange>> columnRanges(const double* rows, std::size_t stride, std::size_t count,
                                                   const std::vector<std::size_t>& offsets, double x0, double dx,
                                                   double viewStart, double viewEnd, int columns) {
    std::vector<std::vector<ColumnRange>> out(offsets.size());
    if (columns <= 0 || count == 0 || !(viewEnd > viewStart) || !(dx > 0.0)) {
        for (auto& o : out) o.clear();
        return out;
    }
    for (auto& o : out) o.resize(static_cast<std::size_t>(columns));
    const double perColumn = (viewEnd - viewStart) / columns;
    // Only the samples whose time can lie in the view are visited.
    const double firstIndex = std::ceil((viewStart - x0) / dx) - 1.0;
    const double lastIndex = std::floor((viewEnd - x0) / dx) + 1.0;
    const std::size_t begin = firstIndex <= 0.0 ? 0 : static_cast<std::size_t>(firstIndex);
    const std::size_t end = lastIndex < 0.0 ? 0 : std::min(count, static_cast<std::size_t>(lastIndex) + 1);
    for (std::size_t i = begin; i < end; ++i) {
        const double x = x0 + static_cast<double>(i) * dx;
        if (x < viewStart || x >= viewEnd) continue;
        const auto c = static_cast<std::size_t>(std::min(columns - 1, static_cast<int>((x - viewStart) / perColumn)));
        const double* row = rows + i * stride;
        for (std::size_t k = 0; k < offsets.size(); ++k) {
            const double v = row[offsets[k]];
            if (std::isnan(v)) continue;
            ColumnRange& r = out[k][c];
            if (r.count == 0) {
                r.min = r.max = r.first = v;
            } else {
                r.min = std::min(r.min, v);
                r.max = std::max(r.max, v);
            }
            r.last = v;
            ++r.count;
        }
    }
    return out;
}

std::vector<ColumnRange> columnRanges(const double* values, std::size_t stride, std::size_t count, double x0,
                                      double dx, double viewStart, double viewEnd, int columns) {
    return std::move(columnRanges(values, stride, count, {0}, x0, dx, viewStart, viewEnd, columns).front());
}

}  // namespace kinema::core
