#pragma once
// The built-in demo gaits Kinema opens on: curve sets authored by Kinema, baked onto Kinema's own
// default skeleton (no third-party data).

#include <string>
#include <vector>

#include "io/Bvh.h"

namespace kinema::io {

/// One built-in demo.
struct DemoGaitInfo {
    std::string name;         ///< "normal", "stiff-knee", ...
    std::string title;        ///< "Normal walking"
    std::string description;  ///< what it shows, one or two sentences
};

/// The built-in demos, "normal" first.
std::vector<DemoGaitInfo> demoGaits();

/// A demo baked to motion: `cycles` gait cycles at `frameRate` frames per second on the default
/// skeleton. Throws kinema::Error for an unknown name.
BvhDocument bakeDemoGait(const std::string& name, int cycles = 4, double frameRate = 60.0);

}  // namespace kinema::io
