#include "core/GaitCycles.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/GaitEventsDetail.h"

namespace kinema::core {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool overlaps(const GaitSpan& s, double first, double last) {
    return static_cast<double>(s.first) <= last && static_cast<double>(s.last) > first;
}

}  // namespace

std::vector<GaitCycle> cyclesFromEvents(const std::vector<GaitEvent>& events, const std::vector<GaitSpan>& excluded) {
    std::vector<GaitEvent> sorted = events;
    std::stable_sort(sorted.begin(), sorted.end(), [](const GaitEvent& a, const GaitEvent& b) { return a.frame < b.frame; });
    std::vector<GaitCycle> cycles;
    for (Side side : kBothSides) {
        std::vector<std::size_t> strikes;
        for (std::size_t i = 0; i < sorted.size(); ++i)
            if (sorted[i].side == side && sorted[i].kind == GaitEventKind::FootStrike) strikes.push_back(i);
        for (std::size_t k = 1; k < strikes.size(); ++k) {
            const GaitEvent& a = sorted[strikes[k - 1]];
            const GaitEvent& b = sorted[strikes[k]];
            if (!(b.frame > a.frame)) continue;
            GaitCycle c;
            c.side = side;
            c.start = a.frame;
            c.end = b.frame;
            c.confidence = std::min(a.confidence, b.confidence);
            int offs = 0;
            for (std::size_t i = strikes[k - 1] + 1; i < strikes[k]; ++i) {
                const GaitEvent& e = sorted[i];
                if (e.side == side && e.kind == GaitEventKind::FootOff) {
                    ++offs;
                    c.footOff = e.frame;
                    c.confidence = std::min(c.confidence, e.confidence);
                } else if (e.side != side && e.kind == GaitEventKind::FootOff && !c.oppositeFootOff) {
                    c.oppositeFootOff = e.frame;
                } else if (e.side != side && e.kind == GaitEventKind::FootStrike && !c.oppositeFootStrike) {
                    c.oppositeFootStrike = e.frame;
                }
            }
            if (offs != 1) continue;
            if (std::any_of(excluded.begin(), excluded.end(), [&](const GaitSpan& s) { return overlaps(s, c.start, c.end); }))
                continue;
            cycles.push_back(c);
        }
    }
    std::sort(cycles.begin(), cycles.end(), [](const GaitCycle& a, const GaitCycle& b) {
        return a.start != b.start ? a.start < b.start : a.side < b.side;
    });
    return cycles;
}

CycleCurve normaliseCycle(const double* values, std::size_t stride, std::size_t frameCount, const GaitCycle& cycle) {
    CycleCurve out;
    for (int p = 0; p < kCyclePoints; ++p) {
        const double f = cycle.start + (cycle.end - cycle.start) * static_cast<double>(p) / (kCyclePoints - 1);
        if (!(f >= 0.0) || f > static_cast<double>(frameCount - 1) || frameCount == 0) {
            out[static_cast<std::size_t>(p)] = kNaN;
            continue;
        }
        const auto i = static_cast<std::size_t>(std::floor(f));
        const double t = f - static_cast<double>(i);
        const double a = values[i * stride];
        out[static_cast<std::size_t>(p)] = t == 0.0 || i + 1 >= frameCount ? a : a + t * (values[(i + 1) * stride] - a);
    }
    return out;
}

CycleStatistics cycleStatistics(const std::vector<CycleCurve>& cycles) {
    CycleStatistics s;
    s.count = cycles.size();
    for (std::size_t p = 0; p < kCyclePoints; ++p) {
        if (cycles.empty()) {
            s.mean[p] = s.sd[p] = kNaN;
            continue;
        }
        double sum = 0.0;
        for (const CycleCurve& c : cycles) sum += c[p];
        const double mean = sum / static_cast<double>(cycles.size());
        double sq = 0.0;
        for (const CycleCurve& c : cycles) sq += (c[p] - mean) * (c[p] - mean);
        s.mean[p] = mean;
        s.sd[p] = cycles.size() > 1 ? std::sqrt(sq / static_cast<double>(cycles.size() - 1)) : 0.0;
    }
    return s;
}

double GaitParameter::symmetryIndexPct() const {
    const double mean = 0.5 * (left + right);
    if (!std::isfinite(left) || !std::isfinite(right) || mean == 0.0) return kNaN;
    return 100.0 * (left - right) / mean;
}

