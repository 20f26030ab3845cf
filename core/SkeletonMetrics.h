#pragma once
// Size, units and frame-rate facts about a skeleton and a motion, for display and for framing a camera.

#include <string>

#include <glm/glm.hpp>

#include "core/Motion.h"
#include "core/Skeleton.h"

namespace kinema::core {

/// Axis-aligned bounds of a set of points, file units.
struct Bounds {
    glm::dvec3 min{0.0};
    glm::dvec3 max{0.0};
    double extent() const { return glm::length(max - min); }  ///< diagonal length
};

/// Bounds of the rest pose (all channels zero).
Bounds restPoseBounds(const Skeleton& skeleton);

/// The length unit the skeleton is most likely written in, guessed from its standing height.
enum class LengthUnit { Millimetres, Centimetres, Metres, Inches, CmuUnits, Unknown };
std::string toString(LengthUnit unit);
/// The unit's name in the user's language ("centimetres" in English, core::translate), for sentences.
std::string unitName(LengthUnit unit);

/// Estimated standing height and unit, with the reasoning in words.
struct HeightEstimate {
    double heightFileUnits = 0.0;  ///< standing height seen in the motion (see estimateHeight), file units
    LengthUnit unit = LengthUnit::Unknown;
    double metresPerUnit = 0.0;    ///< 0 when unknown
    std::string
        explanation;  ///< e.g. "rest height 170.2 units: centimetres (1.70 m)", in the user's language
};
/// From the motion, never from the zero-channel rest pose (not a standing pose for many exporters, and
/// changed when the skeleton is written with other rest orientations): in up to 256 frames spread over
/// the motion, the joints' extent along each file axis; the vertical is the axis with the largest median
/// extent, the height the 90th percentile of the extents along it. Without frames, the rest pose's.
HeightEstimate estimateHeight(const Skeleton& skeleton, const Motion& motion);

/// The nearest of the common frame rates (24, 25, 30, 48, 50, 60, 72, 90, 100, 120, 125, 200, 240, 250,
/// 480 ...) to 1/frameTimeSeconds; returns the exact rate when none is within 0.5 %.
double nearestCommonFrameRate(double frameTimeSeconds);

}  // namespace kinema::core
