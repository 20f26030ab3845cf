#include "core/NormSet.h"

#include "core/Error.h"
#include "core/Translate.h"

namespace kinema::core {

NormLimit NormSet::effectiveLimit(ClinicalJoint joint, int slot) const {
    NormLimit l = limit(joint, slot);
    if (l.isZero()) {
        l.minDeg = -zeroToleranceDeg;
        l.maxDeg = zeroToleranceDeg;
    }
    return l;
}

void NormSet::validate() const {
    if (zeroToleranceDeg < 0.0)
        throw Error(core::format(
            core::translate("kinema::core::NormSet", "norm set %1: zero_tolerance_deg is negative"), {id}));
    for (ClinicalJoint j : kAllClinicalJoints)
        for (int k = 0; k < 3; ++k) {
            const NormLimit& l = limit(j, k);
            if (l.minDeg && l.maxDeg && *l.minDeg > *l.maxDeg)
                throw Error(
                    core::format(core::translate("kinema::core::NormSet", "norm set %1: %2: min %3 > max %4"),
                                 {id, "limits." + std::string(toString(j)) + "." + std::string(dofName(j, k)),
                                  std::to_string(*l.minDeg), std::to_string(*l.maxDeg)}));
        }
}

NormSet gaitBandNormSet(std::shared_ptr<const GaitBandSet> bands) {
    NormSet n;
    n.id = bands->id;
    n.name = "Gait: " + bands->name;
    n.citation = bands->citation;
    n.notes = "Each frame of a gait cycle is judged against the band's mean +- 2 SD at that percent of the "
              "cycle (the band nearest to the walking speed); frames outside the cycles are not judged.";
    n.zeroToleranceDeg = 0.0;
    n.gaitBands = std::move(bands);
    return n;
}

}  // namespace kinema::core
