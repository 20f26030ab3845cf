#include "core/CurveEdit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/Bezier.h"
#include "core/Error.h"
#include "core/Translate.h"

namespace kinema::core {

namespace {

struct Point {
    double x;
    double y;
};

Point lerp(Point a, Point b, double t) {
    return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
}

HandleType frozen(HandleType type) {
    switch (type) {
        case HandleType::Auto:
        case HandleType::AutoClamped:
            return HandleType::Aligned;
        case HandleType::Vector:
            return HandleType::Free;
        default:
            return type;
    }
}

void checkIndex(const Curve& curve, std::size_t index) {
    if (index >= curve.size()) throw std::out_of_range("curve key index " + std::to_string(index));
}

double wrapPercent(double x) {
    double r = std::fmod(x, kCyclePercent);
    if (r < 0.0) r += kCyclePercent;
    return r >= kCyclePercent ? 0.0 : r;
}

std::size_t indexOf(const Curve& curve, std::uint32_t id) {
    return curve.indexOfId(id).value_or(0);
}

}  // namespace

KeyInsertion insertKey(const Curve& curve, double x) {
    std::vector<Key> keys = curve.keys();
    const bool periodic = curve.periodic();
    if (periodic) x = wrapPercent(x);
    for (const Key& k : keys) {
        if (std::abs(k.time - x) < kMinKeyGap) {
            throw Error(core::format(core::translate("kinema::core::CurveEdit",
                                                     "cannot insert a key at %1: a key already exists there"),
                                     {std::to_string(x)}));
        }
    }
    Key added;
    added.id = curve.nextKeyId();
    added.time = x;
    added.value = curve.evaluate(x);
    added.handleType = HandleType::Aligned;

    const std::size_t n = keys.size();
    const bool outside = !periodic && n > 0 && (x < keys.front().time || x > keys.back().time);
    if (n == 0 || outside) {
        added.handleType = HandleType::Flat;
        if (n > 0) {
            Key& end = x < keys.front().time ? keys.front() : keys.back();
            HandleOffset& h = x < keys.front().time ? end.in : end.out;
            h.dy = 0.0;
            if (end.handleType != HandleType::Flat) end.handleType = HandleType::Free;
        }
        keys.push_back(added);
        std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.time < b.time; });
        Curve result(curve.timeBase(), std::move(keys), curve.handleMode());
        return {result, indexOf(result, added.id)};
    }

    std::size_t seg = 0;
    for (std::size_t i = 0; i < curve.segmentCount(); ++i) {
        if (keys[i].time <= x) seg = i;
    }
    if (periodic && x < keys.front().time) seg = n - 1;
    const BezierSegment bez = curve.segment(seg);
    const double xs = periodic && x < bez.x[0] ? x + kCyclePercent : x;
    double t = (xs - bez.x[0]) / (bez.x[3] - bez.x[0]);
    if (curve.handleMode() == HandleMode::Weighted && bez.interpolation == Interpolation::Cubic) {
        t = solveBezierParameter(bez.x, xs).t;
    }
    const Point p0{bez.x[0], bez.y[0]}, p1{bez.x[1], bez.y[1]}, p2{bez.x[2], bez.y[2]},
        p3{bez.x[3], bez.y[3]};
    const Point p01 = lerp(p0, p1, t), p12 = lerp(p1, p2, t), p23 = lerp(p2, p3, t);
    const Point p012 = lerp(p01, p12, t), p123 = lerp(p12, p23, t);
    const Point mid = lerp(p012, p123, t);

    added.interpolation = keys[seg].interpolation;
    if (bez.interpolation == Interpolation::Cubic) {
        added.value = mid.y;
        added.in = {p012.x - mid.x, p012.y - mid.y};
        added.out = {p123.x - mid.x, p123.y - mid.y};
        Key& left = keys[seg];
        Key& right = keys[(seg + 1) % n];
        left.handleType = frozen(left.handleType);
        right.handleType = frozen(right.handleType);
        left.out = {p01.x - p0.x, p01.y - p0.y};
        right.in = {p23.x - p3.x, p23.y - p3.y};
    } else {
        const double slope = bez.interpolation == Interpolation::Linear ? (p3.y - p0.y) / (p3.x - p0.x) : 0.0;
        added.in = {-(xs - p0.x) / 3.0, -slope * (xs - p0.x) / 3.0};
        added.out = {(p3.x - xs) / 3.0, slope * (p3.x - xs) / 3.0};
    }
    keys.push_back(added);
    std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.time < b.time; });
    Curve result(curve.timeBase(), std::move(keys), curve.handleMode());
    return {result, indexOf(result, added.id)};
}

