#pragma once
// The words of core and of the data files as the user reads them, in the program's language: joint and
// side names, degrees of freedom, severities, gait variables, norm sets, bands, demo gaits and the suit's
// sensors. Core and the files keep their English names and ids (files, JSON keys and the command line's
// csv/json never change with the language); only what a view shows goes through here. English text
// without a translation comes back as it is. Context "kinema::ui::Vocabulary" in the .ts files.

#include <string>
#include <string_view>

#include <QString>

#include "core/DeviationAnalysis.h"
#include "core/Gait.h"
#include "core/JointRoles.h"
#include "core/SuitBody.h"

namespace kinema::ui {

/// `english` (a name of core or of a built-in file) in the program's language.
QString vocabulary(std::string_view english);
/// "Hip", "Knee"... (capitalised, for titles and table cells).
QString shownJointName(core::ClinicalJoint joint);
/// "left", "right".
QString shownSideName(core::Side side);
/// "left hip" (core::clinicalName's words).
QString shownJointSide(core::ClinicalJoint joint, core::Side side);
/// "flexion", "internal rotation" (core::dofLabel's words).
QString shownDofName(core::ClinicalJoint joint, int slot);
/// "within", "borderline", "outside".
QString shownSeverity(core::Severity severity);
/// "Hip flexion", "Pelvic tilt"...
QString shownGaitVariable(core::GaitVariable variable);
/// The suit's sensor in a slot: "pelvis", "sternum (T8)", "right upper arm"... (core::suit::displayName's
/// words).
QString shownSensorName(core::suit::SensorSlot slot);
/// A number on screen in the program's locale (QLocale()): "12.5" in English and Chinese, "12,5" in
/// German; never "-0.0". Files and the command line keep the C locale.
QString localNumber(double value, int decimals);

}  // namespace kinema::ui
