#include "core/CurveBake.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/CurveEdit.h"
#include "core/Error.h"
#include "core/ForwardKinematics.h"
#include "core/Translate.h"

namespace kinema::core {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

glm::dquat axisQuat(int axis, double angleDeg) {
    const double h = 0.5 * angleDeg * kDegToRad;
    glm::dvec3 v(0.0);
    v[axis] = std::sin(h);
    return glm::dquat(std::cos(h), v.x, v.y, v.z);
}

bool sameKeys(const Curve& a, const Curve& b) {
    if (a.timeBase() != b.timeBase() || a.handleMode() != b.handleMode() || a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const Key& p = a.keys()[i];
        const Key& q = b.keys()[i];
        if (p.time != q.time || p.value != q.value || p.handleType != q.handleType || p.in.dx != q.in.dx ||
            p.in.dy != q.in.dy || p.out.dx != q.out.dx || p.out.dy != q.out.dy ||
            p.interpolation != q.interpolation)
            return false;
    }
    return true;
}

bool sameCurve(const std::optional<Curve>& a, const std::optional<Curve>& b) {
    if (a.has_value() != b.has_value()) return false;
    return !a || sameKeys(*a, *b);
}

void checkOptions(const BakeOptions& o) {
    if (!(std::isfinite(o.cycleSeconds) && o.cycleSeconds > 0.0))
        throw Error(core::translate("kinema::core::CurveBake",
                                    "bake: the cycle duration must be a positive number of seconds"));
    if (!(std::isfinite(o.frameRate) && o.frameRate > 0.0))
        throw Error(core::translate("kinema::core::CurveBake", "bake: the frame rate must be positive"));
    if (o.cycles < 1)
        throw Error(core::translate("kinema::core::CurveBake", "bake: at least one gait cycle is needed"));
    if (!std::isfinite(o.startPercent) || !std::isfinite(o.rightPhaseShiftPercent))
        throw Error(core::translate("kinema::core::CurveBake", "bake: phases must be finite"));
}

}  // namespace

std::vector<DofId> dofsOfEntry(const std::string& joint, const std::string& side, const std::string& dof) {
    const std::optional<ClinicalJoint> j = clinicalJointFromString(joint);
    if (!j) return {};
    const std::optional<int> slot = dofSlotFromName(*j, dof);
    if (!slot) return {};
    if (side == "left") return {DofId{*j, Side::Left, *slot}};
    if (side == "right") return {DofId{*j, Side::Right, *slot}};
    if (side == kSideBoth) return {DofId{*j, Side::Left, *slot}, DofId{*j, Side::Right, *slot}};
    return {};
}

std::vector<double> restPoseRow(const Skeleton& skeleton) {
    std::vector<double> row(static_cast<std::size_t>(skeleton.channelCount()), 0.0);
    for (const Joint& j : skeleton.joints())
        for (int a = 0; a < 3; ++a)
            if (j.positionColumn[static_cast<std::size_t>(a)] >= 0)
                row[static_cast<std::size_t>(j.positionColumn[static_cast<std::size_t>(a)])] = j.offset[a];
    return row;
}

