#include "ui/document/Vocabulary.h"

#include <cctype>

#include <QCoreApplication>
#include <QLocale>

#include "core/ClinicalAngles.h"
#include "core/MotionAnalysis.h"
#include "core/Rounding.h"

namespace kinema::ui {
namespace {

constexpr const char* kContext = "kinema::ui::Vocabulary";

// Every English word of core and of the built-in files that a view shows, for lupdate: QT_TRANSLATE_NOOP
// marks them without translating; vocabulary() looks them up at run time.
[[maybe_unused]] constexpr const char* kWords[] = {
    // Clinical joints, capitalised (tables, titles) and in core::clinicalName's words.
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Hip"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Knee"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Ankle"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Shoulder"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Elbow"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "hip"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "knee"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "ankle"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "shoulder"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "elbow"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "left"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "right"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "left hip"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "right hip"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "left knee"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "right knee"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "left ankle"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "right ankle"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "left shoulder"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "right shoulder"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "left elbow"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "right elbow"),
    // Degrees of freedom (core::dofLabel).
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "flexion"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "abduction"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "internal rotation"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "dorsiflexion"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "inversion"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "pronation"),
    // Severities (core::toString(Severity)) and locomotion (core::toString(Locomotion)).
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "within"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "borderline"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "outside"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "walking"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "running"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "none"),
    // Why the gait detection left frames out (core::GaitSpan::reason, core/GaitEvents.cpp).
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "reference pose"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "standing"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "turning"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "not walking"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "starting"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "stopping"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "slowing down"),
    // Gait variables (core::gaitVariableLabel).
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Pelvic tilt"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Pelvic obliquity"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Pelvic rotation"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Hip flexion"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Hip adduction"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Hip rotation"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Knee flexion"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Knee adduction"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Knee rotation"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Ankle dorsiflexion"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Foot progression"),
    // The gait parameters (core/GaitCycles.cpp) and units, the positive direction of each gait variable.
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Cadence"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Stride time"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Step time"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Stride length"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Step length"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Walking speed"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Stance"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Swing"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Single support"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Double support"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Step width"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Foot off"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "steps/min"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "anterior"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "up"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "internal"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "adduction"),
    // The inertial suit's sensors (core::suit::displayName; "left shoulder" and "right shoulder" are above).
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "pelvis"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "sternum (T8)"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "head"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "right upper arm"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "right forearm"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "right hand"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "left upper arm"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "left forearm"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "left hand"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "right upper leg"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "right lower leg"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "right foot"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "left upper leg"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "left lower leg"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "left foot"),
    // What the libraries of io are used for (io::ioLibraryVersions, shown in Help > About).
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "vectors and rotations"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "norm sets, curve sets and the other JSON files"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "numbers in BVH files"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "PNG, JPEG, TIFF and GIF images"),
    // Handle types of the chart's keys (core::toString(HandleType)).
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "autoClamped"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "auto"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "aligned"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "free"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "vector"), QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "flat"),
    // The built-in norm sets (resources/norms, resources/gait) and demo gaits (resources/demos).
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "AAOS (Norkin & White)"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Merck Manual"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "US VA (38 CFR 4.71a)"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Zhao 2012 (source paper)"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Schwartz 2008 typically developing children"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Schwartz 2008, very slow speed"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Schwartz 2008, slow speed"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Schwartz 2008, free speed"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Schwartz 2008, fast speed"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Schwartz 2008, very fast speed"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Crouch gait"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Foot drop (steppage gait)"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Limp: reduced right hip extension"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Normal walking"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary", "Stiff-knee gait"),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary",
                      "The knee never straightens (30-40 deg in stance, 60 deg in swing), with more hip flexion "
                      "(never below 12 deg) and excessive ankle dorsiflexion in stance (26 deg, above the normal "
                      "20). Typical of cerebral palsy."),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary",
                      "The ankle stays plantarflexed in swing (about -15 to -20 deg instead of 0), so the foot lands "
                      "flat or toes first; hip and knee flex more in swing (hip 40 deg, knee 72 deg) to lift the "
                      "toes clear. Seen with weak dorsiflexors (peroneal nerve palsy)."),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary",
                      "The right hip never extends (its least flexion is about +6 deg instead of -10 deg at late "
                      "stance), as with a hip flexion contracture or a painful right hip; the left side walks "
                      "normally. Compare the two hip curves."),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary",
                      "A healthy adult walking cycle (1.1 s, heel strike at 0 %, toe off at 60 %) after the textbook "
                      "landmarks: hip 28 to -10 deg, knee 18 deg in loading response and 64 deg in swing, ankle "
                      "-6/+10/-18 deg, arms swinging opposite the same-side leg. Right side = left + 50 %."),
    QT_TRANSLATE_NOOP("kinema::ui::Vocabulary",
                      "Knee flexion in swing reduced to about 32 deg and late (normal 60-70 deg at 70-75 %), with "
                      "little loading-response flexion; the hip circumducts (abducts in swing) to clear the foot. "
                      "Seen after stroke or with rectus femoris overactivity."),
};

}  // namespace

QString vocabulary(std::string_view english) {
    const std::string text(english);
    return QCoreApplication::translate(kContext, text.c_str());
}

QString shownJointName(core::ClinicalJoint joint) {
    std::string name(core::toString(joint));
    if (!name.empty()) name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
    return vocabulary(name);
}

QString shownSideName(core::Side side) { return vocabulary(core::toString(side)); }

QString shownJointSide(core::ClinicalJoint joint, core::Side side) { return vocabulary(core::clinicalName(joint, side)); }

QString shownDofName(core::ClinicalJoint joint, int slot) { return vocabulary(core::dofLabel(joint, slot)); }

QString shownSeverity(core::Severity severity) { return vocabulary(core::toString(severity)); }

QString shownGaitVariable(core::GaitVariable variable) { return vocabulary(core::gaitVariableLabel(variable)); }

QString shownSensorName(core::suit::SensorSlot slot) { return vocabulary(core::suit::displayName(slot)); }

QString localNumber(double value, int decimals) {
    return QLocale().toString(core::withoutNegativeZero(value, decimals), 'f', decimals);
}

}  // namespace kinema::ui
