// Functional calibration of the segment frames from the motion itself (docs/angles.md, "Segment frames").
//
// Every segment frame is fixed to the BVH joint that moves the segment: world frame at t = W_j(t) * A_s.
// A_s is estimated as the mean over frames of the motion of W_j(t)^-1 * G_s(t), where G_s(t) is the
// segment's anatomical frame built from joint positions alone at the frames where positions determine it
// (a bent knee's plane, a flat foot, the hip and shoulder lines). Writing the same world motion with
// another rest orientation C_j per joint turns W_j(t) into W_j(t) * C_j and leaves every position, hence
// G_s(t), unchanged: the estimate becomes C_j^-1 * A_s (the sign-aligned quaternion mean and the vector
// means below commute with a fixed rotation), and every clinical angle is the same.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/CalibrationMath.h"
#include "core/DefaultSkeleton.h"
#include "core/SegmentFrames.h"
#include "core/Translate.h"

namespace kinema::core {
namespace {

using namespace calibration;

/// `v` with no decimals, as the calibration's sentences print angles ("%.0f", C locale as before).
std::string wholeDegrees(double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.0f", v);
    return text;
}

class Calibrator {
public:
    Calibrator(const Skeleton& s, const JointRoleMap& roles, const PoseCache& cache,
               const MotionCalibrationOptions& opt)
        : m_s(s), m_roles(roles), m_cache(cache), m_opt(opt) {
        const std::size_t n = cache.frameCount();
        const std::size_t count = std::min(n, std::max<std::size_t>(opt.maxSampledFrames, 2));
        for (std::size_t i = 0; i < count; ++i)
            m_samples.push_back(count == 1 ? 0 : (i * (n - 1)) / (count - 1));
    }

    SegmentCalibration run(bool allowSwap);

private:
    int role(Role r, Side side = Side::Left) const { return m_roles.joint(r, side); }
    bool both(Role r) const { return role(r, Side::Left) >= 0 && role(r, Side::Right) >= 0; }
    glm::dvec3 pos(std::size_t f, int j) const { return m_cache.position(f, j); }
    glm::dquat rot(std::size_t f, int j) const { return m_cache.rotation(f, j); }
    glm::dvec3 local(std::size_t f, int j, const glm::dvec3& worldVector) const {
        return glm::conjugate(rot(f, j)) * worldVector;
    }
    // The point ending the segment that starts at `joint`: the role's joint, else its first child.
    int distalJoint(int joint, int roleJoint) const {
        if (roleJoint >= 0) return roleJoint;
        const auto kids = m_s.children(joint);
        return kids.empty() ? -1 : kids.front();
    }
    std::optional<glm::dvec3> trunkTop(std::size_t f) const {
        if (both(Role::Shoulder))
            return 0.5 *
                   (pos(f, role(Role::Shoulder, Side::Left)) + pos(f, role(Role::Shoulder, Side::Right)));
        if (role(Role::Thorax) >= 0) return pos(f, role(Role::Thorax));
        if (role(Role::Head) >= 0) return pos(f, role(Role::Head));
        return std::nullopt;
    }
    std::optional<glm::dvec3> trunkBottom(std::size_t f) const {
        if (both(Role::Hip))
            return 0.5 * (pos(f, role(Role::Hip, Side::Left)) + pos(f, role(Role::Hip, Side::Right)));
        if (role(Role::Pelvis) >= 0) return pos(f, role(Role::Pelvis));
        return std::nullopt;
    }
    std::optional<glm::dvec3> trunkUp(std::size_t f) const {
        const auto top = trunkTop(f), bottom = trunkBottom(f);
        if (top && bottom && glm::length(*top - *bottom) > 1e-9) return *top - *bottom;
        if (bottom && both(Role::Knee))
            return *bottom -
                   0.5 * (pos(f, role(Role::Knee, Side::Left)) + pos(f, role(Role::Knee, Side::Right)));
        return std::nullopt;
    }
    // Normal of the plane of a bent hinge (knee: hip-knee-ankle; elbow: shoulder-elbow-wrist), pointing to
    // the body's right for a knee that bends backward and an elbow that bends forward; nullopt when the
    // hinge is straighter than kBentJointDeg.
    std::optional<glm::dvec3> hingeAxis(std::size_t f, int a, int b, int c, bool knee) const {
        const glm::dvec3 ab = pos(f, a) - pos(f, b), cb = pos(f, c) - pos(f, b);
        if (angleDeg(-ab, cb) < kBentJointDeg) return std::nullopt;
        const glm::dvec3 n = knee ? glm::cross(ab, cb) : glm::cross(cb, ab);
        if (glm::length(n) < 1e-12) return std::nullopt;
        return glm::normalize(n);
    }
    void setSegment(SegmentCalibration& cal, Segment seg, int joint, const glm::dquat& anatomical) const {
        SegmentFrame& f = cal.segments[static_cast<std::size_t>(seg)];
        f.joint = joint;
        f.anatomical = glm::normalize(anatomical);
    }
    glm::dquat worldFrame(const SegmentCalibration& cal, Segment seg, std::size_t f) const {
        const SegmentFrame& sf = cal.segment(seg);
        return rot(f, sf.joint) * sf.anatomical;
    }
    std::optional<glm::dvec3> verticalFromTrunk() const;
    bool calibratePelvisAndThorax(SegmentCalibration& cal, bool& swapNeeded, bool allowSwap);
    /// A hinge and its two segments (see calibrateHinge).
    struct Hinge {
        int proximal, hinge, end;  ///< joints: hip, knee, ankle (shoulder, elbow, wrist); -1 when absent
        Segment upper, lower, parent;
        bool isKnee;  ///< bends backward (a knee) or forward (an elbow)
        std::string fallbackSentence;
    };
    /// Returns the number of frames where the hinge bent.
    std::size_t calibrateHinge(SegmentCalibration& cal, const Hinge& hinge);
    void calibrateLeg(SegmentCalibration& cal, Side side);
    void calibrateArm(SegmentCalibration& cal, Side side);
    void applyReferenceFrame(SegmentCalibration& cal, std::size_t frame) const;

