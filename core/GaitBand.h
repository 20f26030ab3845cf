#pragma once
// Normative gait bands: mean and SD at each percent of the gait cycle for each gait variable, with the
// population, walking speed, conventions and citation (docs/file-formats.md, "Gait bands"). Read by
// io/GaitBandFile.h; the Schwartz 2008 bands ship in resources/gait/.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/Gait.h"

namespace kinema::core {

/// One variable's band: mean and SD at kCyclePoints points (0..100 %), resampled from the source's own
/// points (which are kept in `sourcePoints`, e.g. 51 for 2 % steps).
struct GaitBandCurve {
    CycleCurve mean{}, sd{};
    int sourcePoints = 0;
};

/// A band for one population at one walking speed.
struct GaitBand {
    std::string id;          ///< e.g. "schwartz2008-free"
    std::string name;        ///< e.g. "Schwartz 2008, free speed"
    std::string population;  ///< who was measured
    std::string speed;       ///< e.g. "Free"
    /// Typical walking speed of the band (m/s, dimensionless speed x sqrt(g * leg length) when the source
    /// gives it that way); nullopt when the source does not say.
    std::optional<double> speedMetresPerSecond;
    /// The source's dimensionless speed v / sqrt(g * leg length) (Hof 1996), when it gives one.
    std::optional<double> speedDimensionless;
    std::string citation, licence, conventions;
    std::array<std::optional<GaitBandCurve>, kGaitVariableCount> curves{};  ///< same for both sides
    const GaitBandCurve* curve(GaitVariable v) const {
        const auto& c = curves[static_cast<std::size_t>(v)];
        return c ? &*c : nullptr;
    }
};

/// A family of bands at several speeds (one file).
struct GaitBandSet {
    std::string id, name, citation, licence, population;
    std::string conventions;  ///< signs and names of the curves (Kinema's Plug-in Gait signs, docs/gait.md)
    std::string source;       ///< where the numbers come from and what was changed (attribution)
    std::vector<GaitBand> bands;  ///< slowest first
    /// The band whose speed is nearest to `metresPerSecond` (the "Free" band, or the first, when speeds are
    /// unknown). Null when empty.
    const GaitBand* nearest(std::optional<double> metresPerSecond) const;
    /// The same, also using the bands' dimensionless speeds (converted with `legLengthMetres`: v =
    /// speedDimensionless * sqrt(9.81 * legLengthMetres)) where a band has no speed in m/s.
    const GaitBand* nearest(std::optional<double> metresPerSecond,
                            std::optional<double> legLengthMetres) const;
    /// The band with this id or speed label (case-insensitive); null when none.
    const GaitBand* find(const std::string& idOrSpeed) const;
};

/// Standard gravity used to turn dimensionless speeds into m/s.
inline constexpr double kGravityMetresPerSecond2 = 9.81;

/// Resamples a curve given at `percent` (strictly increasing, from 0 to 100) to kCyclePoints points
/// (0, 1, ..., 100 %) by linear interpolation; an input point at a whole percent is kept exactly.
CycleCurve resampleToCycle(const std::vector<double>& percent, const std::vector<double>& values);

/// A curve's value at `percent` (0..100, clamped), linearly interpolated between the 1 % points.
double cycleValueAt(const CycleCurve& curve, double percent);

/// Builds a band from its own cycles (mean and sample SD of `cycles` per variable, pooled over whatever the
/// caller puts in: e.g. both sides of a lab's healthy subjects, or a test); a variable without cycles gets no
/// curve. The SD of a single cycle is 0. `name` and `speed` stay empty, sourcePoints = kCyclePoints.
GaitBand bandFromCycles(const std::string& id,
                        const std::array<std::vector<CycleCurve>, kGaitVariableCount>& cycles);

}  // namespace kinema::core