CurveBaker::CurveBaker(const Skeleton& skeleton, const SegmentCalibration& calibration, const CurveSet& set,
                       const BakeOptions& options, const Motion* base)
    : m_skeleton(&skeleton), m_calibration(&calibration), m_options(options), m_timeBase(set.timeBase()) {
    checkOptions(options);
    const std::size_t channels = static_cast<std::size_t>(skeleton.channelCount());
    std::array<std::optional<Curve>, kAngleColumnCount> curves = curvesOf(set, true);

    // The base: the given motion, or the rest pose held for the baked length.
    if (base) {
        if (base->channelCount() != channels)
            throw Error(
                core::format(core::translate("kinema::core::CurveBake",
                                             "bake: the base motion has %1 channels, the skeleton %2"),
                             {std::to_string(base->channelCount()), std::to_string(channels)}));
        m_base = *base;
    } else {
        std::size_t frames = 1;
        if (m_timeBase == TimeBase::GaitCyclePercent) {
            frames = static_cast<std::size_t>(
                std::lround(options.cycles * options.cycleSeconds * options.frameRate));
        } else {
            double last = 0.0;
            for (const auto& c : curves)
                if (c && !c->empty()) last = std::max(last, c->keys().back().time);
            frames = static_cast<std::size_t>(std::floor(last * options.frameRate + 1e-9)) + 1;
        }
        frames = std::max<std::size_t>(frames, 1);
        const std::vector<double> rest = restPoseRow(skeleton);
        m_base = Motion(frames, channels, 1.0 / options.frameRate);
        for (std::size_t f = 0; f < frames; ++f) std::copy(rest.begin(), rest.end(), m_base.frame(f));
    }
    m_hasBase = base != nullptr;
    m_motion = m_base;

    // Clinical angles of the base (one frame for the rest pose: it is constant).
    if (m_hasBase) {
        const PoseCache cache(skeleton, m_base);
        m_baseAngles = computeClinicalAngleSeries(calibration, cache, m_base.frameTimeSeconds());
    } else {
        std::vector<glm::dvec3> positions(static_cast<std::size_t>(skeleton.jointCount()));
        std::vector<glm::dquat> rotations(positions.size());
        computeWorldPose(skeleton, m_base.frame(0), positions.data(), rotations.data());
        m_baseAngles = ClinicalAngleSeries(1, m_base.frameTimeSeconds());
        computeClinicalAngles(calibration, rotations.data(), nullptr, m_baseAngles.frame(0));
    }

    for (ClinicalJoint cj : kAllClinicalJoints)
        for (Side side : kBothSides) {
            JointPlan& p = m_plans[planIndex(cj, side)];
            p.joint = channelJoint(calibration, cj, side);
            if (p.joint < 0) continue;
            const Joint& dj = skeleton.joint(p.joint);
            p.order = dj.rotationOrder;
            for (std::size_t k = 0; k < 3; ++k) p.columns[k] = dj.rotationColumn[k];
            const SegmentFrame& prox = calibration.segment(proximalSegment(cj, side));
            const SegmentFrame& dist = calibration.segment(distalSegment(cj, side));
            p.proximalAnatomical = prox.anatomical;
            p.distalAnatomicalInv = glm::conjugate(dist.anatomical);
            // The chain of joints strictly below the proximal segment's joint down to the channel joint's
            // parent.
            p.chain.clear();
            int j = dj.parent;
            while (j >= 0 && j != prox.joint) {
                p.chain.push_back(j);
                j = skeleton.joint(j).parent;
            }
            p.chainValid = j == prox.joint;
            std::reverse(p.chain.begin(), p.chain.end());
        }
    for (int c = 0; c < kAngleColumnCount; ++c) {
        const DofId d = dofOfColumn(c);
        JointPlan& p = m_plans[planIndex(d.joint, d.side)];
        if (!curves[static_cast<std::size_t>(c)]) continue;
        if (p.joint < 0) {
            m_messages.push_back(
                core::format(core::translate("kinema::core::CurveBake",
                                             "skipped %1: that joint was not found in the skeleton"),
                             {columnName(d)}));
            continue;
        }
        p.curves[static_cast<std::size_t>(d.slot)] = std::move(curves[static_cast<std::size_t>(c)]);
    }
    for (std::size_t i = 0; i < m_plans.size(); ++i) {
        const JointPlan& p = m_plans[i];
        if (p.joint < 0 || !(p.curves[0] || p.curves[1] || p.curves[2])) continue;
        if (!p.order)
            throw Error(core::format(
                core::translate(
                    "kinema::core::CurveBake",
                    "bake: joint %1 has %2 rotation channels; setting its clinical angles needs three"),
                {skeleton.joint(p.joint).name, std::to_string(skeleton.joint(p.joint).rotationCount)}));
        solveJoint(i);
    }
}

