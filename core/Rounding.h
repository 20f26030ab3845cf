#pragma once
// Values for display: a tiny negative number printed with few decimals reads "-0.0", which looks like a
// measured value below zero. Tables and captions print through this.

#include <cmath>

namespace kinema::core {

/// `v`, or exactly 0 when `v` would print as zero with `decimals` decimals (so never as "-0.0").
inline double withoutNegativeZero(double v, int decimals = 1) {
    const double half = 0.5 * std::pow(10.0, -decimals);
    return std::abs(v) < half ? 0.0 : v;
}

}  // namespace kinema::core
