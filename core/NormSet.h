#pragma once
// Range-of-motion norm sets: normal minimum and maximum of each clinical DOF, in Kinema's signs
// (docs/angles.md), the same for both sides. Loaded from JSON by io/NormSetFile.h.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/ClinicalAngles.h"
#include "core/GaitBand.h"

namespace kinema::core {

/// Normal range of one DOF, degrees. An absent bound (a "–" in the source) is not checked.
struct NormLimit {
    std::optional<double> minDeg;  ///< most negative normal value (e.g. hip extension 40 -> -40)
    std::optional<double> maxDeg;  ///< most positive normal value (e.g. hip flexion 120)
    bool empty() const { return !minDeg && !maxDeg; }
    /// A "no motion expected" (0, 0) entry.
    bool isZero() const { return minDeg && maxDeg && *minDeg == 0.0 && *maxDeg == 0.0; }
};

/// One entry of a source table as printed, in the source's own signs (kept so reports can show it).
struct PublishedNormValue {
    std::string joint;                          ///< e.g. "knee"
    std::string column;                         ///< e.g. "sagittal"
    std::vector<std::optional<double>> values;  ///< as printed, e.g. (max, min) = (10, -145)
};

/// A named norm set with its citation.
class NormSet {
public:
    std::string id;        ///< short name used on the command line, e.g. "zhao2012"
    std::string name;      ///< e.g. "Zhao 2012 (source paper)"
    std::string citation;  ///< the source
    std::string notes;     ///< how the source was mapped to Kinema's signs
    /// Tolerance (degrees) around "no motion expected" (0, 0) entries; shown wherever results are shown.
    double zeroToleranceDeg = 5.0;
    std::string publishedColumns;  ///< what the published values mean, e.g. "(max, min), paper's signs"
    std::vector<PublishedNormValue> published;  ///< the source table as printed (may be empty)
    /// Set for a gait norm: the walk is judged against these normative gait bands (the band nearest to the
    /// walking speed; mean +- 2 SD at each percent of the gait cycle) instead of ranges of motion, and the
    /// limits are empty (core/GaitDeviation.h).
    std::shared_ptr<const GaitBandSet> gaitBands;
    bool judgesAgainstGaitBand() const { return gaitBands != nullptr; }

    const NormLimit& limit(ClinicalJoint joint, int slot) const { return m_limits[index(joint, slot)]; }
    void setLimit(ClinicalJoint joint, int slot, NormLimit limit) { m_limits[index(joint, slot)] = limit; }
    /// Bounds used for flagging: the limit, widened by zeroToleranceDeg for a (0, 0) entry.
    NormLimit effectiveLimit(ClinicalJoint joint, int slot) const;

    /// Throws kinema::Error naming the DOF when a min exceeds its max or the tolerance is negative.
    void validate() const;

private:
    static std::size_t index(ClinicalJoint joint, int slot) {
        return static_cast<std::size_t>(joint) * 3 + static_cast<std::size_t>(slot);
    }
    std::array<NormLimit, kClinicalJointCount * 3> m_limits{};
};

/// The gait norm of a band set: id and citation the set's, named "Gait: <set name>".
NormSet gaitBandNormSet(std::shared_ptr<const GaitBandSet> bands);

}  // namespace kinema::core
