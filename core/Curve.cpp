#include "core/Curve.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/Bezier.h"
#include "core/Error.h"
#include "core/Translate.h"

namespace kinema::core {

namespace {

double slopeOf(const HandleOffset& h) {
    return h.dx != 0.0 ? h.dy / h.dx : 0.0;
}

bool isAutomatic(HandleType type) {
    return type == HandleType::AutoClamped || type == HandleType::Auto || type == HandleType::Vector ||
           type == HandleType::Flat;
}

std::string keyLabel(std::size_t index, const Key& key) {
    return core::format(core::translate("kinema::core::Curve", "key %1 (id %2)"),
                        {std::to_string(index), std::to_string(key.id)});
}

}  // namespace

Curve::Curve(TimeBase timeBase, std::vector<Key> keys, HandleMode mode)
    : m_timeBase(timeBase), m_mode(mode), m_keys(std::move(keys)) {
    validateAndAssignIds();
    computeHandles();
    if (m_mode == HandleMode::Weighted) repairMonotonicity();
    buildSegments();
}

void Curve::validateAndAssignIds() {
    std::set<std::uint32_t> ids;
    for (std::size_t i = 0; i < m_keys.size(); ++i) {
        const Key& k = m_keys[i];
        if (!std::isfinite(k.time) || !std::isfinite(k.value) || !std::isfinite(k.in.dx) ||
            !std::isfinite(k.in.dy) || !std::isfinite(k.out.dx) || !std::isfinite(k.out.dy)) {
            throw Error(core::format(
                core::translate("kinema::core::Curve", "curve %1: time, value and handles must be finite"),
                {keyLabel(i, k)}));
        }
        if (periodic() && (k.time < 0.0 || k.time >= kCyclePercent)) {
            throw Error(
                core::format(core::translate("kinema::core::Curve",
                                             "curve %1: time %2 is outside the gait cycle [0, 100) %"),
                             {keyLabel(i, k), std::to_string(k.time)}));
        }
        if (i > 0 && !(k.time > m_keys[i - 1].time)) {
            throw Error(core::format(
                core::translate("kinema::core::Curve", "curve %1: key times must be strictly increasing"),
                {keyLabel(i, k)}));
        }
        if (k.id != 0 && !ids.insert(k.id).second) {
            throw Error(core::format(core::translate("kinema::core::Curve", "curve %1: duplicate key id"),
                                     {keyLabel(i, k)}));
        }
    }
    std::uint32_t next = ids.empty() ? 1 : *ids.rbegin() + 1;
    for (Key& k : m_keys) {
        if (k.id == 0) k.id = next++;
    }
}

void Curve::computeHandles() {
    const std::size_t n = m_keys.size();
    const bool wrap = periodic();
    for (std::size_t i = 0; i < n; ++i) {
        Key& k = m_keys[i];
        const bool hasPrev = i > 0 || (wrap && n > 0);
        const bool hasNext = i + 1 < n || (wrap && n > 0);
        const double xp = i > 0 ? m_keys[i - 1].time : m_keys[n - 1].time - kCyclePercent;
        const double yp = i > 0 ? m_keys[i - 1].value : m_keys[n - 1].value;
        const double xn = i + 1 < n ? m_keys[i + 1].time : m_keys[0].time + kCyclePercent;
        const double yn = i + 1 < n ? m_keys[i + 1].value : m_keys[0].value;
        const double dIn = hasPrev ? k.time - xp : 0.0;
        const double dOut = hasNext ? xn - k.time : 0.0;
        const double lenIn = hasPrev ? dIn / 3.0 : (hasNext ? dOut / 3.0 : 1.0);
        const double lenOut = hasNext ? dOut / 3.0 : lenIn;
        const double secIn = hasPrev ? (k.value - yp) / dIn : 0.0;
        const double secOut = hasNext ? (yn - k.value) / dOut : 0.0;

        double mIn = 0.0;
        double mOut = 0.0;
        switch (k.handleType) {
            case HandleType::Auto:
                mIn = hasPrev && hasNext ? (yn - yp) / (xn - xp) : (hasPrev ? secIn : secOut);
                mOut = mIn;
                break;
            case HandleType::AutoClamped:
                if (hasPrev && hasNext && secIn * secOut > 0.0) {
                    const double centred = (yn - yp) / (xn - xp);
                    const double limit = 3.0 * std::min(std::abs(secIn), std::abs(secOut));
                    mIn = std::copysign(std::min(std::abs(centred), limit), centred);
                }
                mOut = mIn;
                break;
            case HandleType::Vector:
                mIn = hasPrev ? secIn : secOut;
                mOut = hasNext ? secOut : secIn;
                break;
            case HandleType::Flat:
            case HandleType::Aligned:
            case HandleType::Free:
                break;
        }
        if (isAutomatic(k.handleType)) {
            k.in = {-lenIn, -mIn * lenIn + 0.0};  // + 0.0 turns −0 into 0
            k.out = {lenOut, mOut * lenOut};
            continue;
        }
        if (m_mode == HandleMode::Hermite) {
            double sIn = slopeOf(k.in);
            const double sOut = slopeOf(k.out);
            const bool misaligned = std::abs(sIn - sOut) > 1e-12 * std::max(1.0, std::abs(sOut));
            if (k.handleType == HandleType::Aligned && misaligned) sIn = sOut;
            if (k.in.dx != -lenIn || (k.handleType == HandleType::Aligned && misaligned)) {
                k.in = {-lenIn, -sIn * lenIn + 0.0};
            }
            if (k.out.dx != lenOut) k.out = {lenOut, sOut * lenOut};
            continue;
        }
        if (k.in.dx > 0.0) {
            m_repairs.push_back(
                core::format(core::translate("kinema::core::Curve",
                                             "%1: incoming handle pointed forward in time; clamped"),
                             {keyLabel(i, k)}));
            k.in.dx = 0.0;
        }
        if (k.out.dx < 0.0) {
            m_repairs.push_back(
                core::format(core::translate("kinema::core::Curve",
                                             "%1: outgoing handle pointed backward in time; clamped"),
                             {keyLabel(i, k)}));
            k.out.dx = 0.0;
        }
        if (k.handleType == HandleType::Aligned) {
            const double lenOutH = std::hypot(k.out.dx, k.out.dy);
            const double lenInH = std::hypot(k.in.dx, k.in.dy);
            const double cross = k.in.dx * k.out.dy - k.in.dy * k.out.dx;
            const double dot = k.in.dx * k.out.dx + k.in.dy * k.out.dy;
            if (lenOutH > 0.0 && lenInH > 0.0 && (std::abs(cross) > 1e-12 * lenOutH * lenInH || dot > 0.0)) {
                k.in = {-k.out.dx / lenOutH * lenInH, -k.out.dy / lenOutH * lenInH};
            }
        }
    }
}

void Curve::repairMonotonicity() {
    const std::size_t n = m_keys.size();
    const std::size_t segments = periodic() ? n : (n > 0 ? n - 1 : 0);
    for (std::size_t i = 0; i < segments; ++i) {
        Key& k = m_keys[i];
        Key& next = m_keys[(i + 1) % n];
        if (k.interpolation != Interpolation::Cubic) continue;
        const double x3 = i + 1 < n ? next.time : next.time + kCyclePercent;
        const double delta = x3 - k.time;
        const double a = k.out.dx / delta;
        const double c = -next.in.dx / delta;
        const double f = monotonicRepairFactor(a, c);
        if (f < 1.0) {
            k.out.dx *= f;
            k.out.dy *= f;
            next.in.dx *= f;
            next.in.dy *= f;
            m_repairs.push_back(core::format(
                core::translate(
                    "kinema::core::Curve",
                    "segment %1 → %2: handles shortened by factor %3 so that time never runs backwards"),
                {keyLabel(i, k), keyLabel((i + 1) % n, next), std::to_string(f)}));
        }
    }
}

void Curve::buildSegments() {
    m_segments.clear();
    const std::size_t n = m_keys.size();
    const std::size_t count = periodic() ? n : (n > 0 ? n - 1 : 0);
    m_segments.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        const Key& k = m_keys[i];
        const Key& next = m_keys[(i + 1) % n];
        Segment s;
        s.x0 = k.time;
        s.x3 = i + 1 < n ? next.time : next.time + kCyclePercent;
        const double delta = s.x3 - s.x0;
        s.invDelta = 1.0 / delta;
        s.interpolation = k.interpolation;
        s.xControl = {s.x0, s.x0 + delta / 3.0, s.x3 - delta / 3.0, s.x3};
        switch (k.interpolation) {
            case Interpolation::Constant:
                s.yPower = {k.value, 0.0, 0.0, 0.0};
                break;
            case Interpolation::Linear:
                s.yPower = {k.value, next.value - k.value, 0.0, 0.0};
                break;
            case Interpolation::Cubic:
                s.yPower = bezierToPower({k.value, k.value + k.out.dy, next.value + next.in.dy, next.value});
                if (m_mode == HandleMode::Weighted) {
                    const double a = k.out.dx / delta;
                    const double c = -next.in.dx / delta;
                    s.linearTime = std::abs(a - 1.0 / 3.0) < 1e-12 && std::abs(c - 1.0 / 3.0) < 1e-12;
                    if (!s.linearTime) s.xControl = {s.x0, s.x0 + k.out.dx, s.x3 + next.in.dx, s.x3};
                }
                break;
        }
        m_segments.push_back(s);
    }
}

