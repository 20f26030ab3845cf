#include "core/MotionFit.h"

#include <algorithm>
#include <cmath>

#include "core/CurveFit.h"
#include "core/Error.h"
#include "core/Translate.h"

namespace kinema::core {

CurveSet fitClinicalAngles(const ClinicalAngleSeries& series, const MotionFitOptions& options) {
    if (!(std::isfinite(options.toleranceDeg) && options.toleranceDeg > 0.0))
        throw Error(core::translate("kinema::core::MotionFit",
                                    "fit: the tolerance must be a positive number of degrees"));
    const std::size_t first = options.firstFrame;
    const std::size_t last = std::min(options.lastFrame, series.frameCount());
    const std::size_t minFrames = options.gaitCycle ? 3 : 2;
    if (last <= first || last - first < minFrames)
        throw Error(core::format(
            core::translate("kinema::core::MotionFit", "fit: frames %1..%2 of %3 hold fewer than %4 frames"),
            {std::to_string(first), std::to_string(last), std::to_string(series.frameCount()),
             std::to_string(minFrames)}));
    std::vector<int> columns = options.columns;
    if (columns.empty())
        for (int c = 0; c < kAngleColumnCount; ++c) columns.push_back(c);
    for (int c : columns)
        if (c < 0 || c >= kAngleColumnCount)
            throw Error(
                core::format(core::translate("kinema::core::MotionFit", "fit: angle column %1 out of range"),
                             {std::to_string(c)}));

    const TimeBase base = options.gaitCycle ? TimeBase::GaitCyclePercent : TimeBase::ClipSeconds;
    const std::size_t n = last - first;
    std::vector<double> times(n), values(n);
    for (std::size_t i = 0; i < n; ++i)
        times[i] = options.gaitCycle ? kCyclePercent * static_cast<double>(i) / static_cast<double>(n)
                                     : static_cast<double>(first + i) * series.frameTimeSeconds();
    FitOptions fit;
    fit.toleranceDeg = options.toleranceDeg;
    fit.eventTimes = options.eventTimes;
    fit.keysAtExtrema = options.keysAtExtrema;
    fit.maxKeys = std::max<std::size_t>(fit.maxKeys, n / 2);  // long noisy clips need more than 200

    CurveSet set(base);
    set.setDescription(options.sourceFile.empty() ? "fitted clinical angles"
                                                  : "clinical angles fitted from " + options.sourceFile);
    for (int c : columns) {
        const DofId d = dofOfColumn(c);
        if (!series.available(d.joint, d.side)) continue;
        bool finite = true;
        for (std::size_t i = 0; i < n; ++i) {
            values[i] = series.value(first + i, c);
            finite = finite && std::isfinite(values[i]);
        }
        if (!finite) continue;
        FitResult r = fitCurve(times, values, base, fit);
        CurveEntry e;
        e.joint = std::string(toString(d.joint));
        e.side = std::string(toString(d.side));
        e.dof = std::string(dofName(d.joint, d.slot));
        e.curve = std::move(r.curve);
        e.origin.kind = CurveOrigin::Kind::Fitted;
        e.origin.sourceFile = options.sourceFile;
        e.origin.toleranceDeg = options.toleranceDeg;
        e.fit = r.statistics;
        set.set(std::move(e));
    }
    return set;
}

}  // namespace kinema::core
