#pragma once
// The deviation state of a joint or a table cell, and its colour-blind-safe colours and text marks
// (Okabe & Ito's palette; every state also has a text mark so colour is never the only cue).

#include <cstdint>

#include <QColor>
#include <QString>

namespace kinema::ui {

/// How a joint's angles compare with the norm set at a frame (or over the motion, in the table).
enum class JointState : std::uint8_t {
    NotAnalysed,  ///< no clinical angle for this joint (not a clinical joint, or no analysis)
    Within,       ///< inside the normal range
    Near,         ///< outside by at most the norm set's tolerance
    Beyond,       ///< outside the normal range
};

/// Fill colour of a state (sky blue, orange, vermilion; grey when not analysed).
QColor jointStateColor(JointState state);
/// A short text mark: "", "ok", "~", "!!" (shown beside colour in tables and legends).
QString jointStateMark(JointState state);
/// Words for legends and tooltips: "within the norm", ...
QString jointStateName(JointState state);

}  // namespace kinema::ui
