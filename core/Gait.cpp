#include "core/Gait.h"

#include <algorithm>
#include <cctype>

namespace kinema::core {

namespace {

struct VariableNames {
    GaitVariable variable;
    std::string_view id, label, positive;
};

constexpr std::array<VariableNames, kGaitVariableCount> kVariableNames = {{
    {GaitVariable::PelvisTilt, "pelvis_tilt", "Pelvic tilt", "anterior"},
    {GaitVariable::PelvisObliquity, "pelvis_obliquity", "Pelvic obliquity", "up"},
    {GaitVariable::PelvisRotation, "pelvis_rotation", "Pelvic rotation", "internal"},
    {GaitVariable::HipFlexion, "hip_flexion", "Hip flexion", "flexion"},
    {GaitVariable::HipAdduction, "hip_adduction", "Hip adduction", "adduction"},
    {GaitVariable::HipRotation, "hip_rotation", "Hip rotation", "internal"},
    {GaitVariable::KneeFlexion, "knee_flexion", "Knee flexion", "flexion"},
    {GaitVariable::KneeAdduction, "knee_adduction", "Knee adduction", "adduction"},
    {GaitVariable::KneeRotation, "knee_rotation", "Knee rotation", "internal"},
    {GaitVariable::AnkleDorsiflexion, "ankle_dorsiflexion", "Ankle dorsiflexion", "dorsiflexion"},
    {GaitVariable::FootProgression, "foot_progression", "Foot progression", "internal"},
}};

const VariableNames& namesOf(GaitVariable v) {
    return kVariableNames[static_cast<std::size_t>(v)];
}

// Lower case, with '-' and ' ' read as '_'.
std::string normalised(std::string_view text) {
    std::string s(text);
    for (char& c : s) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (c == '-' || c == ' ') c = '_';
    }
    return s;
}

}  // namespace

std::string_view toString(GaitEventKind kind) {
    return kind == GaitEventKind::FootStrike ? "foot_strike" : "foot_off";
}

std::optional<GaitEventKind> gaitEventKindFromString(std::string_view text) {
    const std::string s = normalised(text);
    if (s == "foot_strike") return GaitEventKind::FootStrike;
    if (s == "foot_off") return GaitEventKind::FootOff;
    return std::nullopt;
}

std::string_view toString(Locomotion locomotion) {
    switch (locomotion) {
    case Locomotion::Walking: return "walking";
    case Locomotion::Running: return "running";
    case Locomotion::None: break;
    }
    return "none";
}

std::string_view toString(GaitVariable variable) { return namesOf(variable).id; }

std::optional<GaitVariable> gaitVariableFromString(std::string_view text) {
    const std::string s = normalised(text);
    for (const VariableNames& v : kVariableNames)
        if (v.id == s) return v.variable;
    return std::nullopt;
}

std::string_view gaitVariableLabel(GaitVariable variable) { return namesOf(variable).label; }

std::string_view gaitVariablePositive(GaitVariable variable) { return namesOf(variable).positive; }

}  // namespace kinema::core