std::array<std::optional<Curve>, kAngleColumnCount> CurveBaker::curvesOf(const CurveSet& set, bool record) {
    if (set.timeBase() != m_timeBase)
        throw Error(core::translate("kinema::core::CurveBake", "bake: the curve set's time base changed"));
    std::array<std::optional<Curve>, kAngleColumnCount> out;
    // "both" entries first, so an explicit left or right entry of the same DOF wins.
    for (int pass = 0; pass < 2; ++pass)
        for (const CurveEntry& e : set.curves()) {
            const bool both = e.side == kSideBoth;
            if (both != (pass == 0)) continue;
            const std::vector<DofId> dofs = dofsOfEntry(e.joint, e.side, e.dof);
            if (dofs.empty()) {
                if (record)
                    m_messages.push_back(core::format(
                        core::translate("kinema::core::CurveBake",
                                        "skipped curve %1 %2 %3: not a clinical joint angle Kinema bakes"),
                        {e.joint, e.side, e.dof}));
                continue;
            }
            for (const DofId& d : dofs) {
                if (e.curve.empty()) continue;
                const bool shift = both && d.side == Side::Right && e.curve.periodic() &&
                                   std::fmod(m_options.rightPhaseShiftPercent, kCyclePercent) != 0.0;
                out[static_cast<std::size_t>(d.column())] =
                    shift ? copyLeftToRight(e.curve, m_options.rightPhaseShiftPercent) : e.curve;
            }
        }
    return out;
}

double CurveBaker::curveTime(std::size_t frame) const {
    const double t = static_cast<double>(frame) * m_motion.frameTimeSeconds();
    if (m_timeBase == TimeBase::ClipSeconds) return t;
    return m_options.startPercent + kCyclePercent * t / m_options.cycleSeconds;
}

void CurveBaker::solveJoint(std::size_t index) {
    const JointPlan& p = m_plans[index];
    const DofId d0 = dofOfColumn(static_cast<int>(index) * 3);
    const std::size_t frames = m_motion.frameCount();
    std::array<double, 3> signs{};
    for (int k = 0; k < 3; ++k) signs[static_cast<std::size_t>(k)] = clinicalSign(d0.joint, d0.side, k);
    const bool driven = p.curves[0] || p.curves[1] || p.curves[2];
    if (!p.order) {  // fewer than three rotation channels: never driven, keep the base
        for (std::size_t f = 0; f < frames; ++f)
            for (std::size_t k = 0; k < 3; ++k)
                if (p.columns[k] >= 0) m_motion.frame(f)[p.columns[k]] = m_base.frame(f)[p.columns[k]];
        return;
    }

    // Clip sets change only frames within the time span of the joint's curves.
    double spanLo = -std::numeric_limits<double>::infinity(),
           spanHi = std::numeric_limits<double>::infinity();
    if (m_timeBase == TimeBase::ClipSeconds && m_hasBase) {
        spanLo = std::numeric_limits<double>::infinity();
        spanHi = -spanLo;
        for (const auto& c : p.curves)
            if (c) {
                spanLo = std::min(spanLo, c->keys().front().time);
                spanHi = std::max(spanHi, c->keys().back().time);
            }
    }
    const double halfFrame = 0.5 * m_motion.frameTimeSeconds();
    const Skeleton& s = *m_skeleton;
    const int baseCol = static_cast<int>(index) * 3;
    glm::dvec3 previous(m_base.value(0, static_cast<std::size_t>(p.columns[0])),
                        m_base.value(0, static_cast<std::size_t>(p.columns[1])),
                        m_base.value(0, static_cast<std::size_t>(p.columns[2])));
    for (std::size_t f = 0; f < frames; ++f) {
        const double* baseRow = m_base.frame(f);
        double* row = m_motion.frame(f);
        const glm::dvec3 baseValues(baseRow[p.columns[0]], baseRow[p.columns[1]], baseRow[p.columns[2]]);
        const double time = curveTime(f);
        if (!driven || time < spanLo - halfFrame || time > spanHi + halfFrame) {
            for (std::size_t k = 0; k < 3; ++k) row[p.columns[k]] = baseValues[static_cast<int>(k)];
            previous = baseValues;
            continue;
        }
        const double* baseAngles = m_baseAngles.frame(m_hasBase ? f : 0);
        glm::dvec3 cardan;
        for (std::size_t k = 0; k < 3; ++k) {
            const double clinical =
                p.curves[k] ? p.curves[k]->evaluate(time) : baseAngles[baseCol + static_cast<int>(k)];
            cardan[static_cast<int>(k)] = signs[k] * clinical;
        }
        const glm::dquat rel = axisQuat(2, cardan[0]) * axisQuat(0, cardan[1]) * axisQuat(1, cardan[2]);
        glm::dvec3 e;
        if (p.chainValid) {
            glm::dquat chain(1.0, 0.0, 0.0, 0.0);
            for (int j : p.chain) chain = chain * localRotation(s.joint(j), row);
            const glm::dquat local =
                glm::normalize(glm::conjugate(chain) * p.proximalAnatomical * rel * p.distalAnatomicalInv);
            e = matrixToEulerNear(*p.order, glm::mat3_cast(local), m_hasBase ? baseValues : previous);
        } else {
            glm::dvec3 desired;
            for (int k = 0; k < 3; ++k) desired[k] = signs[static_cast<std::size_t>(k)] * cardan[k];
            const std::array<double, 3> v =
                solveRotationChannels(s, *m_calibration, row, d0.joint, d0.side, desired);
            e = glm::dvec3(v[0], v[1], v[2]);
        }
        for (std::size_t k = 0; k < 3; ++k) row[p.columns[k]] = e[static_cast<int>(k)];
        previous = e;
    }
}