Curve deleteKey(const Curve& curve, std::size_t index) {
    checkIndex(curve, index);
    std::vector<Key> keys = curve.keys();
    keys.erase(keys.begin() + static_cast<std::ptrdiff_t>(index));
    return Curve(curve.timeBase(), std::move(keys), curve.handleMode());
}

Curve moveKey(const Curve& curve, std::size_t index, double time, double valueDeg) {
    checkIndex(curve, index);
    std::vector<Key> keys = curve.keys();
    const std::size_t n = keys.size();
    double lower = index > 0 ? keys[index - 1].time + kMinKeyGap : -std::numeric_limits<double>::infinity();
    double upper =
        index + 1 < n ? keys[index + 1].time - kMinKeyGap : std::numeric_limits<double>::infinity();
    if (curve.periodic()) {
        lower = std::max(lower, 0.0);
        upper = std::min(upper, kCyclePercent - kMinKeyGap);
    }
    if (std::isfinite(time)) keys[index].time = std::clamp(time, lower, std::max(lower, upper));
    if (std::isfinite(valueDeg)) keys[index].value = valueDeg;
    return Curve(curve.timeBase(), std::move(keys), curve.handleMode());
}

Curve setHandleType(const Curve& curve, std::size_t index, HandleType type) {
    checkIndex(curve, index);
    std::vector<Key> keys = curve.keys();
    keys[index].handleType = type;
    return Curve(curve.timeBase(), std::move(keys), curve.handleMode());
}

Curve setHandle(const Curve& curve, std::size_t index, HandleSide side, HandleOffset offset,
                bool breakTangent) {
    checkIndex(curve, index);
    std::vector<Key> keys = curve.keys();
    Key& k = keys[index];
    if (breakTangent) {
        k.handleType = HandleType::Free;
    } else if (k.handleType == HandleType::Vector) {
        k.handleType = HandleType::Free;
    } else if (k.handleType != HandleType::Free) {
        k.handleType = HandleType::Aligned;
    }
    const double minDx = curve.handleMode() == HandleMode::Hermite ? 1e-9 : 0.0;
    if (side == HandleSide::In) {
        offset.dx = std::min(offset.dx, -minDx);
    } else {
        offset.dx = std::max(offset.dx, minDx);
    }
    HandleOffset& mine = side == HandleSide::In ? k.in : k.out;
    HandleOffset& other = side == HandleSide::In ? k.out : k.in;
    mine = offset;
    if (k.handleType == HandleType::Aligned) {
        if (curve.handleMode() == HandleMode::Hermite) {
            other.dy = other.dx * (offset.dy / offset.dx);
        } else {
            const double len = std::hypot(offset.dx, offset.dy);
            const double otherLen = std::hypot(other.dx, other.dy);
            if (len > 0.0) other = {-offset.dx / len * otherLen, -offset.dy / len * otherLen};
        }
    }
    return Curve(curve.timeBase(), std::move(keys), curve.handleMode());
}

Curve copyLeftToRight(const Curve& left, double phaseShift) {
    std::vector<Key> keys = left.keys();
    for (Key& k : keys) k.time = left.periodic() ? wrapPercent(k.time + phaseShift) : k.time + phaseShift;
    std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.time < b.time; });
    return Curve(left.timeBase(), std::move(keys), left.handleMode());
}

}  // namespace kinema::core