namespace {

// Per-cycle values of one parameter, gathered by side.
struct Values {
    std::vector<double> side[2];
    void add(Side s, double v) {
        if (std::isfinite(v)) side[static_cast<std::size_t>(s)].push_back(v);
    }
};

double meanOf(const std::vector<double>& v) {
    if (v.empty()) return kNaN;
    double sum = 0.0;
    for (double x : v) sum += x;
    return sum / static_cast<double>(v.size());
}

GaitParameter parameter(const char* id, const char* label, const char* unit, const Values& v) {
    GaitParameter p;
    p.id = id;
    p.label = label;
    p.unit = unit;
    p.left = meanOf(v.side[0]);
    p.right = meanOf(v.side[1]);
    std::vector<double> all = v.side[0];
    all.insert(all.end(), v.side[1].begin(), v.side[1].end());
    p.both = meanOf(all);
    return p;
}

}  // namespace

std::vector<GaitParameter> spatioTemporalParameters(const Skeleton& skeleton, const PoseCache& poses,
                                                    const SegmentCalibration& calibration,
                                                    const std::vector<GaitCycle>& cycles, double frameTimeSeconds,
                                                    double metresPerUnit) {
    const detail::GaitJoints joints = detail::gaitJoints(skeleton, calibration);
    const glm::dvec3 up = detail::worldUp(calibration);
    const std::size_t n = poses.frameCount();
    const bool feet = joints.hasFeet() && joints.pelvis >= 0 && poses.jointCount() == skeleton.jointCount() && n > 0;
    const double dt = frameTimeSeconds;
    Values cadence, strideTime, stepTime, strideLength, stepLength, speed, stance, swing, single, dbl, width, off;
    // A foot's position at a fractional frame (linear between frames), horizontal part only.
    const auto at = [&](int joint, double frame) {
        const double f = std::clamp(frame, 0.0, static_cast<double>(n - 1));
        const auto i = static_cast<std::size_t>(std::floor(f));
        const std::size_t j = std::min(n - 1, i + 1);
        const glm::dvec3 p = glm::mix(poses.position(i, joint), poses.position(j, joint), f - static_cast<double>(i));
        return p - glm::dot(p, up) * up;
    };
    for (const GaitCycle& c : cycles) {
        const Side s = c.side;
        const double T = (c.end - c.start) * dt;
        if (!(T > 0.0)) continue;
        strideTime.add(s, T);
        cadence.add(s, 120.0 / T);
        stance.add(s, c.footOffPercent());
        swing.add(s, 100.0 - c.footOffPercent());
        off.add(s, c.footOffPercent());
        if (c.oppositeFootOff && c.oppositeFootStrike) {
            single.add(s, c.percentOf(*c.oppositeFootStrike) - c.percentOf(*c.oppositeFootOff));
            dbl.add(s, c.percentOf(*c.oppositeFootOff) + (c.footOffPercent() - c.percentOf(*c.oppositeFootStrike)));
        }
        if (c.oppositeFootStrike) stepTime.add(s, (c.end - *c.oppositeFootStrike) * dt);
        if (!feet || !(metresPerUnit > 0.0)) continue;
        const int ankle = joints.ankle[static_cast<std::size_t>(s)];
        const int other = joints.ankle[1 - static_cast<std::size_t>(s)];
        glm::dvec3 forward = at(joints.pelvis, c.end) - at(joints.pelvis, c.start);
        if (glm::length(forward) <= 0.0) continue;
        forward = glm::normalize(forward);
        const glm::dvec3 lateral = glm::normalize(glm::cross(forward, up));
        const double strideUnits = glm::dot(at(ankle, c.end) - at(ankle, c.start), forward);
        strideLength.add(s, strideUnits * metresPerUnit);
        speed.add(s, strideUnits * metresPerUnit / T);
        // At this foot's strike that ends the cycle the other foot stands: step length and width between them.
        const glm::dvec3 apart = at(ankle, c.end) - at(other, c.end);
        stepLength.add(s, glm::dot(apart, forward) * metresPerUnit);
        width.add(s, std::abs(glm::dot(apart, lateral)) * metresPerUnit);
    }
    return {parameter("cadence", "Cadence", "steps/min", cadence),
            parameter("stride_time", "Stride time", "s", strideTime),
            parameter("step_time", "Step time", "s", stepTime),
            parameter("stride_length", "Stride length", "m", strideLength),
            parameter("step_length", "Step length", "m", stepLength),
            parameter("walking_speed", "Walking speed", "m/s", speed),
            parameter("stance", "Stance", "%", stance),
            parameter("swing", "Swing", "%", swing),
            parameter("single_support", "Single support", "%", single),
            parameter("double_support", "Double support", "%", dbl),
            parameter("step_width", "Step width", "m", width),
            parameter("foot_off", "Foot off", "%", off)};
}

}  // namespace kinema::core