BakeChange CurveBaker::update(const CurveSet& set) {
    std::array<std::optional<Curve>, kAngleColumnCount> curves = curvesOf(set, false);
    std::array<bool, kClinicalJointCount * 2> dirty{};
    for (int c = 0; c < kAngleColumnCount; ++c) {
        const DofId d = dofOfColumn(c);
        JointPlan& p = m_plans[planIndex(d.joint, d.side)];
        if (p.joint < 0) continue;
        std::optional<Curve>& current = p.curves[static_cast<std::size_t>(d.slot)];
        if (sameCurve(current, curves[static_cast<std::size_t>(c)])) continue;
        current = std::move(curves[static_cast<std::size_t>(c)]);
        dirty[planIndex(d.joint, d.side)] = true;
    }
    return resolve(dirty);
}

BakeChange CurveBaker::setCurve(DofId dof, const Curve* curve) {
    JointPlan& p = m_plans[planIndex(dof.joint, dof.side)];
    if (p.joint < 0) return {};
    if (curve && curve->timeBase() != m_timeBase)
        throw Error(
            core::translate("kinema::core::CurveBake", "bake: the curve's time base differs from the set's"));
    std::array<bool, kClinicalJointCount * 2> dirty{};
    std::optional<Curve> next;
    if (curve) next = *curve;
    if (!sameCurve(p.curves[static_cast<std::size_t>(dof.slot)], next)) {
        p.curves[static_cast<std::size_t>(dof.slot)] = std::move(next);
        dirty[planIndex(dof.joint, dof.side)] = true;
    }
    return resolve(dirty);
}

BakeChange CurveBaker::resolve(std::array<bool, kClinicalJointCount * 2> dirty) {
    // A plan whose chain passes through a re-solved joint reads that joint's channels: re-solve it too.
    for (bool grew = true; grew;) {
        grew = false;
        for (std::size_t i = 0; i < m_plans.size(); ++i) {
            if (dirty[i] || m_plans[i].joint < 0) continue;
            for (std::size_t k = 0; k < m_plans.size() && !dirty[i]; ++k)
                if (dirty[k] && std::find(m_plans[i].chain.begin(), m_plans[i].chain.end(),
                                          m_plans[k].joint) != m_plans[i].chain.end())
                    dirty[i] = grew = true;
        }
    }
    BakeChange change;
    for (std::size_t i = 0; i < m_plans.size(); ++i) {
        if (!dirty[i]) continue;
        const JointPlan& p = m_plans[i];
        if ((p.curves[0] || p.curves[1] || p.curves[2]) && !p.order)
            throw Error(core::format(
                core::translate(
                    "kinema::core::CurveBake",
                    "bake: joint %1 has %2 rotation channels; setting its clinical angles needs three"),
                {m_skeleton->joint(p.joint).name, std::to_string(m_skeleton->joint(p.joint).rotationCount)}));
        solveJoint(i);
        change.joints.push_back(p.joint);
    }
    std::sort(change.joints.begin(), change.joints.end());
    return change;
}

