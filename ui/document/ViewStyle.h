#pragma once
// Drawing conventions every view shares (the chart, the gait cycle view, the Gait panel, the timeline):
// left red and solid, right blue and dashed (so colour is never the only cue), axis steps, degree text.

#include <algorithm>
#include <cmath>
#include <string_view>

#include <QChar>
#include <QColor>
#include <QLocale>
#include <QString>

#include "core/JointRoles.h"
#include "core/Rounding.h"

namespace kinema::ui {

/// The clinical convention: left red, right blue.
inline const QColor kLeftColour(0xC0, 0x1C, 0x28);
inline const QColor kRightColour(0x1A, 0x5F, 0xB4);
inline QColor sideColour(core::Side side) { return side == core::Side::Left ? kLeftColour : kRightColour; }

/// "hip" -> "Hip".
inline QString capitalised(std::string_view s) {
    QString q = QString::fromUtf8(s.data(), static_cast<int>(s.size()));
    if (!q.isEmpty()) q[0] = q[0].toUpper();
    return q;
}

/// A tick step of 1, 2, 2.5 or 5 times a power of ten giving about `target` ticks over `span`.
inline double niceStep(double span, double target) {
    if (!(span > 0.0)) return 1.0;
    const double raw = span / std::max(1.0, target);
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 2.5, 5.0})
        if (raw <= m * power) return m * power;
    return 10.0 * power;
}

/// "12.3°" (never "-0.0°"), in the program's locale ("12,3°" in German).
inline QString degreesText(double v) { return QLocale().toString(core::withoutNegativeZero(v), 'f', 1) + QChar(0x00B0); }

}  // namespace kinema::ui
