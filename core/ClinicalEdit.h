#pragma once
// Clinical edits as channel values for the edit layer (core/EditLayer.h): the joint editor's clinical angles
// of one joint-side at one frame, and a curve of one DOF over a span of frames (what the chart's Bézier
// editing makes), each turned into the rotation channels of the joint that carries the angles through the
// inverse of the clinical-angle mapping (core/ClinicalAngles.h, solveRotationChannels). Other channels and
// other joints are not touched.

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "core/ClinicalAngles.h"
#include "core/EditLayer.h"
#include "core/Motion.h"
#include "core/SegmentFrames.h"
#include "core/Skeleton.h"

namespace kinema::core {

/// The values of the channel joint's three rotation columns (core::channelJoint) that give (joint, side)
/// the clinical angles `desiredDeg` (slots 0, 1, 2) in the frame whose row is `frameRow`. Throws
/// kinema::Error when the joint-side is unavailable or its joint has no three rotation channels.
std::vector<ChannelValue> clinicalFrameEdit(const Skeleton& skeleton, const SegmentCalibration& calibration,
                                            const double* frameRow, ClinicalJoint joint, Side side,
                                            const glm::dvec3& desiredDeg);

/// A curve of `dof` over frames [first, first + count): the region (the channel joint's three rotation
/// columns over those frames) that gives `dof` the value valuesDeg[i] (degrees) at frame first + i, while
/// the joint-side's other two DOFs keep the angles in `currentAngles` (count rows of kAngleColumnCount
/// degrees, frame-major, the current clinical angles of those frames: an analysis' rows, in the
/// representation it shows). `motion` is the effective motion (its rows give the parent joints and the
/// nearest Euler solution). Throws kinema::Error when the joint-side cannot be solved, the frames lie
/// outside `motion`, count is 0 or a value is not finite.
EditRegion dofCurveEdit(const Skeleton& skeleton, const SegmentCalibration& calibration, const Motion& motion,
                        DofId dof, std::size_t first, const double* valuesDeg, std::size_t count,
                        const double* currentAngles);

}  // namespace kinema::core
