#pragma once
// How core::RangeState (a joint's or a table cell's state against the norm set) is shown: colour-blind-safe
// colours and text marks (Okabe & Ito's palette; every state also has a text mark so colour is never the
// only cue).

#include <QColor>
#include <QString>

#include "core/DeviationAnalysis.h"

namespace kinema::ui {

using core::RangeState;

/// Fill colour of a state (sky blue, orange, vermilion; grey when not analysed).
QColor rangeStateColor(RangeState state);
/// A short text mark: "", "ok", "~", "!!" (shown beside colour in tables and legends).
QString rangeStateMark(RangeState state);
/// Words for legends and tooltips: "within the norm", ...
QString rangeStateName(RangeState state);

}  // namespace kinema::ui
