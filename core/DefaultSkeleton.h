#pragma once
// Kinema's own default skeleton (made by Kinema, no third-party data): 22 joints plus End Sites, in
// centimetres, Y up, facing +Z, the figure's left on +X, standing with straight legs and arms hanging
// down (anatomical neutral). Limb joints use XZY channels: flexion about the lateral axis first,
// ab/adduction about the forward axis, axial rotation about the bone last (ISB's Z-X-Y sequence in
// this frame), so exported BVH reads like clinical angles.

#include "core/Skeleton.h"

namespace kinema::core {

/// Builds the default skeleton scaled to `heightCm` (standing height, top of head to floor).
Skeleton makeDefaultSkeleton(double heightCm = 170.0);

}  // namespace kinema::core
