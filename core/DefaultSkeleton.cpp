#include "core/DefaultSkeleton.h"

#include <string>
#include <vector>

namespace kinema::core {
namespace {

const std::vector<Channel> kRootChannels = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                            Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
const std::vector<Channel> kLimbChannels = {Channel::Xrotation, Channel::Zrotation, Channel::Yrotation};

struct Builder {
    std::vector<Joint> joints;
    double s;  // scale: segment lengths below are for a 170 cm figure

    int add(const std::string& name, int parent, glm::dvec3 offset170, bool channels = true) {
        Joint j;
        j.name = name;
        j.parent = parent;
        j.offset = offset170 * s;
        if (parent < 0) j.channels = kRootChannels;
        else if (channels) j.channels = kLimbChannels;
        joints.push_back(j);
        return static_cast<int>(joints.size()) - 1;
    }
    void endSite(int parent, glm::dvec3 offset170) {
        Joint j;
        j.name = joints[static_cast<std::size_t>(parent)].name + "/End";
        j.parent = parent;
        j.offset = offset170 * s;
        j.isEndSite = true;
        joints.push_back(j);
    }
};

}  // namespace

Skeleton makeDefaultSkeleton(double heightCm) {
    // Segment proportions after Winter's anthropometric table (fractions of height H = 170 cm).
    Builder b{{}, heightCm / 170.0};
    // Ankle 6.6 cm above the floor, shank 41.8, thigh 41.65: hip joint centres at 90.1 cm.
    const int hips = b.add("Hips", -1, {0.0, 93.1, 0.0});
    const int spine = b.add("Spine", hips, {0.0, 10.0, -1.0});
    const int chest = b.add("Spine1", spine, {0.0, 18.0, 0.0});
    const int neck = b.add("Neck", chest, {0.0, 22.0, 0.0});
    const int head = b.add("Head", neck, {0.0, 9.0, 1.0});
    b.endSite(head, {0.0, 18.0, 0.0});
    for (int side = 0; side < 2; ++side) {
        const double x = side == 0 ? 1.0 : -1.0;  // the figure's left is +X
        const std::string p = side == 0 ? "Left" : "Right";
        const int clavicle = b.add(p + "Shoulder", chest, {x * 3.0, 18.5, 0.0});
        const int arm = b.add(p + "Arm", clavicle, {x * 15.5, 0.0, 0.0});
        const int forearm = b.add(p + "ForeArm", arm, {0.0, -0.186 * 170.0, 0.0});
        const int hand = b.add(p + "Hand", forearm, {0.0, -0.146 * 170.0, 0.0});
        b.endSite(hand, {0.0, -0.108 * 170.0, 0.0});
    }
    for (int side = 0; side < 2; ++side) {
        const double x = side == 0 ? 1.0 : -1.0;
        const std::string p = side == 0 ? "Left" : "Right";
        const int upLeg = b.add(p + "UpLeg", hips, {x * 9.0, -3.0, 0.0});
        const int leg = b.add(p + "Leg", upLeg, {0.0, -0.245 * 170.0, 0.0});
        const int foot = b.add(p + "Foot", leg, {0.0, -0.246 * 170.0, 0.0});
        const int toe = b.add(p + "ToeBase", foot, {0.0, -5.1, 13.5});
        b.endSite(toe, {0.0, 0.0, 5.5});
    }
    return Skeleton(std::move(b.joints));
}

}  // namespace kinema::core
