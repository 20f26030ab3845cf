#pragma once
// The emulated suit's default input (docs/suit-protocol.md "Emulator"): the normal demo gait (io/DemoGaits.h)
// worn by the software suit, so `kinema record --device emulator` and the Acquisition panel work without a
// capture file.

#include "core/SuitTrack.h"

namespace kinema::io::suit {

/// Gait cycles of the normal demo baked for the emulator (the track loops them after the calibration).
inline constexpr int kDemoTrackCycles = 4;
/// Frame rate the demo is baked at: the emulator's default rate, so it plays frame for frame.
inline constexpr double kDemoTrackFrameRate = 120.0;

/// core::suit::sensorTrackFromMotion of the normal demo gait (kDemoTrackCycles cycles at
/// kDemoTrackFrameRate on Kinema's default skeleton, walking forward). Throws as io::bakeDemoGait
/// (kinema::IoError when the demo folder is missing) and as sensorTrackFromMotion.
core::suit::SensorTrack demoSensorTrack(const core::suit::MountingOptions& options = {},
                                        core::suit::TrackTruth* truth = nullptr);

}  // namespace kinema::io::suit
