#include "io/DemoGaits.h"

#include <cmath>

#include "core/DefaultSkeleton.h"
#include "core/Error.h"

namespace kinema::io {
namespace {

constexpr double kTwoPi = 6.283185307179586;

double bump(double p, double centre, double width) {
    double d = p - centre;
    d -= std::round(d);  // periodic
    return std::exp(-(d / width) * (d / width));
}

// Sagittal angles (degrees, clinical signs) at phase p in [0, 1) of a normal gait cycle.
struct Sagittal {
    double hip, knee, ankle, shoulder, elbow;
};

Sagittal normalGait(double p) {
    Sagittal s;
    s.hip = 10.0 + 20.0 * std::cos(kTwoPi * (p - 0.02)) + 3.0 * std::cos(2.0 * kTwoPi * (p - 0.9));
    s.knee = 3.0 + 15.0 * bump(p, 0.15, 0.07) + 60.0 * bump(p, 0.72, 0.11);
    s.ankle = -5.0 * bump(p, 0.07, 0.04) + 10.0 * bump(p, 0.45, 0.1) - 20.0 * bump(p, 0.63, 0.05);
    s.shoulder = -5.0 - 15.0 * std::cos(kTwoPi * (p - 0.02));
    s.elbow = 25.0 + 10.0 * std::cos(kTwoPi * (p - 0.5));
    return s;
}

}  // namespace

std::vector<DemoGaitInfo> demoGaits() {
    return {{"normal", "Normal walking", "A healthy adult walking cycle after the textbook landmarks."}};
}

BvhDocument bakeDemoGait(const std::string& name, int cycles, double frameRate) {
    if (name != "normal") throw Error("unknown demo gait \"" + name + "\" (kinema demo --list lists them)");
    BvhDocument doc;
    doc.skeleton = core::makeDefaultSkeleton();
    const core::Skeleton& s = doc.skeleton;
    const double cycleSeconds = 1.1;
    const std::size_t frames = static_cast<std::size_t>(std::lround(cycles * cycleSeconds * frameRate));
    doc.motion = core::Motion(frames, static_cast<std::size_t>(s.channelCount()), 1.0 / frameRate);
    doc.declaredFrames = frames;
    auto column = [&s](const std::string& joint, int k) { return s.joint(s.find(joint)).firstChannel + k; };
    for (std::size_t f = 0; f < frames; ++f) {
        double* row = doc.motion.frame(f);
        const double t = static_cast<double>(f) / frameRate;
        const double p = std::fmod(t / cycleSeconds, 1.0);
        row[0] = 0.0;
        row[1] = 93.1 - 1.5 + 1.5 * std::cos(2.0 * kTwoPi * p);
        row[2] = 130.0 * t;
        for (int side = 0; side < 2; ++side) {
            const std::string prefix = side == 0 ? "Left" : "Right";
            const Sagittal g = normalGait(std::fmod(p + (side == 0 ? 0.0 : 0.5), 1.0));
            // XZY channels, first = rotation about the lateral X axis; the figure faces +Z.
            row[column(prefix + "UpLeg", 0)] = -g.hip;
            row[column(prefix + "Leg", 0)] = g.knee;
            row[column(prefix + "Foot", 0)] = -g.ankle;
            row[column(prefix + "Arm", 0)] = -g.shoulder;
            row[column(prefix + "ForeArm", 0)] = -g.elbow;
        }
    }
    return doc;
}

}  // namespace kinema::io
