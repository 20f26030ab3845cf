#include "core/GaitBand.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "core/Error.h"
#include "core/Translate.h"

namespace kinema::core {
namespace {

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

const GaitBand* freeOrFirst(const std::vector<GaitBand>& bands) {
    for (const GaitBand& b : bands)
        if (lower(b.speed) == "free") return &b;
    return bands.empty() ? nullptr : &bands.front();
}

}  // namespace

const GaitBand* GaitBandSet::nearest(std::optional<double> metresPerSecond) const {
    return nearest(metresPerSecond, std::nullopt);
}

const GaitBand* GaitBandSet::nearest(std::optional<double> metresPerSecond,
                                     std::optional<double> legLengthMetres) const {
    if (bands.empty()) return nullptr;
    if (!metresPerSecond || !std::isfinite(*metresPerSecond)) return freeOrFirst(bands);
    const GaitBand* best = nullptr;
    double bestDiff = std::numeric_limits<double>::infinity();
    for (const GaitBand& b : bands) {
        std::optional<double> v = b.speedMetresPerSecond;
        if (!v && b.speedDimensionless && legLengthMetres && *legLengthMetres > 0.0)
            v = *b.speedDimensionless * std::sqrt(kGravityMetresPerSecond2 * *legLengthMetres);
        if (!v) continue;
        const double d = std::abs(*v - *metresPerSecond);
        if (d < bestDiff) bestDiff = d, best = &b;
    }
    return best ? best : freeOrFirst(bands);
}

const GaitBand* GaitBandSet::find(const std::string& idOrSpeed) const {
    const std::string key = lower(idOrSpeed);
    for (const GaitBand& b : bands)
        if (lower(b.id) == key || lower(b.speed) == key) return &b;
    return nullptr;
}

CycleCurve resampleToCycle(const std::vector<double>& percent, const std::vector<double>& values) {
    if (percent.size() != values.size() || percent.size() < 2 || percent.front() != 0.0 ||
        percent.back() != 100.0)
        throw Error(
            core::translate("kinema::core::GaitBand",
                            "a band curve needs at least two points from 0 to 100 % with one value each"));
    for (std::size_t i = 1; i < percent.size(); ++i)
        if (!(percent[i] > percent[i - 1]))
            throw Error(core::translate("kinema::core::GaitBand", "a band curve's percents must increase"));
    CycleCurve out{};
    std::size_t k = 0;
    for (int p = 0; p < kCyclePoints; ++p) {
        const double x = static_cast<double>(p);
        while (k + 2 < percent.size() && percent[k + 1] <= x) ++k;
        const double t = (x - percent[k]) / (percent[k + 1] - percent[k]);
        out[static_cast<std::size_t>(p)] = t == 0.0   ? values[k]
                                           : t == 1.0 ? values[k + 1]
                                                      : values[k] + t * (values[k + 1] - values[k]);
    }
    return out;
}

double cycleValueAt(const CycleCurve& curve, double percent) {
    const double p = std::clamp(percent, 0.0, 100.0);
    const auto i = static_cast<std::size_t>(std::min(99.0, std::floor(p)));
    const double t = p - static_cast<double>(i);
    return t == 0.0 ? curve[i] : curve[i] + t * (curve[i + 1] - curve[i]);
}

GaitBand bandFromCycles(const std::string& id,
                        const std::array<std::vector<CycleCurve>, kGaitVariableCount>& cycles) {
    GaitBand band;
    band.id = id;
    for (std::size_t v = 0; v < cycles.size(); ++v) {
        const std::vector<CycleCurve>& curves = cycles[v];
        if (curves.empty()) continue;
        GaitBandCurve c;
        c.sourcePoints = kCyclePoints;
        const double n = static_cast<double>(curves.size());
        for (std::size_t p = 0; p < static_cast<std::size_t>(kCyclePoints); ++p) {
            double sum = 0.0;
            for (const CycleCurve& curve : curves) sum += curve[p];
            const double mean = sum / n;
            double ss = 0.0;
            for (const CycleCurve& curve : curves) ss += (curve[p] - mean) * (curve[p] - mean);
            c.mean[p] = mean;
            c.sd[p] = curves.size() > 1 ? std::sqrt(ss / (n - 1.0)) : 0.0;
        }
        band.curves[v] = c;
    }
    return band;
}

}  // namespace kinema::core
