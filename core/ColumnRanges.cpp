#include "core/ColumnRanges.h"

#include <algorithm>
#include <cmath>

namespace kinema::core {

std::vector<ColumnRange> columnRanges(const double* values, std::size_t stride, std::size_t count, double x0,
                                      double dx, double viewStart, double viewEnd, int columns) {
    std::vector<ColumnRange> out;
    if (columns <= 0 || count == 0 || !(viewEnd > viewStart) || !(dx > 0.0)) return out;
    out.resize(static_cast<std::size_t>(columns));
    const double perColumn = (viewEnd - viewStart) / columns;
    // Only the samples whose time can lie in the view are visited.
    const double firstIndex = std::ceil((viewStart - x0) / dx) - 1.0;
    const double lastIndex = std::floor((viewEnd - x0) / dx) + 1.0;
    const std::size_t begin = firstIndex <= 0.0 ? 0 : static_cast<std::size_t>(firstIndex);
    const std::size_t end = lastIndex < 0.0 ? 0 : std::min(count, static_cast<std::size_t>(lastIndex) + 1);
    for (std::size_t i = begin; i < end; ++i) {
        const double x = x0 + static_cast<double>(i) * dx;
        if (x < viewStart || x >= viewEnd) continue;
        const double v = values[i * stride];
        if (std::isnan(v)) continue;
        const int c = std::min(columns - 1, static_cast<int>((x - viewStart) / perColumn));
        ColumnRange& r = out[static_cast<std::size_t>(c)];
        if (r.count == 0) {
            r.min = r.max = r.first = v;
        } else {
            r.min = std::min(r.min, v);
            r.max = std::max(r.max, v);
        }
        r.last = v;
        ++r.count;
    }
    return out;
}

}  // namespace kinema::core
