#include "core/SuitSolver.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/CurveBake.h"
#include "core/Error.h"
#include "core/ForwardKinematics.h"
#include "core/Rotation.h"
#include "core/Translate.h"

namespace kinema::core::suit {
namespace {

constexpr std::uint8_t kUnusable = status::kStale | status::kAbsent | status::kSlotUnused;

glm::dquat alignedTo(const glm::dquat& q, const glm::dquat& reference) {
    return glm::dot(q, reference) < 0.0 ? -q : q;
}

}  // namespace

SuitSolver::SuitSolver(Skeleton suitSkeleton, SuitCalibration calibration)
    : m_skeleton(std::move(suitSkeleton)), m_calibration(calibration), m_map(mapSuitBody(m_skeleton)) {
    const int n = m_skeleton.jointCount();
    const Joint& root = m_skeleton.joint(0);
    if (root.parent >= 0 || root.positionColumn[0] < 0 || root.positionColumn[1] < 0 || root.positionColumn[2] < 0)
        throw Error(
            core::format(core::translate("kinema::core::SuitSolver",
                                         "the suit skeleton's root joint %1 needs three position channels"),
                         {root.name}));
    const auto size = static_cast<std::size_t>(n);
    m_drivenBy.assign(size, -1);
    m_between.assign(size, -1);
    for (int s = 0; s < kSensorCount; ++s) m_drivenBy[static_cast<std::size_t>(m_map.joint[static_cast<std::size_t>(s)])] = s;
    for (std::size_t i = 0; i < m_map.interpolated.size(); ++i)
        m_between[static_cast<std::size_t>(m_map.interpolated[i].joint)] = static_cast<int>(i);
    m_world.assign(size, glm::dquat(1.0, 0.0, 0.0, 0.0));
    m_relative.assign(size, glm::dvec3(0.0));
    m_previousRelative = m_relative;
    m_positions = m_relative;
    m_previousEuler.assign(size, glm::dvec3(0.0));

    // The rest pose's floor and each foot's contact points (as applyWalkingRoot).
    const std::vector<double> rest = restPoseRow(m_skeleton);
    std::vector<glm::dvec3> pos(size);
    std::vector<glm::dquat> rot(size);
    computeWorldPose(m_skeleton, rest.data(), pos.data(), rot.data());
    m_rootRest = pos[0];
    m_floor = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < size; ++j) m_floor = std::min(m_floor, pos[j].y - m_rootRest.y);
    m_ankles = {m_map.joint[sensorIndex(SensorSlot::LeftFoot)], m_map.joint[sensorIndex(SensorSlot::RightFoot)]};
    for (std::size_t side = 0; side < 2; ++side) {
        for (int j = 0; j < n; ++j)
            for (int a = m_skeleton.joint(j).parent; a >= 0; a = m_skeleton.joint(a).parent)
                if (a == m_ankles[side]) {
                    m_below[side].push_back(j);
                    break;
                }
        const auto ankle = static_cast<std::size_t>(m_ankles[side]);
        m_heelLocal[side] =
            glm::conjugate(rot[ankle]) * glm::dvec3(0.0, m_floor - (pos[ankle].y - m_rootRest.y), 0.0);
    }
}

void SuitSolver::reset() {
    m_havePrevious = false;
    m_root = glm::dvec3(0.0);

    for (glm::dvec3& e : m_previousEuler) e = glm::dvec3(0.0);
}

void SuitSolver::computeRotations(const SuitFrame& frame) {
    std::array<bool, kSensorCount> known{};
    std::array<glm::dquat, kSensorCount> sensorToGlobal{};
    for (std::size_t k = 0; k < sensorToGlobal.size(); ++k) {
        if (!m_calibration.calibrated[k]) continue;
        if ((frame.status[k] & kUnusable) == 0) {
            m_lastGood[k] = glm::normalize(frame.orientation[k]);
            m_haveGood[k] = true;
        } else {
            ++m_heldSamples;
        }
        known[k] = m_haveGood[k];
        sensorToGlobal[k] = m_lastGood[k];
    }
    std::vector<bool> done(m_world.size(), false);
    for (std::size_t k = 0; k < known.size(); ++k) {
        if (!known[k]) continue;
        const auto j = static_cast<std::size_t>(m_map.joint[k]);
        m_world[j] = glm::normalize(m_calibration.globalToRoom * sensorToGlobal[k] *
                                    m_calibration.sensorToSegment[k] * glm::conjugate(m_map.bodyFrame[k]));
        done[j] = true;
    }
    // Parents before children: the rest fill in at rest relative to the parent, or slerped between.
    for (int j = 0; j < m_skeleton.jointCount(); ++j) {
        const auto u = static_cast<std::size_t>(j);
        if (done[u]) continue;
        const int parent = m_skeleton.joint(j).parent;
        const glm::dquat parentWorld = parent >= 0 ? m_world[static_cast<std::size_t>(parent)] : glm::dquat(1.0, 0.0, 0.0, 0.0);
        m_world[u] = parentWorld;
        if (const int b = m_between[u]; b >= 0) {
            const SuitBodyMap::Between& between = m_map.interpolated[static_cast<std::size_t>(b)];
            const auto from = static_cast<std::size_t>(between.from), to = static_cast<std::size_t>(between.to);
            if (done[from] && done[to])
                m_world[u] = glm::normalize(
                    glm::slerp(m_world[from], alignedTo(m_world[to], m_world[from]), between.fraction));
        }
        done[u] = true;
    }
}

