#include "core/SkeletonMetrics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/ForwardKinematics.h"
#include "core/Translate.h"

namespace kinema::core {

Bounds restPoseBounds(const Skeleton& skeleton) {
    Bounds b;
    if (skeleton.jointCount() == 0) return b;
    std::vector<glm::dvec3> positions(static_cast<std::size_t>(skeleton.jointCount()));
    std::vector<glm::dquat> rotations(positions.size());
    computeWorldPose(skeleton, nullptr, positions.data(), rotations.data());
    b.min = b.max = positions[0];
    for (const auto& p : positions) {
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    return b;
}

std::string toString(LengthUnit unit) {
    switch (unit) {
        case LengthUnit::Millimetres: return "millimetres";
        case LengthUnit::Centimetres: return "centimetres";
        case LengthUnit::Metres: return "metres";
        case LengthUnit::Inches: return "inches";
        case LengthUnit::CmuUnits: return "CMU units (1/0.45 inch)";
        case LengthUnit::Unknown: break;
    }
    return "unknown";
}

std::string unitName(LengthUnit unit) {
    switch (unit) {
        case LengthUnit::Millimetres:
            return core::translate("kinema::core::SkeletonMetrics", "millimetres");
        case LengthUnit::Centimetres:
            return core::translate("kinema::core::SkeletonMetrics", "centimetres");
        case LengthUnit::Metres:
            return core::translate("kinema::core::SkeletonMetrics", "metres");
        case LengthUnit::Inches:
            return core::translate("kinema::core::SkeletonMetrics", "inches");
        case LengthUnit::CmuUnits:
            return core::translate("kinema::core::SkeletonMetrics", "CMU units (1/0.45 inch)");
        case LengthUnit::Unknown:
            break;
    }
    return core::translate("kinema::core::SkeletonMetrics", "unknown");
}

HeightEstimate estimateHeight(const Skeleton& skeleton, const Motion& motion) {
    HeightEstimate e;
    const std::size_t n = motion.frameCount();
    bool fromMotion = false;
    if (n == 0 || skeleton.jointCount() == 0 || motion.channelCount() != static_cast<std::size_t>(skeleton.channelCount())) {
        const Bounds b = restPoseBounds(skeleton);
        const glm::dvec3 size = b.max - b.min;
        e.heightFileUnits =
            size.y >= 0.5 * std::max(size.x, size.z) ? size.y : std::max({size.x, size.y, size.z});
    } else {
        fromMotion = true;
        const std::size_t count = std::min<std::size_t>(n, 256);
        std::vector<glm::dvec3> positions(static_cast<std::size_t>(skeleton.jointCount()));
        std::vector<glm::dquat> rotations(positions.size());
        std::array<std::vector<double>, 3> extents;
        for (std::size_t i = 0; i < count; ++i) {
            const std::size_t f = count == 1 ? 0 : i * (n - 1) / (count - 1);
            computeWorldPose(skeleton, motion.frame(f), positions.data(), rotations.data());
            glm::dvec3 lo = positions[0], hi = positions[0];
            for (const auto& p : positions) {
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
            for (int k = 0; k < 3; ++k) extents[static_cast<std::size_t>(k)].push_back(hi[k] - lo[k]);
        }
        auto quantile = [](std::vector<double> v, double q) {
            const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
            std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
            return v[k];
        };
        std::size_t up = 0;
        double best = -1.0;
        for (std::size_t k = 0; k < 3; ++k)
            if (const double m = quantile(extents[k], 0.5); m > best) best = m, up = k;
        e.heightFileUnits = quantile(extents[up], 0.9);
    }
    // Adult and child heights span about 1.0-2.1 m: pick the unit that puts the figure there.
    struct Candidate { LengthUnit unit; double metres; };
    // CMU's ASF skeletons (and the cgspeed BVH made from them) use 1/0.45 inch (5.64 cm).
    const std::array<Candidate, 5> candidates = {{{LengthUnit::Metres, 1.0},
                                                  {LengthUnit::Centimetres, 0.01},
                                                  {LengthUnit::Millimetres, 0.001},
                                                  {LengthUnit::Inches, 0.0254},
                                                  {LengthUnit::CmuUnits, 0.0254 / 0.45}}};
    double best = 1e300;
    for (const auto& c : candidates) {
        const double metres = e.heightFileUnits * c.metres;
        const double score = std::abs(std::log(metres / 1.6));
        if (metres > 0.5 && metres < 2.6 && score < best) {
            best = score;
            e.unit = c.unit;
            e.metresPerUnit = c.metres;
        }
    }
    char height[64], metres[64];
    std::snprintf(height, sizeof height, "%.4g", e.heightFileUnits);
    std::snprintf(metres, sizeof metres, "%.2f", e.heightFileUnits * e.metresPerUnit);
    const std::string source =
        fromMotion ? core::translate("kinema::core::SkeletonMetrics", "standing height in the motion")
                   : core::translate("kinema::core::SkeletonMetrics", "rest height");
    if (e.unit == LengthUnit::Unknown)
        e.explanation = core::format(core::translate("kinema::core::SkeletonMetrics",
                                                     "%1 %2 units: no common unit gives a human height"),
                                     {source, height});
    else
        e.explanation =
            core::format(core::translate("kinema::core::SkeletonMetrics", "%1 %2 units: probably %3 (%4 m)"),
                         {source, height, unitName(e.unit), metres});
    return e;
}

double nearestCommonFrameRate(double frameTimeSeconds) {
    if (!(frameTimeSeconds > 0.0)) return 0.0;
    const double rate = 1.0 / frameTimeSeconds;
    static constexpr std::array<double, 20> kRates = {10, 12, 15, 24, 25, 30, 48, 50, 60, 72, 90,
                                                      100, 120, 125, 150, 200, 240, 250, 360, 480};
    for (double r : kRates)
        if (std::abs(rate - r) <= 0.005 * r) return r;
    // 23.976 and friends.
    for (double r : {23.976, 29.97, 59.94, 119.88})
        if (std::abs(rate - r) <= 0.0005 * r) return r;
    return rate;
}

}  // namespace kinema::core