double applyWalkingRoot(const Skeleton& skeleton, const SegmentCalibration& calibration, Motion& motion,
                        const WalkingRootOptions& options) {
    const std::vector<int> roots = skeleton.roots();
    if (roots.empty())
        throw Error(core::translate("kinema::core::CurveBake", "walking root: the skeleton has no joints"));
    const Joint& root = skeleton.joint(roots.front());
    for (int a = 0; a < 3; ++a)
        if (root.positionColumn[static_cast<std::size_t>(a)] < 0)
            throw Error(
                core::format(core::translate("kinema::core::CurveBake",
                                             "walking root: the root joint %1 needs three position channels"),
                             {root.name}));
    std::array<int, 2> ankles{calibration.roles.joint(Role::Ankle, Side::Left),
                              calibration.roles.joint(Role::Ankle, Side::Right)};
    if (ankles[0] < 0 || ankles[1] < 0)
        throw Error(core::translate("kinema::core::CurveBake",
                                    "walking root: both ankle joints are needed (joint roles)"));
    if (glm::dot(calibration.up, calibration.up) < 0.5 ||
        glm::dot(calibration.forward, calibration.forward) < 0.5)
        throw Error(core::translate("kinema::core::CurveBake",
                                    "walking root: the body's up and forward directions are unknown"));
    // The floor's normal is the world axis nearest to the body's up (a rest pose may lean a little); the
    // walk is along the body's forward direction made horizontal.
    glm::dvec3 up(0.0);
    int axis = 0;
    for (int a = 1; a < 3; ++a)
        if (std::abs(calibration.up[a]) > std::abs(calibration.up[axis])) axis = a;
    up[axis] = calibration.up[axis] > 0.0 ? 1.0 : -1.0;
    glm::dvec3 forward = calibration.forward - up * glm::dot(calibration.forward, up);
    if (glm::dot(forward, forward) < 1e-6)
        throw Error(core::translate("kinema::core::CurveBake",
                                    "walking root: the body faces straight up or down at rest"));
    forward = glm::normalize(forward);
    const std::size_t n = static_cast<std::size_t>(skeleton.jointCount());
    std::vector<glm::dvec3> pos(n);
    std::vector<glm::dquat> rot(n);
    // Contact points per foot: every joint below the ankle (toes, End Sites) and a heel point below the
    // ankle at the rest pose's floor (the lowest point of the rest pose).
    const std::vector<double> rest = restPoseRow(skeleton);
    computeWorldPose(skeleton, rest.data(), pos.data(), rot.data());
    double floor = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < n; ++j) floor = std::min(floor, glm::dot(pos[j], up));
    std::array<std::vector<int>, 2> below;
    std::array<glm::dvec3, 2> heelLocal{};
    for (std::size_t side = 0; side < 2; ++side) {
        for (int j = 0; j < skeleton.jointCount(); ++j)
            for (int a = skeleton.joint(j).parent; a >= 0; a = skeleton.joint(a).parent)
                if (a == ankles[side]) {
                    below[side].push_back(j);
                    break;
                }
        const glm::dvec3 ankle = pos[static_cast<std::size_t>(ankles[side])];
        heelLocal[side] = glm::conjugate(rot[static_cast<std::size_t>(ankles[side])]) *
                          (up * (floor - glm::dot(ankle, up)));
    }
    const std::size_t frames = motion.frameCount();
    std::vector<double> lift(frames, 0.0);
    // The root's forward travel: the stance foot's contact point (its lowest point) stays where it is on
    // the floor, so the root moves forward by as much as that point moves back relative to it (no foot
    // sliding: a heel rolls onto the toes, the toes pivot). The foot that touched down last carries the
    // body (the new foot takes over at its foot strike); in flight the last step's travel continues.
    std::vector<double> travel(frames, 0.0);
    std::vector<glm::dvec3> prevPos(n);
    std::vector<glm::dquat> prevRot(n);
    std::array<std::size_t, 2> contactSince{0, 0};
    std::array<bool, 2> wasInContact{false, false};
    double lastStep = 0.0;
    // A foot's contact points: the heel point and every joint below the ankle; the lowest one now.
    auto contactPoint = [&](std::size_t side, const std::vector<glm::dvec3>& p, const std::vector<glm::dquat>& r, int which) {
        const std::size_t a = static_cast<std::size_t>(ankles[side]);
        if (which < 0) return p[a] + r[a] * heelLocal[side];
        return p[static_cast<std::size_t>(which)];
    };
    for (std::size_t f = 0; f < frames; ++f) {
        computeWorldPose(skeleton, motion.frame(f), pos.data(), rot.data());
        double lowest = std::numeric_limits<double>::infinity();
        const std::array<bool, 2> contact =
            options.contact ? options.contact(f) : std::array<bool, 2>{true, true};
        int anchor = -1;
        int anchorPoint = -1;
        double anchorLow = std::numeric_limits<double>::infinity();
        for (std::size_t side = 0; side < 2; ++side) {
            if (contact[side] && !wasInContact[side]) contactSince[side] = f;
            wasInContact[side] = contact[side];
            if (!contact[side]) continue;
            int point = -1;
            double low = glm::dot(contactPoint(side, pos, rot, -1), up);
            for (int j : below[side])
                if (glm::dot(pos[static_cast<std::size_t>(j)], up) < low) low = glm::dot(pos[static_cast<std::size_t>(j)], up), point = j;
            lowest = std::min(lowest, low);
            // With phases, the foot down most recently carries the body; without, the lower foot.
            const bool better = anchor < 0 || (options.contact ? contactSince[side] > contactSince[static_cast<std::size_t>(anchor)]
                                                                : low < anchorLow);
            if (better) anchor = static_cast<int>(side), anchorPoint = point, anchorLow = low;
        }
        if (std::isfinite(lowest))
            lift[f] = floor - lowest;
        else if (f > 0)
            lift[f] = lift[f - 1];
        if (f > 0) {
            if (anchor >= 0) {
                const auto side = static_cast<std::size_t>(anchor);
                lastStep = glm::dot(contactPoint(side, prevPos, prevRot, anchorPoint) - contactPoint(side, pos, rot, anchorPoint),
                                    forward);
            }
            travel[f] = travel[f - 1] + lastStep;
        }
        std::swap(prevPos, pos);
        std::swap(prevRot, rot);
    }
    const double duration = static_cast<double>(frames > 1 ? frames - 1 : 1) * motion.frameTimeSeconds();
    double speed = options.speed;
    if (speed >= 0.0)
        for (std::size_t f = 0; f < frames; ++f) travel[f] = speed * static_cast<double>(f) * motion.frameTimeSeconds();
    else
        speed = std::max(0.0, travel.empty() ? 0.0 : travel.back() / duration);
    for (std::size_t f = 0; f < frames; ++f) {
        double* row = motion.frame(f);
        glm::dvec3 p(row[root.positionColumn[0]], row[root.positionColumn[1]], row[root.positionColumn[2]]);
        p += forward * travel[f];
        if (options.groundContact) p += up * lift[f];
        for (int a = 0; a < 3; ++a) row[root.positionColumn[static_cast<std::size_t>(a)]] = p[a];
    }
    return speed;
}

Motion bakeCurveSet(const Skeleton& skeleton, const SegmentCalibration& calibration, const CurveSet& set,
                    const BakeOptions& options, const Motion* base) {
    return CurveBaker(skeleton, calibration, set, options, base).motion();
}

}  // namespace kinema::core