void SuitSolver::placeRoot(double* row) {
    const int n = m_skeleton.jointCount();
    for (int j = 0; j < n; ++j) {
        const Joint& joint = m_skeleton.joint(j);
        const auto u = static_cast<std::size_t>(j);
        m_relative[u] = joint.parent < 0 ? glm::dvec3(0.0)
                                         : m_relative[static_cast<std::size_t>(joint.parent)] +
                                               m_world[static_cast<std::size_t>(joint.parent)] * joint.offset;
    }
    // Each foot's lowest contact point now: the lower foot is the planted one.
    auto point = [&](std::size_t side, int which, const std::vector<glm::dvec3>& rel) {
        const auto a = static_cast<std::size_t>(m_ankles[side]);
        return which < 0 ? rel[a] + m_world[a] * m_heelLocal[side] : rel[static_cast<std::size_t>(which)];
    };
    std::array<double, 2> low{};
    std::array<int, 2> lowPoint{-1, -1};
    for (std::size_t side = 0; side < 2; ++side) {
        low[side] = point(side, -1, m_relative).y;
        for (int j : m_below[side])
            if (m_relative[static_cast<std::size_t>(j)].y < low[side])
                low[side] = m_relative[static_cast<std::size_t>(j)].y, lowPoint[side] = j;
    }
    const double lowest = std::min(low[0], low[1]);
    const std::size_t anchor = low[0] <= low[1] ? 0 : 1;
    const int anchorPoint = lowPoint[anchor];
    if (m_havePrevious) {
        // The same point of the same foot a frame ago (the heel point with that frame's ankle rotation).
        const glm::dvec3 before = anchorPoint < 0 ? m_previousRelative[static_cast<std::size_t>(m_ankles[anchor])] +
                                                        m_previousHeel[anchor]
                                                  : m_previousRelative[static_cast<std::size_t>(anchorPoint)];
        const glm::dvec3 now = point(anchor, anchorPoint, m_relative);
        m_root.x += before.x - now.x;
        m_root.z += before.z - now.z;
    } else {
        m_root = glm::dvec3(0.0);
    }
    m_root.y = m_rootRest.y + m_floor - lowest;
    for (std::size_t side = 0; side < 2; ++side)
        m_previousHeel[side] = m_world[static_cast<std::size_t>(m_ankles[side])] * m_heelLocal[side];
    std::swap(m_previousRelative, m_relative);
    m_havePrevious = true;
    const Joint& root = m_skeleton.joint(0);
    for (int a = 0; a < 3; ++a) row[root.positionColumn[static_cast<std::size_t>(a)]] = m_root[a];
    for (int j = 0; j < n; ++j) m_positions[static_cast<std::size_t>(j)] = m_previousRelative[static_cast<std::size_t>(j)] + m_root;
}

void SuitSolver::solve(const SuitFrame& frame, double* row) {
    computeRotations(frame);
    for (int j = 0; j < m_skeleton.jointCount(); ++j) {
        const Joint& joint = m_skeleton.joint(j);
        if (joint.rotationCount == 0) continue;
        const auto u = static_cast<std::size_t>(j);
        const glm::dquat parentWorld =
            joint.parent >= 0 ? m_world[static_cast<std::size_t>(joint.parent)] : glm::dquat(1.0, 0.0, 0.0, 0.0);
        const glm::dquat local = glm::normalize(glm::conjugate(parentWorld) * m_world[u]);
        if (!joint.rotationOrder) continue;
        const glm::dvec3 euler = matrixToEulerNear(*joint.rotationOrder, glm::mat3_cast(local), m_previousEuler[u]);
        m_previousEuler[u] = euler;
        for (int k = 0; k < 3; ++k)
            row[joint.rotationColumn[static_cast<std::size_t>(k)]] = euler[k];
    }
    placeRoot(row);
    ++m_framesSolved;
}

}  // namespace kinema::core::suit
