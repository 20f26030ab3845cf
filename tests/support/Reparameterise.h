#pragma once
// Test support: the same BVH motion written with other per-joint rest orientations (as other exporters
// would write it), and the mirror image of a motion. Uses core only (no io), so every test suite can link it.
//
// Re-expression with rest rotations C_j (one constant rotation per joint, new-joint-frame to
// old-joint-frame):
//   L'_j(t) = C_parent^-1 * L_j(t) * C_j      local rotation (root: C_parent = identity)
//   OFFSET'_j = C_parent^-1 * OFFSET_j         also End Sites
//   pos'_j(t) = C_parent^-1 * pos_j(t)         position channels of a non-root joint (in its parent's frame)
// so world rotations become W'_j = W_j * C_j (an End Site's: its parent's, W_parent * C_parent) and every
// world position stays the same. Root position channels stay as they are. Channel lists and rotation
// orders are kept; new rotation values come from core::matrixToEulerNear in the joint's own order, each
// frame near the previous frame's values (frame 0: near zero), so the curves stay continuous; the middle and
// third angles are then polished so that they give back the rotation to about an ulp also near the Euler
// singularity (where matrixToEuler alone is off by up to about 1e-8 rad).
// To look at a result in another program: io::writeBvhFile(path, r.skeleton, r.motion) (io/Bvh.h).

#include <cstdint>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/Motion.h"
#include "core/Skeleton.h"

namespace kinema::test {

/// A skeleton and a motion made from another pair.
struct Reexpressed {
    core::Skeleton skeleton;
    core::Motion motion;
};

/// Whether joint `joint` may take a rest rotation other than identity: it is not an End Site, it has three
/// distinct rotation channels, and each child that is not an End Site has three distinct rotation channels
/// and either all three position channels or none (a partial set cannot be re-expressed in a turned frame).
/// So a child with fewer than three rotation axes (or none, though not an End Site) keeps its parent at
/// identity too: its local rotation C_parent^-1 * L * C_child could not be written in its channels.
bool acceptsRestRotation(const core::Skeleton& skeleton, int joint);

/// The motion re-expressed with rest rotation restRotation[j] (unit quaternion, new joint frame to the
/// file's joint frame) for every joint j; one entry per joint, End Sites included. Joints with both their
/// own and their parent's rest rotation exactly identity keep their channel values bit for bit.
/// Throws kinema::Error when the motion does not fit the skeleton, the vector has the wrong size, or a joint
/// that does not acceptsRestRotation() is given anything but identity (exactly: w = +-1, x = y = z = 0).
Reexpressed withRestRotations(const core::Skeleton& skeleton, const core::Motion& motion,
                              const std::vector<glm::dquat>& restRotation);

/// Uniformly distributed rest rotations (Shoemake's method on std::mt19937 seeded with `seed`) for joints
/// that acceptsRestRotation(), identity for the others. The same seed gives the same rotations everywhere.
std::vector<glm::dquat> randomRestRotations(const core::Skeleton& skeleton, std::uint32_t seed);

/// Whether a joint name says "right side": contains "Right"/"right"; starts with "R_"/"r_" or with "R"
/// then an upper-case then a lower-case letter ("RHipJoint", "RThumb"); ends with "_R"/"_r"/".R"/".r";
/// or contains "_R_"/"_r_".
bool isRightSide(std::string_view jointName);

/// Per joint: on a right-side chain, i.e. isRightSide(name) or the parent is (CMU's "rhand" under
/// "RightWrist" counts).
std::vector<bool> rightSideJoints(const core::Skeleton& skeleton);

/// The child a Maya-style exporter aims joint `joint`'s local X at: the first child that is not an End Site
/// with an OFFSET longer than 1e-9 file units, else the first such End Site; -1 when there is none.
int mayaStyleAimChild(const core::Skeleton& skeleton, int joint);

/// Rest rotations as a Maya/MotionBuilder-style exporter writes them: for each joint that
/// acceptsRestRotation() and has a mayaStyleAimChild(), the frame turned so that the aim child's OFFSET
/// lies along local +X, or along -X on right-side chains (rightSideJoints()). The twist about the bone is the
/// minimal rotation from +-X to the bone (when they point more than 90 degrees apart: first a half turn about
/// local Y, then the minimal rotation). Identity elsewhere. After withRestRotations() every aim child's
/// OFFSET is (+-length, 0, 0); the all-zero-channel pose is then generally not a standing pose.
std::vector<glm::dquat> mayaStyleRestRotations(const core::Skeleton& skeleton);

/// The mirror image of the motion through the plane where world coordinate `axis` (0, 1, 2 = X, Y, Z) is
/// zero: that component of every OFFSET and position channel negated, every local rotation R turned into
/// M R M (M = the reflection), which in any rotation order is exactly the rotation channels about the
/// other two axes negated. Joint names are kept (a left joint stays "Left..." on the mirrored side). World
/// positions are the original's with coordinate `axis` negated; world rotations are M W M.
/// Throws kinema::Error when axis is not 0, 1 or 2 or the motion does not fit the skeleton.
Reexpressed mirrored(const core::Skeleton& skeleton, const core::Motion& motion, int axis);

}  // namespace kinema::test
