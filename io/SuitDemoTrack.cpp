#include "io/SuitDemoTrack.h"

#include "io/DemoGaits.h"

namespace kinema::io::suit {

core::suit::SensorTrack demoSensorTrack(const core::suit::MountingOptions& options, core::suit::TrackTruth* truth) {
    const BvhDocument demo = bakeDemoGait("normal", kDemoTrackCycles, kDemoTrackFrameRate);
    return core::suit::sensorTrackFromMotion(demo.skeleton, demo.motion, options, truth);
}

}  // namespace kinema::io::suit
