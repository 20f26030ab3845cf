#pragma once
// Joint roles from the skeleton's shape when names fail (core/JointRoles.h, searchJointRoles): the tree
// and one frame's world positions. Internal to core.

#include <array>
#include <string>

#include <glm/glm.hpp>

#include "core/Skeleton.h"

namespace kinema::core {

/// What the shape says: pelvis, head, and per side the leg (hip, knee, ankle, toe) and arm (clavicle,
/// shoulder, elbow, wrist) joints, -1 where none.
struct ShapeRoles {
    bool found = false;
    bool human = true;  ///< false: the skeleton does not look like a standing human
    std::string reason;
    int pelvis = -1, head = -1;
    std::array<std::array<int, 4>, 2> legs{};  ///< [side]: hip, knee, ankle, toe
    std::array<std::array<int, 4>, 2> arms{};  ///< [side]: clavicle, shoulder, elbow, wrist
    std::array<int, 2> legStart{-1, -1}, armStart{-1, -1};
};

/// Finds the limbs of a standing human in `worldPositions` (skeleton.jointCount() entries, one frame).
ShapeRoles findRolesFromShape(const Skeleton& skeleton, const glm::dvec3* worldPositions);

}  // namespace kinema::core
