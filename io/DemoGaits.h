#pragma once
// The built-in demo gaits Kinema opens on: curve sets authored by Kinema (resources/demos/NAME.cset, read at
// run time from io::resourceDir()/demos or $KINEMA_DEMOS_DIR), baked onto Kinema's own default skeleton
// walking forward (no third-party data). See docs/curves.md, "Demo gaits".

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/CurveSet.h"
#include "io/Bvh.h"

namespace kinema::io {

/// One built-in demo.
struct DemoGaitInfo {
    std::string name;         ///< "normal", "stiff-knee", ... (the file name without .cset)
    std::string title;        ///< "Normal walking" (the file's "title" member)
    std::string description;  ///< what it shows (the set's description)
};

/// Duration of one gait cycle when a set does not say (seconds).
inline constexpr double kDefaultCycleSeconds = 1.1;

/// $KINEMA_DEMOS_DIR when set, else io::resourceDir()/demos (io/ResourcePaths.h).
std::filesystem::path builtInDemoDir();

/// The built-in demos, "normal" first, then by name. Throws kinema::IoError naming the folder when it is
/// missing or holds no demo, ParseError/CurveSetFormatError for a broken file.
std::vector<DemoGaitInfo> demoGaits();

/// The curve set of a built-in demo. Throws kinema::Error listing the known names for an unknown name,
/// IoError when the demo folder is missing, ParseError/CurveSetFormatError for a broken file.
core::CurveSet loadDemoCurveSet(const std::string& name);

/// The set's "cycleSeconds" member (seconds per gait cycle), if present and positive.
std::optional<double> cycleSecondsOf(const core::CurveSet& set);

/// A demo baked to motion: `cycles` gait cycles at `frameRate` frames per second on the default
/// skeleton, walking along +Z (speed from the stance foot, pelvis height from ground contact). Throws as
/// loadDemoCurveSet, and kinema::Error for cycles < 1 or a non-positive frame rate.
BvhDocument bakeDemoGait(const std::string& name, int cycles = 4, double frameRate = 60.0);

/// Any gait-cycle set baked the same way (e.g. a demo after editing). Throws kinema::Error for a clip set.
BvhDocument bakeGaitOnDefaultSkeleton(const core::CurveSet& set, int cycles = 4, double frameRate = 60.0);

}  // namespace kinema::io