    const Skeleton& m_s;
    JointRoleMap m_roles;
    const PoseCache& m_cache;
    MotionCalibrationOptions m_opt;
    std::vector<std::size_t> m_samples;
    glm::dvec3 m_vertical{0.0, 1.0, 0.0};
    bool m_thoraxFromPelvis = false;  ///< the shoulders' line disagreed with the hips and knees
};

std::optional<glm::dvec3> Calibrator::verticalFromTrunk() const {
    VecMean up;
    for (std::size_t f : m_samples)
        if (const auto u = trunkUp(f)) up.add(*u);
    return up.unit();
}

bool Calibrator::calibratePelvisAndThorax(SegmentCalibration& cal, bool& swapNeeded, bool allowSwap) {
    const int pelvis = role(Role::Pelvis), thorax = role(Role::Thorax);
    // Lines and axes seen from the pelvis joint (constant there for a rigid pelvis), averaged over frames.
    VecMean hipLine, shoulderLine, kneeAxes, elbowAxes, up, uprightTrunk;
    // Right-minus-left lines of the limbs' joints, for the side check (the knee, ankle, elbow and wrist
    // lines wander with the gait, but on average point to the side the names call right).
    std::array<VecMean, 4> limbLines;
    const std::array<Role, 4> limbRoles = {Role::Knee, Role::Ankle, Role::Elbow, Role::Wrist};
    const int ref = pelvis >= 0 ? pelvis : thorax;
    if (ref < 0) return false;
    for (std::size_t f : m_samples) {
        if (both(Role::Hip))
            hipLine.add(
                local(f, ref, pos(f, role(Role::Hip, Side::Right)) - pos(f, role(Role::Hip, Side::Left))));
        if (both(Role::Shoulder))
            shoulderLine.add(
                local(f, ref,
                      pos(f, role(Role::Shoulder, Side::Right)) - pos(f, role(Role::Shoulder, Side::Left))));
        for (std::size_t k = 0; k < limbRoles.size(); ++k)
            if (both(limbRoles[k]))
                limbLines[k].add(
                    local(f, ref,
                          pos(f, role(limbRoles[k], Side::Right)) - pos(f, role(limbRoles[k], Side::Left))));
        if (const auto u = trunkUp(f)) {
            up.add(local(f, ref, *u));
            // The pelvis's up is the trunk line (mid-hips to mid-shoulders) in the upright frames (trunk
            // within 30 deg of the vertical): bending over and lying down do not tilt it.
            if (angleDeg(*u, m_vertical) < 30.0) uprightTrunk.add(local(f, ref, *u));
        }
        for (Side side : kBothSides) {
            if (role(Role::Hip, side) >= 0 && role(Role::Knee, side) >= 0 && role(Role::Ankle, side) >= 0)
                if (const auto n = hingeAxis(f, role(Role::Hip, side), role(Role::Knee, side),
                                             role(Role::Ankle, side), true))
                    kneeAxes.add(local(f, ref, *n));
            const int wrist = role(Role::Elbow, side) >= 0
                                  ? distalJoint(role(Role::Elbow, side), role(Role::Wrist, side))
                                  : -1;
            if (role(Role::Shoulder, side) >= 0 && role(Role::Elbow, side) >= 0 && wrist >= 0)
                if (const auto n =
                        hingeAxis(f, role(Role::Shoulder, side), role(Role::Elbow, side), wrist, false))
                    elbowAxes.add(local(f, ref, *n));
        }
    }
    const auto hip = hipLine.unit(), sh = shoulderLine.unit(), knees = kneeAxes.unit(),
               elbows = elbowAxes.unit();
    // Swapped or mirrored sides: the hinges (knees bend backward, elbows forward) say right is where the
    // names say left. Each pair of a named line (right minus left hips, shoulders, knees, ankles, elbows,
    // wrists) and a hinge axis (knees, elbows) votes: opposite (beyond 135 deg) against, alike (within 45
    // deg) for; one broken line (Axis Neuron's hips) cannot outvote the others.
    {
        std::vector<std::optional<glm::dvec3>> named = {hip, sh};
        for (const VecMean& l : limbLines) named.push_back(l.unit());
        int against = 0, alike = 0;
        for (const auto& n : named)
            for (const auto& hinge : {knees, elbows}) {
                if (!n || !hinge) continue;
                const double a = angleDeg(*n, *hinge);
                if (a > 135.0) ++against;
                if (a < 45.0) ++alike;
            }
        if (allowSwap && against > alike) {
            swapNeeded = true;
            return false;
        }
    }
    std::optional<glm::dvec3> lateral = hip ? hip : sh;
    if (hip && sh && knees) {
        const double a1 = angleDeg(*hip, *sh), a2 = angleDeg(*hip, *knees), a3 = angleDeg(*sh, *knees);
        if (a1 > 45.0 && a2 > 45.0 && a3 <= 45.0) {
            lateral = glm::normalize(*sh + *knees);
            cal.checks.push_back(core::format(
                core::translate(
                    "kinema::core::MotionCalibration",
                    "the line between the hip joints lies %1 deg from the shoulders' line and %2 deg "
                    "from the knees' flexion axes: the pelvis's left-right axis is taken from the "
                    "shoulders and knees"),
                {wholeDegrees(a1), wholeDegrees(a2)}));
        } else if (a1 > 45.0 && a3 > 45.0 && a2 <= 45.0) {
            cal.checks.push_back(core::format(
                core::translate("kinema::core::MotionCalibration",
                                "the shoulders' line lies %1 deg from the hip line and the knees' axes: the "
                                "thorax's left-right axis is taken from the pelvis"),
                {wholeDegrees(a1)}));
            m_thoraxFromPelvis = true;
        }
    } else if (hip && sh && angleDeg(*hip, *sh) > 45.0) {
        cal.checks.push_back(core::format(
            core::translate(
                "kinema::core::MotionCalibration",
                "the line between the hip joints lies %1 deg from the shoulders' line (no bent knee to "
                "tell which is right): hip rotation may be off"),
            {wholeDegrees(angleDeg(*hip, *sh))}));
    }
    if (!lateral) {
        cal.messages.push_back(
            core::translate("kinema::core::MotionCalibration",
                            "cannot tell left from right: neither both hips nor both shoulders were found"));
        return false;
    }
    const glm::dvec3 upLocal = uprightTrunk.n >= kMinFrames && uprightTrunk.unit()
                                   ? *uprightTrunk.unit()
                                   : up.unit().value_or(glm::dvec3(0.0, 1.0, 0.0));
    if (!up.unit())
        cal.messages.push_back(
            core::translate("kinema::core::MotionCalibration",
                            "no trunk or legs to find the up direction: using the file's +Y"));
    const auto pelvisFrame = frameZY(*lateral, upLocal);
    if (!pelvisFrame) {
        cal.messages.push_back(core::translate("kinema::core::MotionCalibration",
                                               "the up direction is parallel to the left-right direction"));
        return false;
    }
    if (pelvis >= 0) setSegment(cal, Segment::Pelvis, pelvis, *pelvisFrame);
    if (thorax >= 0) {
        // Thorax: the shoulders' line and the trunk, seen from the thorax joint.
        VecMean tLine, tUp;
        for (std::size_t f : m_samples) {
            const glm::dvec3 pelvisLateral =
                pelvis >= 0 ? rot(f, pelvis) * (*pelvisFrame * glm::dvec3(0.0, 0.0, 1.0)) : glm::dvec3(0.0);
            if (both(Role::Shoulder) && !m_thoraxFromPelvis)
                tLine.add(local(
                    f, thorax,
                    pos(f, role(Role::Shoulder, Side::Right)) - pos(f, role(Role::Shoulder, Side::Left))));
            else if (pelvis >= 0)
                tLine.add(local(f, thorax, pelvisLateral));
            if (const auto u = trunkUp(f)) tUp.add(local(f, thorax, *u));
        }
        const auto tl = tLine.unit();
        const auto tf = tl ? frameZY(*tl, tUp.unit().value_or(glm::dvec3(0.0, 1.0, 0.0))) : std::nullopt;
        if (tf) setSegment(cal, Segment::Thorax, thorax, *tf);
    }
    return true;
}

// Two segments meeting at a hinge (thigh and shank at the knee, upper arm and forearm at the elbow): long
// axes from the joints' positions, the shared flexion axis from the frames where the hinge bends; a hinge
// that never bends takes the parent segment's frame (pelvis, thorax) swung onto the bones, and says so.
std::size_t Calibrator::calibrateHinge(SegmentCalibration& cal, const Hinge& h) {
    if (h.proximal < 0) return 0;
    const int hingePoint = distalJoint(h.proximal, h.hinge);
    if (hingePoint < 0) return 0;
    const int endPoint = h.hinge >= 0 ? distalJoint(h.hinge, h.end) : -1;
    QuatMean upperMean, lowerMean;
    if (h.hinge >= 0 && endPoint >= 0)
        for (std::size_t f : m_samples) {
            const auto n = hingeAxis(f, h.proximal, h.hinge, endPoint, h.isKnee);
            if (!n) continue;
            const auto gu = frameYZ(pos(f, h.proximal) - pos(f, h.hinge), *n);
            const auto gl = frameYZ(pos(f, h.hinge) - pos(f, endPoint), *n);
            if (!gu || !gl) continue;
            upperMean.add(glm::conjugate(rot(f, h.proximal)) * *gu);
            lowerMean.add(glm::conjugate(rot(f, h.hinge)) * *gl);
        }
    if (upperMean.count() >= kMinFrames) {
        setSegment(cal, h.upper, h.proximal, *upperMean.mean());
        if (h.hinge >= 0) setSegment(cal, h.lower, h.hinge, *lowerMean.mean());
        return upperMean.count();
    }
    if (cal.segment(h.parent).joint < 0) return upperMean.count();
    cal.checks.push_back(h.fallbackSentence);
    // One segment (`seg`, moved by `joint`) from `from`'s world frame swung onto the bone joint -> distal.
    auto swungMean = [&](Segment seg, int joint, int distal, Segment from) {
        QuatMean m;
        for (std::size_t f : m_samples)
            if (glm::length(pos(f, joint) - pos(f, distal)) > 1e-9)
                m.add(glm::conjugate(rot(f, joint)) *
                      swungOnto(worldFrame(cal, from, f), pos(f, joint) - pos(f, distal)));
        if (m.mean()) setSegment(cal, seg, joint, *m.mean());
        return m.mean().has_value();
    };
    if (swungMean(h.upper, h.proximal, hingePoint, h.parent) && h.hinge >= 0 && endPoint >= 0)
        swungMean(h.lower, h.hinge, endPoint, h.upper);
    return upperMean.count();
}

void Calibrator::calibrateLeg(SegmentCalibration& cal, Side side) {
    const int hip = role(Role::Hip, side), knee = role(Role::Knee, side), ankle = role(Role::Ankle, side);
    const bool left = side == Side::Left;
    const auto sideIndex = static_cast<std::size_t>(side);
    const Segment shank = sided(Segment::ShankLeft, side), foot = sided(Segment::FootLeft, side);
    cal.neutral.bentKneeFrames[sideIndex] = calibrateHinge(
        cal,
        {hip, knee, ankle, sided(Segment::ThighLeft, side), shank, Segment::Pelvis, true,
         left ? core::translate("kinema::core::MotionCalibration",
                                "the left knee never bends more than 20 deg: the left thigh's and shank's "
                                "axes are taken from the pelvis")
              : core::translate("kinema::core::MotionCalibration",
                                "the right knee never bends more than 20 deg: the right thigh's and shank's "
                                "axes are taken from the pelvis")});
    if (ankle < 0 || cal.segment(shank).joint < 0) return;
    // Foot: levelled in the frames where it stands flat (ankle and toe both near the floor they stand on,
    // both slow).
    const int toe = distalJoint(ankle, role(Role::Toe, side));
    if (toe < 0) return;
    double legLength = 0.0, footLength = 0.0;
    std::vector<double> ankleHeights, toeHeights;
    for (std::size_t f : m_samples) {
        legLength += glm::length(pos(f, hip) - pos(f, knee)) + glm::length(pos(f, knee) - pos(f, ankle));
        footLength += glm::length(pos(f, toe) - pos(f, ankle));
        ankleHeights.push_back(glm::dot(pos(f, ankle), m_vertical));
        toeHeights.push_back(glm::dot(pos(f, toe), m_vertical));
    }
    // The floor each point stands on: its lowest height, or (second try) its 5th-percentile height, for a
    // capture whose lowest moment is a kneel or a stumble.
    auto quantile = [](std::vector<double> v, std::size_t k) {
        std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
        return v[k];
    };
    const std::array<double, 2> lowAnkle = {quantile(ankleHeights, 0),
                                            quantile(ankleHeights, ankleHeights.size() / 20)};
    const std::array<double, 2> lowToe = {quantile(toeHeights, 0),
                                          quantile(toeHeights, toeHeights.size() / 20)};
    legLength /= static_cast<double>(m_samples.size());
    footLength /= static_cast<double>(m_samples.size());
    const std::size_t n = m_cache.frameCount();
    QuatMean footMean;
    // Flat: ankle and toe each within a tenth of the foot's length of their floor (the foot pitched by at
    // most about 6 degrees from how it stands), both slower than a fifth of a leg length a second. Tried
    // with the lowest heights as the floor, then the 5th percentiles, then twice as lenient.
    struct Try {
        std::size_t floor;
        double slack;
    };
    for (const Try t : {Try{0, 1.0}, Try{1, 1.0}, Try{1, 2.0}}) {
        for (std::size_t f : m_samples) {
            const std::size_t g = f + 1 < n ? f + 1 : (f > 0 ? f - 1 : f);
            const double ha = glm::dot(pos(f, ankle), m_vertical), ht = glm::dot(pos(f, toe), m_vertical);
            if (ha - lowAnkle[t.floor] > 0.1 * t.slack * footLength ||
                ht - lowToe[t.floor] > 0.1 * t.slack * footLength)
                continue;
            if (g != f && m_opt.frameTimeSeconds > 0.0) {
                const double speed = std::max(glm::length(pos(g, ankle) - pos(f, ankle)),
                                              glm::length(pos(g, toe) - pos(f, toe))) /
                                     m_opt.frameTimeSeconds;
                if (speed > 0.2 * t.slack * legLength) continue;
            }
            glm::dvec3 forward = pos(f, toe) - pos(f, ankle);
            forward -= glm::dot(forward, m_vertical) * m_vertical;
            if (glm::length(forward) < 1e-6 * legLength) continue;
            const auto g2 = frameYZ(m_vertical, glm::cross(forward, m_vertical));
            if (g2) footMean.add(glm::conjugate(rot(f, ankle)) * *g2);
        }
        if (footMean.count() >= kMinFrames) break;
        footMean = QuatMean();
    }
    cal.neutral.flatFootFrames[sideIndex] = footMean.count();
    if (footMean.count() >= kMinFrames) {
        setSegment(cal, foot, ankle, *footMean.mean());
        return;
    }
    cal.checks.push_back(
        left ? core::translate("kinema::core::MotionCalibration",
                               "the left foot is never flat on the floor: the left ankle's zero "
                               "is its mean position over the motion")
             : core::translate("kinema::core::MotionCalibration",
                               "the right foot is never flat on the floor: the right ankle's zero "
                               "is its mean position over the motion"));
    QuatMean fm;
    for (std::size_t f : m_samples) fm.add(glm::conjugate(rot(f, ankle)) * worldFrame(cal, shank, f));
    if (fm.mean()) setSegment(cal, foot, ankle, *fm.mean());
}

void Calibrator::calibrateArm(SegmentCalibration& cal, Side side) {
    cal.neutral.bentElbowFrames[static_cast<std::size_t>(side)] = calibrateHinge(
        cal,
        {role(Role::Shoulder, side), role(Role::Elbow, side), role(Role::Wrist, side),
         sided(Segment::UpperArmLeft, side), sided(Segment::ForearmLeft, side), Segment::Thorax, false,
         side == Side::Left ? core::translate("kinema::core::MotionCalibration",
                                              "the left elbow never bends more than 20 deg: the left arm's "
                                              "axes are taken from the thorax")
                            : core::translate("kinema::core::MotionCalibration",
                                              "the right elbow never bends more than 20 deg: the right arm's "
                                              "axes are taken from the thorax")});
}

void Calibrator::applyReferenceFrame(SegmentCalibration& cal, std::size_t frame) const {
    // Proximal to distal: each distal segment takes its proximal neighbour's frame at `frame`, so the joint
    // reads zero there. The shoulder keeps its geometric elevation (a T-pose still reads 90 abduction).
    const std::array<std::pair<Segment, Segment>, 8> chain = {
        {{Segment::Pelvis, Segment::ThighLeft},
         {Segment::Pelvis, Segment::ThighRight},
         {Segment::ThighLeft, Segment::ShankLeft},
         {Segment::ThighRight, Segment::ShankRight},
         {Segment::ShankLeft, Segment::FootLeft},
         {Segment::ShankRight, Segment::FootRight},
         {Segment::UpperArmLeft, Segment::ForearmLeft},
         {Segment::UpperArmRight, Segment::ForearmRight}}};
    for (const auto& [prox, dist] : chain) {
        const SegmentFrame& p = cal.segment(prox);
        SegmentFrame& d = cal.segments[static_cast<std::size_t>(dist)];
        if (p.joint < 0 || d.joint < 0) continue;
        d.anatomical =
            glm::normalize(glm::conjugate(rot(frame, d.joint)) * rot(frame, p.joint) * p.anatomical);
    }
}

SegmentCalibration Calibrator::run(bool allowSwap) {
    SegmentCalibration cal;
    cal.roles = m_roles;
    cal.neutral.kind = Neutral::Kind::Motion;
    cal.neutral.sampledFrames = m_samples.size();
    noteMissingRoles(cal, m_roles);
    if (m_s.jointCount() == 0 || m_samples.empty()) {
        cal.messages.push_back(
            m_s.jointCount() == 0
                ? core::translate("kinema::core::MotionCalibration", "the skeleton has no joints")
                : core::translate("kinema::core::MotionCalibration", "the motion has no frames"));
        return cal;
    }
    if (const auto v = verticalFromTrunk()) m_vertical = snapToAxis(*v);
    cal.neutral.vertical = m_vertical;
    bool swap = false;
    if (!calibratePelvisAndThorax(cal, swap, allowSwap)) {
        if (swap) {
            Calibrator other(m_s, swapSides(m_roles), m_cache, m_opt);
            SegmentCalibration swapped = other.run(false);
            swapped.sidesSwapped = true;
            swapped.checks.insert(
                swapped.checks.begin(),
                core::translate("kinema::core::MotionCalibration",
                                "the knees bend forward for the facing the joint names imply: the file is "
                                "mirrored or its sides are swapped, so the joints named left are analysed as "
                                "the right side and those named right as the left"));
            return swapped;
        }
    }
    for (Side side : kBothSides) {
        calibrateLeg(cal, side);
        calibrateArm(cal, side);
    }
    // Body axes at the first sampled frame (for display).
    if (cal.segment(Segment::Pelvis).joint >= 0 || cal.segment(Segment::Thorax).joint >= 0) {
        const Segment body = cal.segment(Segment::Pelvis).joint >= 0 ? Segment::Pelvis : Segment::Thorax;
        const glm::dquat w = worldFrame(cal, body, m_samples.front());
        cal.forward = w * glm::dvec3(1.0, 0.0, 0.0);
        cal.up = w * glm::dvec3(0.0, 1.0, 0.0);
        cal.right = w * glm::dvec3(0.0, 0.0, 1.0);
    }
    markAvailability(cal);
    const Neutral& nt = cal.neutral;
    cal.neutral.description = core::format(
        core::translate(
            "kinema::core::MotionCalibration",
            "from the motion: knee axes from %1/%2 bent frames, elbow axes from %3/%4, feet level in "
            "%5/%6 flat frames (left/right, of %7 examined), vertical %8"),
        {std::to_string(nt.bentKneeFrames[0]), std::to_string(nt.bentKneeFrames[1]),
         std::to_string(nt.bentElbowFrames[0]), std::to_string(nt.bentElbowFrames[1]),
         std::to_string(nt.flatFootFrames[0]), std::to_string(nt.flatFootFrames[1]),
         std::to_string(nt.sampledFrames), axisName(nt.vertical)});
    if (m_opt.referenceFrame && *m_opt.referenceFrame < m_cache.frameCount()) {
        applyReferenceFrame(cal, *m_opt.referenceFrame);
        cal.referenceFrame = m_opt.referenceFrame;
        cal.neutral.kind = Neutral::Kind::ReferenceFrame;
        cal.neutral.referenceFrame = m_opt.referenceFrame;
        cal.neutral.description = core::format(
            core::translate("kinema::core::MotionCalibration",
                            "frame %1 (every joint reads zero there but the shoulder's elevation); axes %2"),
            {std::to_string(*m_opt.referenceFrame), cal.neutral.description});
    }
    return cal;
}

}  // namespace

std::string_view toString(Neutral::Kind kind) {
    switch (kind) {
        case Neutral::Kind::Motion:
            return "motion";
        case Neutral::Kind::ReferenceFrame:
            return "reference_frame";
        case Neutral::Kind::Construction:
            return "construction";
        case Neutral::Kind::RestPose:
            break;
    }
    return "rest_pose";
}

SegmentCalibration calibrateFromMotion(const Skeleton& skeleton, const JointRoleMap& roles,
                                       const PoseCache& poses, const MotionCalibrationOptions& options) {
    if (poses.frameCount() == 0 || poses.jointCount() != skeleton.jointCount()) {
        SegmentCalibration cal = calibrateSegments(skeleton, roles);
        cal.messages.push_back(
            core::translate("kinema::core::MotionCalibration",
                            "no motion to calibrate on: the zero-channel rest pose is the neutral"));
        return cal;
    }
    return Calibrator(skeleton, roles, poses, options).run(true);
}

bool isKinemaSkeleton(const Skeleton& skeleton) {
    const Skeleton reference = makeDefaultSkeleton();
    if (skeleton.jointCount() != reference.jointCount() || skeleton.jointCount() == 0) return false;
    const double ref = glm::length(reference.joint(0).offset);
    const double scale = glm::length(skeleton.joint(0).offset) / ref;
    if (!(scale > 0.0)) return false;
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const Joint& a = skeleton.joint(j);
        const Joint& b = reference.joint(j);
        if (a.name != b.name || a.parent != b.parent || a.channels != b.channels ||
            a.isEndSite != b.isEndSite)
            return false;
        if (glm::length(a.offset - scale * b.offset) > 1e-6 * ref * scale) return false;
    }
    return true;
}

}  // namespace kinema::core
