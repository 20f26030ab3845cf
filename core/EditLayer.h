#pragma once
// The edit layer: what the user changed, on top of the captured motion, which is never written. Edits come
// as the user makes them, a value of some channels at one frame (the joint editor) or a run of values of one
// channel over consecutive frames (a curve over a span, the chart), and are kept per channel as spans: runs
// of consecutive overridden frames. Edits of one channel that overlap or touch merge into one span, so the
// layer's form depends only on which values are overridden, never on the order of the edits; a region of the
// layer (some channels over some frames) is what an undo step saves and restores.
// Effective motion = captured motion with every overridden value replaced.

#include <cstddef>
#include <map>
#include <optional>
#include <vector>

#include "core/FrameRanges.h"
#include "core/Motion.h"

namespace kinema::core {

/// One channel value: column in the frame row, value in file units or degrees, as the channel.
struct ChannelValue {
    int column = 0;
    double value = 0.0;
};

/// Overridden values of one channel at consecutive frames [first, first + values.size()).
struct ChannelSpan {
    int column = 0;
    std::size_t first = 0;
    std::vector<double> values;
    std::size_t last() const { return first + values.size() - 1; }
    bool operator==(const ChannelSpan& o) const {
        return column == o.column && first == o.first && values == o.values;
    }
};

/// What the layer holds for `columns` over frames [first, last]: the spans there, clipped to those frames
/// (none: the captured values show). An edit is the region after it; its undo, the region before.
struct EditRegion {
    std::vector<int> columns;  ///< ascending, distinct
    std::size_t first = 0;
    std::size_t last = 0;
    std::vector<ChannelSpan> spans;  ///< by column, then frame; within the columns and frames
    FrameRange frames() const { return {first, last}; }
    bool operator==(const EditRegion& o) const {
        return columns == o.columns && first == o.first && last == o.last && spans == o.spans;
    }
};

/// The region of an edit of `values` at `frame` (one span of one value per column; a column named twice
/// takes its last value).
EditRegion frameEdit(std::size_t frame, const std::vector<ChannelValue>& values);
/// The region of an edit of frames [first, first + count) of `columns`: spans[i] for columns[i], each
/// of `count` values. Throws kinema::Error when the sizes differ or count is 0.
EditRegion spanEdit(std::size_t first, std::size_t count, std::vector<ChannelSpan> spans);
/// Whether two regions can be combined into one (overlay): the same columns, frames that overlap or touch.
bool canCombine(const EditRegion& a, const EditRegion& b);
/// One region over both regions' frames: `top`'s spans where `top` covers, `base`'s elsewhere. Merging
/// two steps of one gesture: after = overlay(first.after, second.after), before = overlay(second.before,
/// first.before). Throws kinema::Error when !canCombine(base, top).
EditRegion overlay(const EditRegion& base, const EditRegion& top);

/// Overrides of channel values (file units or degrees, as the channel) on top of a captured Motion; frames
/// and columns are 0-based indices into it. Not thread-safe.
class EditLayer {
public:
    /// The override at (frame, column), if any.
    std::optional<double> find(std::size_t frame, int column) const;
    /// Sets or replaces one override.
    void set(std::size_t frame, int column, double value) { setSpan(column, frame, &value, 1); }
    /// Sets `values` at one frame.
    void setFrame(std::size_t frame, const std::vector<ChannelValue>& values);
    /// Sets `count` values of `column` at frames [first, first + count) (replacing what was there).
    void setSpan(int column, std::size_t first, const double* values, std::size_t count);
    void setSpan(const ChannelSpan& span) {
        setSpan(span.column, span.first, span.values.data(), span.values.size());
    }
    /// Removes one override (no-op when absent).
    void erase(std::size_t frame, int column) { erase(column, frame, frame); }
    /// Removes the overrides of `column` at frames [first, last].
    void erase(int column, std::size_t first, std::size_t last);
    void clear();

    bool empty() const { return m_size == 0; }
    /// Number of overridden values.
    std::size_t size() const { return m_size; }
    /// Number of spans (maximal runs of consecutive overridden frames of one channel).
    std::size_t spanCount() const;
    /// Frames that carry at least one override.
    FrameRanges editedFrames() const;
    /// Number of distinct frames that carry at least one override.
    std::size_t editedFrameCount() const { return editedFrames().frameCount(); }
    /// Every span, by column then frame.
    std::vector<ChannelSpan> spans() const;

    /// What the layer holds for `columns` (sorted and made distinct here) over frames [first, last].
    EditRegion region(std::vector<int> columns, std::size_t first, std::size_t last) const;
    /// Makes the layer hold exactly `region` over its columns and frames (its spans replace what was there;
    /// elsewhere nothing changes). restore(region(c, f, l)) changes nothing.
    void restore(const EditRegion& region);

    /// Writes captured + overrides of `columns` at frames [first, last] into `effective` (same shape as
    /// `captured`); other columns are left as they are.
    void apply(const Motion& captured, Motion& effective, const std::vector<int>& columns, std::size_t first,
               std::size_t last) const;
    /// Writes captured + overrides of whole frames [first, last] into `effective`.
    void apply(const Motion& captured, Motion& effective, std::size_t first, std::size_t last) const;
    /// The effective motion: `captured` with every override applied.
    Motion effectiveMotion(const Motion& captured) const;

    bool operator==(const EditLayer& o) const { return m_columns == o.m_columns; }
    bool operator!=(const EditLayer& o) const { return !(*this == o); }

private:
    /// First frame -> values; disjoint, none touching another.
    using Spans = std::map<std::size_t, std::vector<double>>;
    void overlay(const Spans& spans, int column, Motion& effective, std::size_t first,
                 std::size_t last) const;

    std::map<int, Spans> m_columns;  ///< only columns with at least one span
    std::size_t m_size = 0;
};

}  // namespace kinema::core
