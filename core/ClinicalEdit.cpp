#include "core/ClinicalEdit.h"

#include <cmath>
#include <string>

#include "core/Error.h"
#include "core/Translate.h"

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
    if (count == 0) throw Error(core::translate("kinema::core::ClinicalEdit", "a curve over no frames"));
    if (first + count > motion.frameCount())
        throw Error(core::format(
            core::translate("kinema::core::ClinicalEdit", "frames %1..%2 beyond the motion's %3"),
            {std::to_string(first), std::to_string(first + count - 1), std::to_string(motion.frameCount())}));
    const int cj = channelJoint(calibration, dof.joint, dof.side);
    if (cj < 0)
        throw Error(core::format(core::translate("kinema::core::ClinicalEdit",
                                                 "no clinical angles for the %1 (its joints were not found)"),
                                 {std::string(toString(dof.side)) + " " + std::string(toString(dof.joint))}));
    const Joint& j = skeleton.joint(cj);
    std::vector<ChannelSpan> spans(3);
    for (std::size_t k = 0; k < 3; ++k) {
        spans[k].column = j.rotationColumn[k];
        spans[k].values.resize(count);
    }
    const int column = angleColumn(dof.joint, dof.side, 0);
    for (std::size_t i = 0; i < count; ++i) {
        if (!std::isfinite(valuesDeg[i]))
            throw Error(core::format(core::translate("kinema::core::ClinicalEdit",
                                                     "the curve's value at frame %1 is not a number"),
                                     {std::to_string(first + i)}));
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
