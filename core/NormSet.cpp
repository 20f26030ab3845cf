#include "core/NormSet.h"

#include "core/Error.h"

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
    if (zeroToleranceDeg < 0.0) throw Error("norm set " + id + ": zero_tolerance_deg is negative");
    for (ClinicalJoint j : kAllClinicalJoints)
        for (int k = 0; k < 3; ++k) {
            const NormLimit& l = limit(j, k);
            if (l.minDeg && l.maxDeg && *l.minDeg > *l.maxDeg)
                throw Error("norm set " + id + ": limits." + std::string(toString(j)) + "." +
                            std::string(dofName(j, k)) + ": min " + std::to_string(*l.minDeg) + " > max " +
                            std::to_string(*l.maxDeg));
        }
}

}  // namespace kinema::core
