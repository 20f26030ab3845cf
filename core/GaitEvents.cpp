#include "core/GaitEvents.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/GaitCycles.h"
#include "core/GaitEventsDetail.h"
#include "core/Translate.h"

namespace kinema::core {

namespace detail {

GaitJoints gaitJoints(const Skeleton& skeleton, const SegmentCalibration& calibration) {
    GaitJoints j;
    const JointRoleMap& roles = calibration.roles;
    const auto valid = [&](int joint) { return joint >= 0 && joint < skeleton.jointCount() ? joint : -1; };
    j.pelvis = valid(roles.joint(Role::Pelvis));
    j.hasToes = true;
    for (Side side : kBothSides) {
        const auto s = static_cast<std::size_t>(side);
        j.hip[s] = valid(roles.joint(Role::Hip, side));
        j.ankle[s] = valid(roles.joint(Role::Ankle, side));
        j.toe[s] = valid(roles.joint(Role::Toe, side));
        // The toe's tip leaves the floor last: the toe joint's child (its End Site) when it has a length.
        if (j.toe[s] >= 0)
            for (int c : skeleton.children(j.toe[s]))
                if (glm::length(skeleton.joint(c).offset) > 0.0) {
                    j.toe[s] = c;
                    break;
                }
        if (j.ankle[s] >= 0 && j.toe[s] < 0) {
            // No toe role: the foot's tip is the ankle's child (often an End Site) when it has a length.
            for (int c : skeleton.children(j.ankle[s]))
                if (glm::length(skeleton.joint(c).offset) > 0.0) {
                    j.toe[s] = c;
                    break;
                }
        }
        if (j.toe[s] < 0 || j.toe[s] == j.ankle[s]) {
            j.toe[s] = j.ankle[s];
            j.hasToes = false;
        }
    }
    if (j.pelvis < 0) j.pelvis = j.hip[0] >= 0 ? skeleton.joint(j.hip[0]).parent : -1;
    if (j.pelvis < 0) j.pelvis = j.hip[0];
    return j;
}

glm::dvec3 worldUp(const SegmentCalibration& calibration) {
    const glm::dvec3 v = calibration.neutral.vertical;
    const double len = glm::length(v);
    return len > 1e-12 && std::isfinite(len) ? v / len : glm::dvec3(0.0, 1.0, 0.0);
}

double legLength(const PoseCache& poses, const GaitJoints& joints) {
    const std::size_t n = poses.frameCount();
    if (!joints.hasFeet() || n == 0) return 0.0;
    const std::size_t step = std::max<std::size_t>(1, n / 512);
    std::vector<double> lengths;
    for (std::size_t f = 0; f < n; f += step)
        for (std::size_t s = 0; s < 2; ++s) {
            const int top = joints.hip[s] >= 0 ? joints.hip[s] : joints.pelvis;
            if (top >= 0) lengths.push_back(glm::length(poses.position(f, top) - poses.position(f, joints.ankle[s])));
        }
    if (lengths.empty()) return 0.0;
    std::nth_element(lengths.begin(), lengths.begin() + static_cast<long>(lengths.size() / 2), lengths.end());
    return lengths[lengths.size() / 2];
}

std::vector<glm::dvec3> pelvisVelocity(const PoseCache& poses, int pelvis, const glm::dvec3& up,
                                       double frameTimeSeconds, double windowSeconds) {
    const std::size_t n = poses.frameCount();
    std::vector<glm::dvec3> v(n, glm::dvec3(0.0));
    if (pelvis < 0 || n < 2 || !(frameTimeSeconds > 0.0)) return v;
    const auto half = static_cast<std::size_t>(std::max(1.0, std::round(0.5 * windowSeconds / frameTimeSeconds)));
    for (std::size_t f = 0; f < n; ++f) {
        const std::size_t a = f > half ? f - half : 0, b = std::min(n - 1, f + half);
        glm::dvec3 d = poses.position(b, pelvis) - poses.position(a, pelvis);
        d -= glm::dot(d, up) * up;
        v[f] = d / (static_cast<double>(b - a) * frameTimeSeconds);
    }
    return v;
}

std::vector<glm::dvec3> walkingDirectionsOf(const std::vector<glm::dvec3>& velocity, double minSpeed,
                                            const glm::dvec3& fallback) {
    const std::size_t n = velocity.size();
    std::vector<glm::dvec3> d(n, glm::dvec3(0.0));
    std::vector<char> ok(n, 0);
    for (std::size_t f = 0; f < n; ++f) {
        const double s = glm::length(velocity[f]);
        if (s > minSpeed && s > 0.0) {
            d[f] = velocity[f] / s;
            ok[f] = 1;
        }
    }
    // Frames that hardly move take the direction of the nearest one that moves (forward, then backward).
    std::ptrdiff_t last = -1;
    for (std::size_t f = 0; f < n; ++f) {
        if (ok[f]) last = static_cast<std::ptrdiff_t>(f);
        else if (last >= 0) d[f] = d[static_cast<std::size_t>(last)];
    }
    std::ptrdiff_t next = -1;
    for (std::size_t f = n; f-- > 0;) {
        if (ok[f]) next = static_cast<std::ptrdiff_t>(f);
        else if (next >= 0 && (last < 0 || glm::length(d[f]) == 0.0)) d[f] = d[static_cast<std::size_t>(next)];
    }
    const double fl = glm::length(fallback);
    for (auto& x : d)
        if (glm::length(x) == 0.0) x = fl > 0.0 ? fallback / fl : glm::dvec3(0.0, 0.0, 1.0);
    return d;
}

}  // namespace detail

namespace {

using detail::GaitJoints;

// Thresholds, relative to the leg length L (hip to ankle) and the walk's own speed.
constexpr double kStrideSeconds = 1.1;        // a stride of normal walking: the pelvis's speed is averaged over it
constexpr double kStandingLegsPerS = 0.3;     // the pelvis slower than 0.3 L/s stands
constexpr double kSteadyFraction = 0.55;      // slower than this fraction of the walk's median speed: starting, stopping
constexpr double kContactHeightLegs = 0.05;   // a foot point this close to its floor may be in contact
constexpr double kContactSpeedFraction = 0.5;  // ... when slower than this fraction of the walking speed
constexpr double kOffSpeedFraction = 0.25;    // the toe leaves the floor when faster than this fraction
constexpr double kLandedDecel = 4.0;          // walking speeds per second: the heel's fall has ended
constexpr double kLiftAccel = 8.0;            // walking speeds per second: the toe's swing has begun
constexpr double kMinStrideLegs = 0.4;        // a stride moves the foot forward by at least this
constexpr double kZeniOnlyConfidence = 0.35;  // an event the contact signal does not confirm
constexpr double kRunningMaxFootOffPct = 45.0;  // running: foot off before this percent of the cycle

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    const auto k = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
    return v[k];
}

double median(std::vector<double> v) { return percentile(std::move(v), 0.5); }

// Alternating extrema that stand out by more than `delta` from the extrema beside them (a zig-zag
// filter), with parabolic sub-frame timing; none at the clip's first or last frame.
std::vector<double> extrema(const std::vector<double>& x, double delta, bool maxima) {
    std::vector<double> out;
    const std::size_t n = x.size();
    if (n < 3 || !(delta > 0.0)) return out;
    std::size_t hi = 0, lo = 0;
    int trend = 0;  // +1 rising (looking for a maximum), -1 falling
    const auto emit = [&](std::size_t i, bool isMax) {
        if (isMax != maxima || i == 0 || i + 1 >= n) return;
        const double a = x[i - 1], b = x[i], c = x[i + 1], den = a - 2.0 * b + c;
        const double shift = std::abs(den) > 1e-300 ? std::clamp(0.5 * (a - c) / den, -0.5, 0.5) : 0.0;
        out.push_back(static_cast<double>(i) + shift);
    };
    for (std::size_t i = 1; i < n; ++i) {
        if (x[i] > x[hi]) hi = i;
        if (x[i] < x[lo]) lo = i;
        if (trend >= 0 && x[hi] - x[i] > delta) {
            if (trend > 0 || hi > 0) emit(hi, true);
            trend = -1;
            lo = i;
        } else if (trend <= 0 && x[i] - x[lo] > delta) {
            if (trend < 0 || lo > 0) emit(lo, false);
            trend = 1;
            hi = i;
        }
    }
    // The last extremum, cut short by the clip's end: kept when it is a clear turn already.
    if (trend >= 0 && hi + 2 < n && x[hi] - x[n - 1] > 0.25 * delta) emit(hi, true);
    if (trend <= 0 && lo + 2 < n && x[n - 1] - x[lo] > 0.25 * delta) emit(lo, false);
    return out;
}

// What the contact signal says about one foot: frames in contact and the sub-frame times it starts and ends.
struct Contact {
    std::vector<char> inContact;
    std::vector<double> strikes, offs;
};

Contact footContact(const PoseCache& poses, int ankle, int toe, const glm::dvec3& up, double dt, double leg,
                    const std::vector<double>& walkSpeed) {
    const std::size_t n = poses.frameCount();
    Contact c;
    c.inContact.assign(n, 0);
    const int points[2] = {ankle, toe};
    std::vector<double> height[2], speed[2];
    const auto k = static_cast<std::size_t>(std::max(1.0, std::round(0.01 / dt)));
    for (int p = 0; p < 2; ++p) {
        height[p].resize(n);
        speed[p].resize(n);
        for (std::size_t f = 0; f < n; ++f) {
            height[p][f] = glm::dot(poses.position(f, points[p]), up);
            const std::size_t a = f > k ? f - k : 0, b = std::min(n - 1, f + k);
            glm::dvec3 d = poses.position(b, points[p]) - poses.position(a, points[p]);
            d -= glm::dot(d, up) * up;
            speed[p][f] = b > a ? glm::length(d) / (static_cast<double>(b - a) * dt) : 0.0;
        }
        const double floor = percentile(height[p], 0.05);
        for (double& h : height[p]) h -= floor;
    }
    const double hTol = kContactHeightLegs * leg;
    const auto vTol = [&](std::size_t f) {
        return kContactSpeedFraction * std::max(walkSpeed[f], 0.5 * kStandingLegsPerS * leg);
    };
    const auto pointIn = [&](int p, std::size_t f) { return height[p][f] < hTol && speed[p][f] < vTol(f); };
    for (std::size_t f = 0; f < n; ++f) c.inContact[f] = pointIn(0, f) || pointIn(1, f);
    // Close gaps and drop flickers shorter than 40 ms.
    const auto shortRun = static_cast<std::size_t>(std::max(1.0, std::round(0.04 / dt)));
    for (int pass = 0; pass < 2; ++pass) {
        const char value = pass == 0 ? 0 : 1;
        for (std::size_t f = 0; f < n;) {
            std::size_t e = f;
            while (e < n && c.inContact[e] == value) ++e;
            if (e > f && f > 0 && e < n && e - f <= shortRun) std::fill(c.inContact.begin() + static_cast<long>(f),
                                                                       c.inContact.begin() + static_cast<long>(e), 1 - value);
            f = std::max(e, f + 1);
        }
    }
    // Sub-frame: where the speed of the point that changed crossed the threshold.
    const auto crossing = [&](std::size_t before, std::size_t after, int p) {
        const double a = speed[p][before] - vTol(before), b = speed[p][after] - vTol(after);
        if ((a > 0.0) == (b > 0.0) || a == b) return static_cast<double>(after > before ? after : before);
        return static_cast<double>(before) + (after > before ? 1.0 : -1.0) * a / (a - b);
    };
    for (std::size_t f = 1; f < n; ++f) {
        if (c.inContact[f] && !c.inContact[f - 1]) {
            // The heel has landed where the ankle's speed, past the crossing, stops falling fast: its
            // deceleration below kLandedDecel walking speeds per second (within 0.1 s).
            double strike = crossing(f - 1, f, pointIn(0, f) ? 0 : 1);
            const auto limit = static_cast<std::size_t>(std::ceil(strike + 0.1 / dt));
            for (auto g = static_cast<std::size_t>(std::ceil(strike)); g + 1 < n && g <= limit; ++g) {
                const double fall = (speed[0][g] - speed[0][g + 1]) / dt, allowed = kLandedDecel * vTol(g) / kContactSpeedFraction;
                if (fall < allowed) {
                    const double before = g > 0 ? (speed[0][g - 1] - speed[0][g]) / dt : fall;
                    strike = static_cast<double>(g) - (before > fall ? std::clamp((allowed - fall) / (before - fall), 0.0, 1.0) : 0.0);
                    break;
                }
            }
            // A heel whose speed falls in two stages (a steep fall, a short plateau or bump, a slower fall to
            // the stance) lands at the end of the steep stage: look back up to 80 ms for an earlier knee
            // where the ankle is already near the floor and slower than the walking speed.
            const auto back = static_cast<std::size_t>(std::round(0.08 / dt));
            const auto fallAt = [&](std::size_t g) { return (speed[0][g] - speed[0][g + 1]) / dt; };
            for (auto g = static_cast<std::size_t>(std::max(1.0, std::floor(strike) - static_cast<double>(back)));
                 g + 1 < n && static_cast<double>(g) + 1.0 < strike; ++g) {
                const double allowed = kLandedDecel * vTol(g) / kContactSpeedFraction;
                if (height[0][g] < 2.0 * hTol && speed[0][g] < vTol(g) / kContactSpeedFraction &&
                    fallAt(g) < allowed && fallAt(g - 1) >= allowed) {
                    const double before = fallAt(g - 1), fall = fallAt(g);
                    strike = static_cast<double>(g) - std::clamp((allowed - fall) / (before - fall), 0.0, 1.0);
                    break;
                }
            }
            c.strikes.push_back(strike);
        } else if (!c.inContact[f] && c.inContact[f - 1]) {
            // The toe leaves the floor where its speed first rises past a quarter of the walking speed
            // (found backward from the end of contact, within 0.15 s).
            const int p = pointIn(1, f - 1) ? 1 : 0;
            double off = crossing(f - 1, f, p);
            const auto limit = static_cast<std::size_t>(std::round(0.15 / dt));
            for (std::size_t g = f - 1; g > 0 && g + limit >= f; --g)
                if (speed[p][g] < kOffSpeedFraction * vTol(g) / kContactSpeedFraction) {
                    const double a = speed[p][g], b = speed[p][g + 1], t = kOffSpeedFraction * vTol(g) / kContactSpeedFraction;
                    off = static_cast<double>(g) + (b > a ? std::clamp((t - a) / (b - a), 0.0, 1.0) : 0.0);
                    break;
                }
            // ... then to the start of its steep rise: the first frame, up to the end of contact, where it
            // accelerates by more than kLiftAccel walking speeds per second.
            const auto span = static_cast<std::size_t>(std::max(1.0, std::round(0.017 / dt)));
            for (auto g = static_cast<std::size_t>(std::max(0.0, std::floor(off))); g + span < n && g <= f; ++g) {
                const double rise = (speed[p][g + span] - speed[p][g]) / (static_cast<double>(span) * dt), wanted = kLiftAccel * vTol(g) / kContactSpeedFraction;
                if (rise >= wanted && static_cast<double>(g) >= std::floor(off)) {
                    off = std::max(off, static_cast<double>(g));
                    break;
                }
            }
            c.offs.push_back(off);
        }
    }
    return c;
}

// One kind of event of one foot: contact times confirmed by Zeni's extrema (timing from contact,
// confidence from how well the two agree after removing their median offset); Zeni's alone, shifted by that
// offset, where contact says nothing.
void combine(const std::vector<double>& contact, const std::vector<double>& zeni, double window, Side side,
             GaitEventKind kind, std::vector<GaitEvent>& out) {
    std::vector<int> match(zeni.size(), -1);
    std::vector<double> offsets;
    for (std::size_t z = 0; z < zeni.size(); ++z) {
        double best = window;
        for (std::size_t c = 0; c < contact.size(); ++c)
            if (std::abs(contact[c] - zeni[z]) < best) {
                best = std::abs(contact[c] - zeni[z]);
                match[z] = static_cast<int>(c);
            }
        if (match[z] >= 0) offsets.push_back(contact[static_cast<std::size_t>(match[z])] - zeni[z]);
    }
    const double bias = offsets.empty() ? 0.0 : median(offsets);
    for (std::size_t z = 0; z < zeni.size(); ++z) {
        GaitEvent e;
        e.side = side;
        e.kind = kind;
        if (match[z] >= 0) {
            e.frame = contact[static_cast<std::size_t>(match[z])];
            e.confidence = std::clamp(1.0 - std::abs(e.frame - zeni[z] - bias) / window, 0.1, 1.0);
        } else {
            e.frame = zeni[z] + bias;
            e.confidence = kZeniOnlyConfidence;
        }
        out.push_back(e);
    }
}

// Frames left out, as labelled runs.
enum Label : char { Ok = 0, Reference, Standing, Turning, Slow, NotWalking };

std::vector<GaitSpan> spansOf(const std::vector<char>& label) {
    std::vector<GaitSpan> spans;
    const std::size_t n = label.size();
    for (std::size_t f = 0; f < n;) {
        std::size_t e = f;
        while (e < n && label[e] == label[f]) ++e;
        if (label[f] != Ok) {
            GaitSpan s{f, e, ""};
            switch (label[f]) {
            case Reference: s.reason = "reference pose"; break;
            case Standing: s.reason = "standing"; break;
            case Turning: s.reason = "turning"; break;
            case NotWalking: s.reason = "not walking"; break;
            default: {
                const bool fromStill = f == 0 || label[f - 1] == Standing || label[f - 1] == Reference;
                const bool toStill = e == n || label[e] == Standing;
                s.reason = fromStill && !toStill ? "starting" : (!fromStill && toStill ? "stopping" : "slowing down");
            }
            }
            spans.push_back(std::move(s));
        }
        f = e;
    }
    return spans;
}

}  // namespace

