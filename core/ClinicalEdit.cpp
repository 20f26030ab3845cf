#include "core/ClinicalEdit.h"

#include <cmath>
#include <string>

#include "core/Error.h"

namespace kinema::core {

std::vector<ChannelValue> clinicalFrameEdit(const Skeleton& skeleton, const SegmentCalibration& calibration,
                                            const double* frameRow, ClinicalJoint joint, Side side,
                                            const glm::dvec3& desiredDeg) {
    const std::array<double, 3> solved =
        solveRotationChannels(skeleton, calibration, frameRow, joint, side, desiredDeg);
    const Joint& j = skeleton.joint(channelJoint(calibration, joint, side));
    std::vector<ChannelValue> values;
    for (std::size_t k = 0; k < 3; ++k) values.push_back({j.rotationColumn[k], solved[k]});
    return values;
}

EditRegion dofCurveEdit(const Skeleton& skeleton, const SegmentCalibration& calibration, const Motion& motion,
                        DofId dof, std::size_t first, const double* valuesDeg, std::size_t count,
                        const double* currentAngles) {
    if (count == 0) throw Error("a curve over no frames");
    if (first + count > motion.frameCount())
        throw Error("frames " + std::to_string(first) + ".." + std::to_string(first + count - 1) +
                    " beyond the motion's " + std::to_string(motion.frameCount()));
    const int cj = channelJoint(calibration, dof.joint, dof.side);
    if (cj < 0)
        throw Error("no clinical angles for the " + std::string(toString(dof.side)) + " " +
                    std::string(toString(dof.joint)) + " (its joints were not found)");
    const Joint& j = skeleton.joint(cj);
    std::vector<ChannelSpan> spans(3);
    for (std::size_t k = 0; k < 3; ++k) {
        spans[k].column = j.rotationColumn[k];
        spans[k].values.resize(count);
    }
    const int column = angleColumn(dof.joint, dof.side, 0);
    for (std::size_t i = 0; i < count; ++i) {
        if (!std::isfinite(valuesDeg[i]))
            throw Error("the curve's value at frame " + std::to_string(first + i) + " is not a number");
        const double* current = currentAngles + i * kAngleColumnCount + column;
        glm::dvec3 desired(current[0], current[1], current[2]);
        desired[dof.slot] = valuesDeg[i];
        const std::array<double, 3> solved = solveRotationChannels(
            skeleton, calibration, motion.frame(first + i), dof.joint, dof.side, desired);
        for (std::size_t k = 0; k < 3; ++k) spans[k].values[i] = solved[k];
    }
    return spanEdit(first, count, std::move(spans));
}

}  // namespace kinema::core
