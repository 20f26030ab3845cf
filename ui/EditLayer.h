#pragma once
// The edit layer: per (frame, channel) overrides on top of the captured motion. The captured motion
// itself is never changed; effective value = override if present, else captured value.

#include <cstddef>
#include <map>
#include <optional>
#include <utility>

#include "core/Motion.h"

namespace kinema::ui {

/// Overrides of single channel values (file units or degrees, as the channel). Frames and columns are
/// 0-based indices into the captured Motion.
class EditLayer {
public:
    /// The override at (frame, column), if any.
    std::optional<double> find(int frame, int column) const;
    /// Sets or replaces an override.
    void set(int frame, int column, double value) { m_values[{frame, column}] = value; }
    /// Removes an override (no-op when absent).
    void erase(int frame, int column) { m_values.erase({frame, column}); }
    void clear() { m_values.clear(); }
    bool empty() const { return m_values.empty(); }
    std::size_t size() const { return m_values.size(); }
    /// Number of distinct frames that carry at least one override.
    std::size_t editedFrameCount() const;
    /// Writes captured + overrides of frame `frame` into `effective` (same shape as `captured`).
    void applyToFrame(const core::Motion& captured, core::Motion& effective, int frame) const;
    /// All overrides, ordered by (frame, column).
    const std::map<std::pair<int, int>, double>& values() const { return m_values; }

private:
    std::map<std::pair<int, int>, double> m_values;
};

}  // namespace kinema::ui
