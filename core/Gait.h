#pragma once
// The gait vocabulary shared by events (core/GaitEvents.h), cycles and parameters (core/GaitCycles.h), the
// gait variables in Plug-in Gait signs (core/GaitKinematics.h), normative bands (core/GaitBand.h) and scores
// (core/GaitScores.h); docs/gait.md. Frames are 0-based frame indices of the motion, fractional where an
// event falls between two frames.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/JointRoles.h"

namespace kinema::core {

/// Foot strike (initial contact) and foot off (toe off).
enum class GaitEventKind : std::uint8_t { FootStrike = 0, FootOff = 1 };
/// "foot_strike", "foot_off".
std::string_view toString(GaitEventKind kind);
std::optional<GaitEventKind> gaitEventKindFromString(std::string_view text);

/// One gait event of one foot.
struct GaitEvent {
    Side side = Side::Left;
    GaitEventKind kind = GaitEventKind::FootStrike;
    double frame = 0.0;       ///< 0-based, fractional (interpolated between frames)
    double confidence = 1.0;  ///< 0..1: how clearly the motion shows it (1 for an event the user placed)
    bool manual = false;      ///< placed or moved by the user
    bool operator==(const GaitEvent& o) const {
        return side == o.side && kind == o.kind && frame == o.frame && manual == o.manual;
    }
};

/// A run of frames [first, last) left out of the gait analysis, with the reason in words.
struct GaitSpan {
    std::size_t first = 0, last = 0;
    std::string reason;  ///< "turning", "standing", "stopping", "starting" ...
};

/// Walking or running (no double support), or neither.
enum class Locomotion : std::uint8_t { None = 0, Walking, Running };
std::string_view toString(Locomotion locomotion);

/// One gait cycle of one side: from a foot strike to the next foot strike of the same foot.
struct GaitCycle {
    Side side = Side::Left;
    double start = 0.0;    ///< foot strike (frame)
    double footOff = 0.0;  ///< this foot's foot off within the cycle (frame)
    double end = 0.0;      ///< the next foot strike of this foot (frame)
    /// The other foot's foot off and foot strike within the cycle (frames), when found.
    std::optional<double> oppositeFootOff, oppositeFootStrike;
    double confidence = 1.0;  ///< the lowest of its events' confidences
    /// Percent of the cycle of a frame inside it.
    double percentOf(double frame) const { return 100.0 * (frame - start) / (end - start); }
    /// Toe off, percent of the cycle.
    double footOffPercent() const { return percentOf(footOff); }
};

/// Points of a cycle normalised to 0..100 % (1 % steps).
inline constexpr int kCyclePoints = 101;
using CycleCurve = std::array<double, kCyclePoints>;

/// The gait variables of the clinical gait report, in Plug-in Gait's names and signs (docs/gait.md: how
/// each is computed from Kinema's clinical angles and segment frames). One value per side.
enum class GaitVariable : std::uint8_t {
    PelvisTilt = 0,     ///< anterior +
    PelvisObliquity,    ///< this side up +
    PelvisRotation,     ///< this side forward (internal) +
    HipFlexion,         ///< flexion +
    HipAdduction,       ///< adduction +
    HipRotation,        ///< internal +
    KneeFlexion,        ///< flexion +
    KneeAdduction,      ///< adduction (varus) +
    KneeRotation,       ///< internal +
    AnkleDorsiflexion,  ///< dorsiflexion +
    FootProgression,    ///< internal (toes toward the midline) +
};
inline constexpr int kGaitVariableCount = 11;
inline constexpr std::array<GaitVariable, kGaitVariableCount> kAllGaitVariables = {
    GaitVariable::PelvisTilt,   GaitVariable::PelvisObliquity, GaitVariable::PelvisRotation,
    GaitVariable::HipFlexion,   GaitVariable::HipAdduction,    GaitVariable::HipRotation,
    GaitVariable::KneeFlexion,  GaitVariable::KneeAdduction,   GaitVariable::KneeRotation,
    GaitVariable::AnkleDorsiflexion, GaitVariable::FootProgression};
/// The nine variables of the Gait Profile Score (Baker 2009): pelvis x3, hip x3, knee flexion, ankle
/// dorsiflexion, foot progression.
inline constexpr std::array<GaitVariable, 9> kGpsVariables = {
    GaitVariable::PelvisTilt,  GaitVariable::PelvisObliquity,   GaitVariable::PelvisRotation,
    GaitVariable::HipFlexion,  GaitVariable::HipAdduction,      GaitVariable::HipRotation,
    GaitVariable::KneeFlexion, GaitVariable::AnkleDorsiflexion, GaitVariable::FootProgression};
/// "pelvis_tilt", "pelvis_obliquity", ..., "foot_progression".
std::string_view toString(GaitVariable variable);
std::optional<GaitVariable> gaitVariableFromString(std::string_view text);
/// "Pelvic tilt", "Hip flexion", ... for tables and charts.
std::string_view gaitVariableLabel(GaitVariable variable);
/// What a positive value means: "anterior", "up", "internal", "flexion", "adduction", "dorsiflexion".
std::string_view gaitVariablePositive(GaitVariable variable);

}  // namespace kinema::core