GaitEventDetection detectGaitEvents(const Skeleton& skeleton, const PoseCache& poses,
                                    const SegmentCalibration& calibration, const GaitEventOptions& options) {
    GaitEventDetection r;
    r.method =
        core::translate("kinema::core::GaitEvents",
                        "foot contact (height above the floor and horizontal speed, relative to the leg "
                        "length) for timing, confirmed by Zeni 2008 (heel and toe relative to the pelvis "
                        "along the walking direction)");
    const GaitJoints joints = detail::gaitJoints(skeleton, calibration);
    const std::size_t n = poses.frameCount();
    const double dt = options.frameTimeSeconds;
    if (!joints.hasFeet() || joints.pelvis < 0 || poses.jointCount() != skeleton.jointCount()) {
        r.messages.push_back(core::translate(
            "kinema::core::GaitEvents", "the skeleton has no feet: ankles not found, so no gait events"));
        return r;
    }
    if (!(dt > 0.0) || !std::isfinite(dt) || static_cast<double>(n) * dt < 1.0) {
        r.messages.push_back(core::translate("kinema::core::GaitEvents",
                                             "the capture is too short for gait analysis (under a second)"));
        return r;
    }
    const glm::dvec3 up = detail::worldUp(calibration);
    const double leg = detail::legLength(poses, joints);
    if (!(leg > 0.0) || !std::isfinite(leg)) {
        r.messages.push_back(core::translate("kinema::core::GaitEvents",
                                             "no walking found: the legs have no length in the motion"));
        return r;
    }

    std::vector<char> label(n, Ok);
    // A leading reference pose (T-pose) or a jump in the data: a foot or the pelvis leaping by more than a
    // quarter of a leg between two frames, far beyond its usual step.
    {
        std::vector<double> jump(n - 1);
        for (std::size_t f = 0; f + 1 < n; ++f) {
            double d = glm::length(poses.position(f + 1, joints.pelvis) - poses.position(f, joints.pelvis));
            for (int a : joints.ankle) d = std::max(d, glm::length(poses.position(f + 1, a) - poses.position(f, a)));
            jump[f] = d;
        }
        const double usual = median(jump);
        for (std::size_t f = 0; f + 1 < n; ++f)
            if (jump[f] > 0.25 * leg && jump[f] > 10.0 * usual) {
                if (f < n / 20) std::fill(label.begin(), label.begin() + static_cast<long>(f + 1), Reference);
                else label[f] = label[f + 1] = Reference;
            }
    }
    std::size_t firstGood = 0;
    while (firstGood < n && label[firstGood] == Reference) ++firstGood;

    // Walking direction and speed: the pelvis's horizontal velocity averaged over a stride.
    std::vector<glm::dvec3> velocity = detail::pelvisVelocity(poses, joints.pelvis, up, dt, kStrideSeconds);
    if (firstGood > 0 && firstGood + 1 < n) {
        // Windows that reach into the reference pose start after it.
        const auto halfStride = static_cast<std::size_t>(std::max(1.0, std::round(0.5 * kStrideSeconds / dt)));
        for (std::size_t f = 0; f < std::min(n, firstGood + halfStride); ++f) {
            const std::size_t a = std::max(firstGood, f > halfStride ? f - halfStride : 0),
                              b = std::min(n - 1, std::max(f, firstGood) + halfStride);
            glm::dvec3 d = poses.position(b, joints.pelvis) - poses.position(a, joints.pelvis);
            d -= glm::dot(d, up) * up;
            velocity[f] = b > a ? d / (static_cast<double>(b - a) * dt) : glm::dvec3(0.0);
        }
    }
    std::vector<double> speed(n);
    for (std::size_t f = 0; f < n; ++f) speed[f] = glm::length(velocity[f]);
    const std::vector<glm::dvec3> dir =
        detail::walkingDirectionsOf(velocity, kStandingLegsPerS * leg, calibration.forward);

    std::vector<double> moving;
    for (std::size_t f = 0; f < n; ++f)
        if (label[f] == Ok && speed[f] >= kStandingLegsPerS * leg) moving.push_back(speed[f]);
    const double walkSpeed = median(moving);
    const auto half = static_cast<std::size_t>(std::max(1.0, std::round(0.25 / dt)));
    for (std::size_t f = 0; f < n; ++f) {
        if (label[f] != Ok) continue;
        if (speed[f] < kStandingLegsPerS * leg) {
            label[f] = Standing;
            continue;
        }
        const std::size_t a = f > half ? f - half : 0, b = std::min(n - 1, f + half);
        const double cosTurn = std::clamp(glm::dot(dir[a], dir[b]), -1.0, 1.0);
        const double rate = glm::degrees(std::acos(cosTurn)) / (static_cast<double>(b - a) * dt);
        if (speed[f] < kSteadyFraction * walkSpeed) label[f] = Slow;
        else if (rate > options.maxTurnRateDegPerS) label[f] = Turning;
    }
    std::size_t walkingFrames = 0;
    for (char l : label) walkingFrames += l == Ok;
    if (moving.empty() || static_cast<double>(walkingFrames) * dt < 0.5 * kStrideSeconds) {
        r.excluded = spansOf(label);
        r.messages.push_back(
            moving.empty() ? core::translate("kinema::core::GaitEvents",
                                             "no walking found: the pelvis does not move (standing, or "
                                             "jumping or dancing in place)")
                           : core::translate("kinema::core::GaitEvents",
                                             "no walking found: the pelvis does not move forward steadily "
                                             "(jumping or dancing in place, or turning all the time)"));
        return r;
    }

    // Events per foot.
    std::vector<Contact> contacts;
    for (std::size_t s = 0; s < 2; ++s) {
        const Side side = static_cast<Side>(s);
        Contact c = footContact(poses, joints.ankle[s], joints.toe[s], up, dt, leg, speed);
        std::vector<double> heel(n), toe(n);
        for (std::size_t f = 0; f < n; ++f) {
            const glm::dvec3 p = poses.position(f, joints.pelvis);
            heel[f] = glm::dot(poses.position(f, joints.ankle[s]) - p, dir[f]);
            toe[f] = glm::dot(poses.position(f, joints.toe[s]) - p, dir[f]);
        }
        std::vector<double> range;
        for (std::size_t f = 0; f < n; ++f)
            if (label[f] == Ok) range.push_back(heel[f]);
        const double swing = percentile(range, 0.95) - percentile(range, 0.05);
        const std::vector<double> zeniStrikes = extrema(heel, 0.3 * swing, true);
        const std::vector<double> zeniOffs = extrema(toe, 0.3 * swing, false);
        std::vector<double> strides;
        for (std::size_t i = 1; i < zeniStrikes.size(); ++i) strides.push_back(zeniStrikes[i] - zeniStrikes[i - 1]);
        const double stride = strides.empty() ? kStrideSeconds / dt : median(strides);
        combine(c.strikes, zeniStrikes, 0.2 * stride, side, GaitEventKind::FootStrike, r.events);
        combine(c.offs, zeniOffs, 0.2 * stride, side, GaitEventKind::FootOff, r.events);
        contacts.push_back(std::move(c));
    }
    const auto inside = [&](double frame) {
        if (!(frame >= 0.0) || frame > static_cast<double>(n - 1)) return true;
        const auto f = static_cast<std::size_t>(std::clamp(std::lround(frame), 0L, static_cast<long>(n) - 1));
        return label[f] != Ok;
    };
    const auto sortEvents = [&] {
        r.events.erase(std::remove_if(r.events.begin(), r.events.end(), [&](const GaitEvent& e) { return inside(e.frame); }),
                       r.events.end());
        std::sort(r.events.begin(), r.events.end(), [](const GaitEvent& a, const GaitEvent& b) { return a.frame < b.frame; });
        // Each foot's events alternate: of two of a kind in a row, the less certain goes.
        for (bool changed = true; changed;) {
            changed = false;
            for (Side side : kBothSides) {
                int prev = -1;
                for (std::size_t i = 0; i < r.events.size() && !changed; ++i) {
                    if (r.events[i].side != side) continue;
                    if (prev >= 0 && r.events[static_cast<std::size_t>(prev)].kind == r.events[i].kind) {
                        const std::size_t drop =
                            r.events[static_cast<std::size_t>(prev)].confidence < r.events[i].confidence ? static_cast<std::size_t>(prev) : i;
                        r.events.erase(r.events.begin() + static_cast<long>(drop));
                        changed = true;
                    }
                    prev = static_cast<int>(i);
                }
            }
        }
    };
    sortEvents();

    // A stride moves the foot forward: cycles that do not (stepping on the spot, dancing) are not walking.
    bool dropped = false;
    for (const GaitCycle& cycle : cyclesFromEvents(r.events, {})) {
        const int a = joints.ankle[static_cast<std::size_t>(cycle.side)];
        const auto f0 = static_cast<std::size_t>(std::lround(cycle.start)), f1 = static_cast<std::size_t>(std::lround(cycle.end));
        if (f1 >= n) continue;
        const glm::dvec3 d = poses.position(f1, a) - poses.position(f0, a);
        // The stride's length on the floor (not along one direction: a stride on a curve is a chord).
        if (glm::length(d - up * glm::dot(d, up)) < kMinStrideLegs * leg) {
            std::fill(label.begin() + static_cast<long>(f0), label.begin() + static_cast<long>(f1 + 1), NotWalking);
            dropped = true;
        }
    }
    if (dropped) sortEvents();
    r.excluded = spansOf(label);

    // Walking or running: running has no double support, the other foot is in the air at each strike.
    const std::vector<GaitCycle> cycles = cyclesFromEvents(r.events, r.excluded);
    std::size_t flights = 0;
    for (const GaitCycle& c : cycles) {
        const auto& other = contacts[1 - static_cast<std::size_t>(c.side)].inContact;
        bool doubleSupport = false;
        for (auto f = static_cast<std::size_t>(std::ceil(c.start)); f < static_cast<std::size_t>(c.end) && f < n; ++f)
            doubleSupport = doubleSupport || (other[f] && contacts[static_cast<std::size_t>(c.side)].inContact[f]);
        flights += !doubleSupport;
    }
    // Running also has a short stance (foot off before about 40 % of the cycle, walking near 60 %): a walk
    // whose double support is too brief to see at the capture's rate is still a walk.
    double footOff = 0.0;
    for (const GaitCycle& c : cycles) footOff += c.footOffPercent();
    const bool shortStance = !cycles.empty() && footOff / static_cast<double>(cycles.size()) < kRunningMaxFootOffPct;
    if (!cycles.empty())
        r.locomotion = 2 * flights > cycles.size() && shortStance ? Locomotion::Running : Locomotion::Walking;

    if (cycles.empty()) {
        std::size_t strikes[2] = {0, 0};
        for (const GaitEvent& e : r.events) strikes[static_cast<std::size_t>(e.side)] += e.kind == GaitEventKind::FootStrike;
        if (r.events.empty() && dropped)
            r.messages.push_back(core::translate(
                "kinema::core::GaitEvents",
                "no walking found: the feet do not step forward in turn (stepping on the spot or dancing)"));
        else if (std::max(strikes[0], strikes[1]) <= 1)
            r.messages.push_back(core::translate(
                "kinema::core::GaitEvents",
                "no gait cycle found: a single step only (a cycle needs two foot strikes of one foot)"));
        else
            r.messages.push_back(core::translate(
                "kinema::core::GaitEvents",
                "no gait cycle found: the steps are interrupted by turns, stops or missing foot offs"));
    }
    if (!joints.hasToes)
        r.messages.push_back(
            core::translate("kinema::core::GaitEvents", "no toe joints: foot off from the ankle"));
    return r;
}

}  // namespace kinema::core
