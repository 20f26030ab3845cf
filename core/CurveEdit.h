#pragma once
// Edit operations on curves: pure functions that return a new Curve and keep its invariants
// (key times strictly increasing; a dragged key is clamped between its neighbours, never re-sorted).

#include <cstddef>
#include <cstdint>

#include "core/Curve.h"

namespace kinema::core {

/// Smallest allowed gap between two keys, in time units (% or s).
inline constexpr double kMinKeyGap = 1e-6;

/// Which handle of a key.
enum class HandleSide { In, Out };

/// Result of an insertion: the new curve and the index of the inserted key.
struct KeyInsertion {
    Curve curve;
    std::size_t index = 0;
};

/// Inserts a key at time x without changing the shape: the new key takes y(x) and the split handles of
/// the segment (de Casteljau), so it is Aligned with slope y'(x); the neighbouring keys' handles are
/// shortened accordingly and, if automatic, frozen (Auto/Auto-Clamped → Aligned, Vector → Free) so that
/// they keep their slopes. Exact in Hermite and Weighted modes. Periodic x is wrapped into [0, 100).
/// Throws kinema::Error when x is closer than kMinKeyGap to an existing key.
KeyInsertion insertKey(const Curve& curve, double x);

/// Removes key `index` (throws std::out_of_range).
Curve deleteKey(const Curve& curve, std::size_t index);

/// Moves key `index` to (time, value): time is clamped between its neighbours (kMinKeyGap away) and,
/// for a periodic curve, into [0, 100). Throws std::out_of_range.
Curve moveKey(const Curve& curve, std::size_t index, double time, double valueDeg);

/// Sets a key's handle type. Switching to Aligned makes the in handle collinear with the out handle;
/// switching from an automatic type to Aligned/Free keeps the current handles.
Curve setHandleType(const Curve& curve, std::size_t index, HandleType type);

/// Sets one handle's offset (time units, degrees). Dragging a handle of an automatic key makes it
/// Aligned (Vector becomes Free); `breakTangent` (Alt-drag) makes it Free. For an Aligned key the other
/// handle turns to stay collinear, keeping its length. The in handle's dx is clamped to ≤ 0 and the
/// out handle's to ≥ 0; in Hermite mode only the slope dy/dx matters; in Weighted mode the segment is
/// repaired to stay monotonic in time.
Curve setHandle(const Curve& curve, std::size_t index, HandleSide side, HandleOffset offset,
                bool breakTangent = false);

/// Copies a curve shifted in time by `phaseShift` (% for a gait cycle, wrapping; s for a clip): the
/// usual "copy left to right shifted by 50 %" for symmetric gait. Key ids and handles are kept.
Curve copyLeftToRight(const Curve& left, double phaseShift = 0.5 * kCyclePercent);

}  // namespace kinema::core
