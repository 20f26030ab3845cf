#pragma once
// Frame ranges: one inclusive range [first, last], and a short sorted list of disjoint ones that merges
// ranges as they are added. What an edit touched and what an analysis still has to recompute are reported
// this way, as regions rather than one frame at a time (Tiled's regionChanged).

#include <cstddef>
#include <vector>

namespace kinema::core {

/// Frames [first, last], 0-based and inclusive (first <= last).
struct FrameRange {
    std::size_t first = 0;
    std::size_t last = 0;
    std::size_t count() const { return last - first + 1; }
    bool contains(std::size_t frame) const { return frame >= first && frame <= last; }
    bool operator==(const FrameRange& o) const { return first == o.first && last == o.last; }
    bool operator!=(const FrameRange& o) const { return !(*this == o); }
};

/// Disjoint frame ranges in ascending order; ranges that overlap or touch are merged into one, so
/// adding the frames of a drag one at a time still gives one range.
class FrameRanges {
public:
    /// Adds frames [first, last] (swapped when last < first).
    void add(std::size_t first, std::size_t last);
    void add(const FrameRange& range) { add(range.first, range.last); }
    /// Adds every range of `other`.
    void add(const FrameRanges& other);

    /// The ranges, ascending; none overlaps or touches another.
    const std::vector<FrameRange>& ranges() const { return m_ranges; }
    bool empty() const { return m_ranges.empty(); }
    void clear() { m_ranges.clear(); }
    /// Number of frames in all ranges.
    std::size_t frameCount() const;
    bool contains(std::size_t frame) const;
    /// The smallest range holding every frame ({0, 0} when empty).
    FrameRange bounds() const;

    bool operator==(const FrameRanges& o) const { return m_ranges == o.m_ranges; }
    bool operator!=(const FrameRanges& o) const { return !(*this == o); }

private:
    std::vector<FrameRange> m_ranges;
};

}  // namespace kinema::core
