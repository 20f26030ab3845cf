#include "core/FrameRanges.h"

#include <algorithm>
#include <utility>

namespace kinema::core {

void FrameRanges::add(std::size_t first, std::size_t last) {
    if (last < first) std::swap(first, last);
    // The first range that ends at or after first - 1 (it may touch or overlap the new one).
    auto it = std::lower_bound(m_ranges.begin(), m_ranges.end(), first,
                               [](const FrameRange& r, std::size_t f) { return r.last + 1 < f; });
    auto end = it;
    while (end != m_ranges.end() && end->first <= last + 1) {
        first = std::min(first, end->first);
        last = std::max(last, end->last);
        ++end;
    }
    if (it == end) {
        m_ranges.insert(it, FrameRange{first, last});
        return;
    }
    *it = FrameRange{first, last};
    m_ranges.erase(it + 1, end);
}

void FrameRanges::add(const FrameRanges& other) {
    for (const FrameRange& r : other.m_ranges) add(r);
}

std::size_t FrameRanges::frameCount() const {
    std::size_t n = 0;
    for (const FrameRange& r : m_ranges) n += r.count();
    return n;
}

bool FrameRanges::contains(std::size_t frame) const {
    auto it = std::lower_bound(m_ranges.begin(), m_ranges.end(), frame,
                               [](const FrameRange& r, std::size_t f) { return r.last < f; });
    return it != m_ranges.end() && it->first <= frame;
}

FrameRange FrameRanges::bounds() const {
    if (m_ranges.empty()) return {};
    return {m_ranges.front().first, m_ranges.back().last};
}

}  // namespace kinema::core
