#include "core/EditLayer.h"

#include <algorithm>
#include <iterator>

#include "core/Error.h"
#include "core/Translate.h"

namespace kinema::core {

EditRegion frameEdit(std::size_t frame, const std::vector<ChannelValue>& values) {
    std::map<int, double> byColumn;
    for (const ChannelValue& v : values) byColumn[v.column] = v.value;
    EditRegion r;
    r.first = r.last = frame;
    for (const auto& [column, value] : byColumn) {
        r.columns.push_back(column);
        r.spans.push_back(ChannelSpan{column, frame, {value}});
    }
    return r;
}

EditRegion spanEdit(std::size_t first, std::size_t count, std::vector<ChannelSpan> spans) {
    if (count == 0) throw Error(core::translate("kinema::core::EditLayer", "an edit over no frames"));
    std::sort(spans.begin(), spans.end(),
              [](const ChannelSpan& a, const ChannelSpan& b) { return a.column < b.column; });
    EditRegion r;
    r.first = first;
    r.last = first + count - 1;
    for (ChannelSpan& s : spans) {
        if (s.values.size() != count)
            throw Error(core::format(
                core::translate("kinema::core::EditLayer", "a span of %1 values for an edit of %2 frames"),
                {std::to_string(s.values.size()), std::to_string(count)}));
        if (!r.columns.empty() && r.columns.back() == s.column)
            throw Error(core::format(core::translate("kinema::core::EditLayer", "column %1 given twice"),
                                     {std::to_string(s.column)}));
        s.first = first;
        r.columns.push_back(s.column);
    }
    r.spans = std::move(spans);
    return r;
}

bool canCombine(const EditRegion& a, const EditRegion& b) {
    return a.columns == b.columns && a.last + 1 >= b.first && b.last + 1 >= a.first;
}

EditRegion overlay(const EditRegion& base, const EditRegion& top) {
    if (!canCombine(base, top))
        throw Error(core::translate("kinema::core::EditLayer",
                                    "edits of other channels or frames apart do not combine"));
    EditLayer scratch;
    scratch.restore(base);
    scratch.restore(top);
    return scratch.region(base.columns, std::min(base.first, top.first), std::max(base.last, top.last));
}

std::optional<double> EditLayer::find(std::size_t frame, int column) const {
    const auto c = m_columns.find(column);
    if (c == m_columns.end()) return std::nullopt;
    auto it = c->second.upper_bound(frame);
    if (it == c->second.begin()) return std::nullopt;
    --it;
    if (frame - it->first >= it->second.size()) return std::nullopt;
    return it->second[frame - it->first];
}

void EditLayer::setFrame(std::size_t frame, const std::vector<ChannelValue>& values) {
    for (const ChannelValue& v : values) set(frame, v.column, v.value);
}

void EditLayer::setSpan(int column, std::size_t first, const double* values, std::size_t count) {
    if (count == 0) return;
    const std::size_t last = first + count - 1;
    erase(column, first, last);
    Spans& spans = m_columns[column];
    m_size += count;
    // Nothing overlaps [first, last] now; a span ending at first - 1 or starting at last + 1 touches it.
    auto after = spans.lower_bound(first);
    const bool mergeRight = after != spans.end() && after->first == last + 1;
    if (after != spans.begin()) {
        auto left = std::prev(after);
        if (left->first + left->second.size() == first) {
            left->second.insert(left->second.end(), values, values + count);
            if (mergeRight) {
                left->second.insert(left->second.end(), after->second.begin(), after->second.end());
                spans.erase(after);
            }
            return;
        }
    }
    std::vector<double> run(values, values + count);
    if (mergeRight) {
        run.insert(run.end(), after->second.begin(), after->second.end());
        spans.erase(after);
    }
    spans.emplace(first, std::move(run));
}

void EditLayer::erase(int column, std::size_t first, std::size_t last) {
    const auto c = m_columns.find(column);
    if (c == m_columns.end() || last < first) return;
    Spans& spans = c->second;
    auto it = spans.upper_bound(first);
    if (it != spans.begin()) --it;
    while (it != spans.end() && it->first <= last) {
        const std::size_t spanFirst = it->first;
        const std::size_t spanLast = spanFirst + it->second.size() - 1;
        if (spanLast < first) {
            ++it;
            continue;
        }
        std::vector<double> values = std::move(it->second);
        it = spans.erase(it);
        m_size -= values.size();
        if (spanFirst < first) {
            spans.emplace(spanFirst, std::vector<double>(
                                         values.begin(),
                                         values.begin() + static_cast<std::ptrdiff_t>(first - spanFirst)));
            m_size += first - spanFirst;
        }
        if (spanLast > last) {
            spans.emplace(last + 1, std::vector<double>(
                                        values.begin() + static_cast<std::ptrdiff_t>(last + 1 - spanFirst),
                                        values.end()));
            m_size += spanLast - last;
            break;  // spans are disjoint: nothing further overlaps
        }
    }
    if (spans.empty()) m_columns.erase(c);
}

void EditLayer::clear() {
    m_columns.clear();
    m_size = 0;
}

std::size_t EditLayer::spanCount() const {
    std::size_t n = 0;
    for (const auto& [column, spans] : m_columns) n += spans.size();
    return n;
}

FrameRanges EditLayer::editedFrames() const {
    FrameRanges frames;
    for (const auto& [column, spans] : m_columns)
        for (const auto& [first, values] : spans) frames.add(first, first + values.size() - 1);
    return frames;
}

std::vector<ChannelSpan> EditLayer::spans() const {
    std::vector<ChannelSpan> out;
    for (const auto& [column, spans] : m_columns)
        for (const auto& [first, values] : spans) out.push_back(ChannelSpan{column, first, values});
    return out;
}

EditRegion EditLayer::region(std::vector<int> columns, std::size_t first, std::size_t last) const {
    std::sort(columns.begin(), columns.end());
    columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
    EditRegion r;
    r.columns = std::move(columns);
    r.first = first;
    r.last = last;
    for (int column : r.columns) {
        const auto c = m_columns.find(column);
        if (c == m_columns.end()) continue;
        auto it = c->second.upper_bound(first);
        if (it != c->second.begin()) --it;
        for (; it != c->second.end() && it->first <= last; ++it) {
            const std::size_t from = std::max(first, it->first);
            const std::size_t to = std::min(last, it->first + it->second.size() - 1);
            if (to < from) continue;
            const auto begin = it->second.begin() + static_cast<std::ptrdiff_t>(from - it->first);
            r.spans.push_back(
                ChannelSpan{column, from,
                            std::vector<double>(begin, begin + static_cast<std::ptrdiff_t>(to - from + 1))});
        }
    }
    return r;
}

void EditLayer::restore(const EditRegion& region) {
    for (int column : region.columns) erase(column, region.first, region.last);
    for (const ChannelSpan& s : region.spans) {
        if (s.values.empty() || s.first > region.last || s.last() < region.first) continue;
        // Only what lies within the region: a span reaching beyond it must not overwrite values there.
        const std::size_t from = std::max(s.first, region.first);
        const std::size_t to = std::min(s.last(), region.last);
        setSpan(s.column, from, s.values.data() + (from - s.first), to - from + 1);
    }
}

void EditLayer::overlay(const Spans& spans, int column, Motion& effective, std::size_t first,
                        std::size_t last) const {
    const std::size_t stride = effective.channelCount();
    if (column < 0 || static_cast<std::size_t>(column) >= stride) return;
    auto it = spans.upper_bound(first);
    if (it != spans.begin()) --it;
    for (; it != spans.end() && it->first <= last; ++it) {
        const std::size_t from = std::max(first, it->first);
        const std::size_t to = std::min(last, it->first + it->second.size() - 1);
        if (to < from) continue;
        const double* src = it->second.data() + (from - it->first);
        double* dst = effective.frame(from) + column;
        for (std::size_t f = from; f <= to; ++f, dst += stride) *dst = *src++;
    }
}

void EditLayer::apply(const Motion& captured, Motion& effective, const std::vector<int>& columns,
                      std::size_t first, std::size_t last) const {
    if (last < first || last >= captured.frameCount()) return;
    const std::size_t stride = captured.channelCount();
    for (int column : columns) {
        if (column < 0 || static_cast<std::size_t>(column) >= stride) continue;
        const double* src = captured.frame(first) + column;
        double* dst = effective.frame(first) + column;
        for (std::size_t f = first; f <= last; ++f, src += stride, dst += stride) *dst = *src;
        const auto c = m_columns.find(column);
        if (c != m_columns.end()) overlay(c->second, column, effective, first, last);
    }
}

void EditLayer::apply(const Motion& captured, Motion& effective, std::size_t first, std::size_t last) const {
    if (last < first || last >= captured.frameCount()) return;
    std::copy(captured.frame(first), captured.frame(last) + captured.channelCount(), effective.frame(first));
    for (const auto& [column, spans] : m_columns) overlay(spans, column, effective, first, last);
}

Motion EditLayer::effectiveMotion(const Motion& captured) const {
    Motion effective = captured;
    if (captured.frameCount() > 0)
        for (const auto& [column, spans] : m_columns)
            overlay(spans, column, effective, 0, captured.frameCount() - 1);
    return effective;
}

}  // namespace kinema::core