std::optional<std::size_t> Curve::indexOfId(std::uint32_t id) const {
    for (std::size_t i = 0; i < m_keys.size(); ++i) {
        if (m_keys[i].id == id) return i;
    }
    return std::nullopt;
}

std::uint32_t Curve::nextKeyId() const {
    std::uint32_t maxId = 0;
    for (const Key& k : m_keys) maxId = std::max(maxId, k.id);
    return maxId + 1;
}

std::pair<double, double> Curve::domain() const {
    if (periodic()) return {0.0, kCyclePercent};
    if (m_keys.empty()) return {0.0, 0.0};
    return {m_keys.front().time, m_keys.back().time};
}

double Curve::wrapTime(double x) const {
    const double t0 = m_keys.front().time;
    if (x >= t0 && x < t0 + kCyclePercent) return x;
    double r = std::fmod(x - t0, kCyclePercent);
    if (r < 0.0) r += kCyclePercent;
    const double w = t0 + r;
    return w >= t0 + kCyclePercent ? t0 : w;
}

std::size_t Curve::segmentIndex(double xWrapped) const {
    std::size_t lo = 0;
    std::size_t hi = m_segments.size();
    while (hi - lo > 1) {
        const std::size_t mid = (lo + hi) / 2;
        if (m_segments[mid].x0 <= xWrapped) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    return lo;
}

double Curve::segmentParameter(const Segment& s, double x) const {
    if (s.linearTime) return std::clamp((x - s.x0) * s.invDelta, 0.0, 1.0);
    const BezierSolve solve = solveBezierParameter(s.xControl, x);
    if (!solve.converged) {
        throw Error(core::format(
            core::translate("kinema::core::Curve", "curve: t(x) solver did not converge at x = %1"),
            {std::to_string(x)}));
    }
    return solve.t;
}

double Curve::evaluate(double x) const {
    if (m_keys.empty()) return 0.0;
    if (!periodic()) {
        if (x <= m_keys.front().time) return m_keys.front().value;
        if (x >= m_keys.back().time) return m_keys.back().value;
    } else {
        x = wrapTime(x);
    }
    const Segment& s = m_segments[segmentIndex(x)];
    if (s.interpolation == Interpolation::Constant) return s.yPower[0];
    return evalPower(s.yPower, segmentParameter(s, x));
}

double Curve::derivative(double x) const {
    if (m_keys.empty()) return 0.0;
    if (!periodic()) {
        if (x < m_keys.front().time || x >= m_keys.back().time) return 0.0;
    } else {
        x = wrapTime(x);
    }
    const Segment& s = m_segments[segmentIndex(x)];
    if (s.interpolation == Interpolation::Constant) return 0.0;
    const double t = segmentParameter(s, x);
    const double dy = evalPowerDerivative(s.yPower, t);
    if (s.linearTime) return dy * s.invDelta;
    const double dx = evalPowerDerivative(bezierToPower(s.xControl), t);
    return dx > 0.0 ? dy / dx : std::copysign(HUGE_VAL, dy);
}

std::vector<double> Curve::sample(std::size_t n) const {
    const auto [x0, x1] = domain();
    return sample(n, x0, x1);
}

std::vector<double> Curve::sample(std::size_t n, double x0, double x1) const {
    std::vector<double> values(n);
    if (n == 1) values[0] = evaluate(x0);
    if (n < 2) return values;
    const double step = (x1 - x0) / static_cast<double>(n - 1);
    for (std::size_t i = 0; i < n; ++i) {
        values[i] = evaluate(i + 1 == n ? x1 : x0 + step * static_cast<double>(i));
    }
    return values;
}

BezierSegment Curve::segment(std::size_t i) const {
    const Segment& s = m_segments.at(i);
    BezierSegment out;
    out.interpolation = s.interpolation;
    out.x = s.xControl;
    const Key& k = m_keys[i];
    const Key& next = m_keys[(i + 1) % m_keys.size()];
    switch (s.interpolation) {
        case Interpolation::Constant:
            out.y = {k.value, k.value, k.value, k.value};
            break;
        case Interpolation::Linear:
            out.y = {k.value, k.value + (next.value - k.value) / 3.0,
                     next.value - (next.value - k.value) / 3.0, next.value};
            break;
        case Interpolation::Cubic:
            out.y = {k.value, k.value + k.out.dy, next.value + next.in.dy, next.value};
            break;
    }
    return out;
}

std::pair<double, double> Curve::keySlopes(std::size_t i) const {
    const std::size_t n = m_keys.size();
    const Key& k = m_keys.at(i);
    auto segmentSlope = [&](std::size_t seg, bool atEnd) {
        const Segment& s = m_segments[seg];
        if (s.interpolation == Interpolation::Constant) return 0.0;
        if (s.interpolation == Interpolation::Linear) return s.yPower[1] * s.invDelta;
        const HandleOffset& h = atEnd ? m_keys[(seg + 1) % n].in : m_keys[seg].out;
        return slopeOf(h);
    };
    double in = slopeOf(k.in);
    double out = slopeOf(k.out);
    if (i > 0 || periodic()) in = segmentSlope(i > 0 ? i - 1 : n - 1, true);
    if (i < m_segments.size()) out = segmentSlope(i, false);
    return {in, out};
}

const char* toString(HandleType type) {
    switch (type) {
        case HandleType::AutoClamped:
            return "autoClamped";
        case HandleType::Auto:
            return "auto";
        case HandleType::Aligned:
            return "aligned";
        case HandleType::Free:
            return "free";
        case HandleType::Vector:
            return "vector";
        case HandleType::Flat:
            return "flat";
    }
    return "autoClamped";
}

const char* toString(Interpolation interpolation) {
    switch (interpolation) {
        case Interpolation::Cubic:
            return "cubic";
        case Interpolation::Linear:
            return "linear";
        case Interpolation::Constant:
            return "constant";
    }
    return "cubic";
}

std::optional<HandleType> handleTypeFromString(const std::string& name) {
    for (HandleType t : {HandleType::AutoClamped, HandleType::Auto, HandleType::Aligned, HandleType::Free,
                         HandleType::Vector, HandleType::Flat}) {
        if (name == toString(t)) return t;
    }
    if (name == "linear") return HandleType::Vector;
    return std::nullopt;
}

std::optional<Interpolation> interpolationFromString(const std::string& name) {
    for (Interpolation i : {Interpolation::Cubic, Interpolation::Linear, Interpolation::Constant}) {
        if (name == toString(i)) return i;
    }
    return std::nullopt;
}

}  // namespace kinema::core
