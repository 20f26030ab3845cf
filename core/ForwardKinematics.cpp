#include "core/ForwardKinematics.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <type_traits>
#include <vector>

#include "core/Error.h"
#include "core/HugePages.h"
#include "core/Translate.h"

namespace kinema::core {
namespace {

// sin and cos of an angle in degrees. The quadrant is removed in degrees (exact for any angle a file
// can hold), then Taylor series on |x| <= pi/4 (next terms below 5e-17): faster than std::sin plus
// std::cos, and as accurate (about 1 ulp); multiples of 90 degrees come out exact.
inline void sinCosDeg(double deg, double& s, double& c) {
    constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
    const double quadrants = std::nearbyint(deg / 90.0);
    if (!(std::abs(quadrants) < 1e15)) {  // huge or not finite: leave it to the library
        s = std::sin(deg * kDegToRad);
        c = std::cos(deg * kDegToRad);
        return;
    }
    const double x = (deg - 90.0 * quadrants) * kDegToRad;
    const double x2 = x * x;
    const double sx =
        x * (1.0 + x2 * (-1.0 / 6 +
                         x2 * (1.0 / 120 +
                               x2 * (-1.0 / 5040 +
                                     x2 * (1.0 / 362880 +
                                           x2 * (-1.0 / 39916800 +
                                                 x2 * (1.0 / 6227020800 + x2 * (-1.0 / 1307674368000))))))));
    const double cx =
        1.0 +
        x2 * (-0.5 + x2 * (1.0 / 24 +
                           x2 * (-1.0 / 720 +
                                 x2 * (1.0 / 40320 +
                                       x2 * (-1.0 / 3628800 +
                                             x2 * (1.0 / 479001600 + x2 * (-1.0 / 87178291200 +
                                                                           x2 * (1.0 / 20922789888000))))))));
    switch (static_cast<long long>(quadrants) & 3) {
        case 0:
            s = sx;
            c = cx;
            break;
        case 1:
            s = cx;
            c = -sx;
            break;
        case 2:
            s = -sx;
            c = -cx;
            break;
        default:
            s = -cx;
            c = sx;
            break;
    }
}

// q * (cos h, sin h * axis): the product with an axis rotation, written out (a third of a full product).
inline glm::dquat mulAxis(const glm::dquat& q, Axis axis, double angleDeg) {
    double s, c;
    sinCosDeg(0.5 * angleDeg, s, c);
    switch (axis) {
        case Axis::X:
            return glm::dquat(q.w * c - q.x * s, q.w * s + q.x * c, q.y * c + q.z * s, q.z * c - q.y * s);
        case Axis::Y:
            return glm::dquat(q.w * c - q.y * s, q.x * c - q.z * s, q.w * s + q.y * c, q.z * c + q.x * s);
        case Axis::Z:
        default:
            return glm::dquat(q.w * c - q.z * s, q.x * c + q.y * s, q.y * c - q.x * s, q.w * s + q.z * c);
    }
}

// Local rotation with the parent's world rotation folded in: parentWorld * R(c1) * R(c2) * R(c3).
inline glm::dquat applyLocalRotation(glm::dquat q, const Joint& joint, const double* row) {
    for (int k = 0; k < joint.rotationCount; ++k) {
        const auto kk = static_cast<std::size_t>(k);
        q = mulAxis(q, joint.rotationAxes[kk], row[joint.rotationColumn[kk]]);
    }
    return q;
}

}  // namespace

glm::dquat localRotation(const Joint& joint, const double* frameRow) {
    const glm::dquat identity(1.0, 0.0, 0.0, 0.0);
    return frameRow ? applyLocalRotation(identity, joint, frameRow) : identity;
}

glm::dvec3 localTranslation(const Joint& joint, const double* frameRow) {
    glm::dvec3 t = joint.offset;
    if (frameRow)
        for (int a = 0; a < 3; ++a)
            if (joint.positionColumn[static_cast<std::size_t>(a)] >= 0)
                t[a] = frameRow[joint.positionColumn[static_cast<std::size_t>(a)]];
    return t;
}

void computeWorldPose(const Skeleton& skeleton, const double* frameRow, glm::dvec3* positions,
                      glm::dquat* rotations) {
    const auto& joints = skeleton.joints();
    const glm::dquat identity(1.0, 0.0, 0.0, 0.0);
    for (std::size_t i = 0; i < joints.size(); ++i) {
        const Joint& j = joints[i];
        const glm::dvec3 t = localTranslation(j, frameRow);
        if (j.parent < 0) {
            positions[i] = t;
            rotations[i] = frameRow ? applyLocalRotation(identity, j, frameRow) : identity;
        } else {
            const auto p = static_cast<std::size_t>(j.parent);
            const glm::dquat& pq = rotations[p];
            positions[i] = positions[p] + pq * t;
            rotations[i] = frameRow ? applyLocalRotation(pq, j, frameRow) : pq;
        }
    }
}

PoseCache::PoseCache(const Skeleton& skeleton, const Motion& motion, const ProgressCallback& progress,
                     unsigned threads)
    : m_jointCount(skeleton.jointCount()), m_frameCount(motion.frameCount()) {
    if (motion.channelCount() != static_cast<std::size_t>(skeleton.channelCount()))
        throw Error(core::format(
            core::translate("kinema::core::ForwardKinematics", "motion has %1 channels, skeleton %2"),
            {std::to_string(motion.channelCount()), std::to_string(skeleton.channelCount())}));
    static_assert(std::is_trivially_default_constructible_v<glm::dvec3> &&
                  std::is_trivially_default_constructible_v<glm::dquat>);
    m_positions.reset(new glm::dvec3[m_frameCount * stride()]);
    m_rotations.reset(new glm::dquat[m_frameCount * stride()]);
    adviseHugePages(m_positions.get(), m_frameCount * stride() * sizeof(glm::dvec3));
    adviseHugePages(m_rotations.get(), m_frameCount * stride() * sizeof(glm::dquat));

    // Chunks of frames handed out to the workers; the calling thread works too and reports progress.
    constexpr std::size_t kChunk = 2048;
    const std::size_t chunks = (m_frameCount + kChunk - 1) / kChunk;
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    threads = static_cast<unsigned>(std::min<std::size_t>({threads, 16, std::max<std::size_t>(1, chunks / 2)}));
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> framesDone{0};
    std::atomic<bool> stop{false};
    auto work = [&](bool reports) {
        for (;;) {
            if (stop.load(std::memory_order_relaxed)) return;
            const std::size_t c = next.fetch_add(1, std::memory_order_relaxed);
            if (c >= chunks) return;
            const std::size_t first = c * kChunk;
            const std::size_t last = std::min(m_frameCount, first + kChunk);
            update(skeleton, motion, first, last);
            const std::size_t done = framesDone.fetch_add(last - first, std::memory_order_relaxed) + (last - first);
            if (reports && progress && !progress(static_cast<double>(done) / static_cast<double>(m_frameCount)))
                stop.store(true);
        }
    };
    std::vector<std::thread> workers;
    for (unsigned t = 1; t < threads; ++t) workers.emplace_back(work, false);
    work(true);
    for (std::thread& w : workers) w.join();
    if (stop.load()) throw CancelledError();
    if (progress && !progress(1.0)) throw CancelledError();
}

void PoseCache::update(const Skeleton& skeleton, const Motion& motion, std::size_t first, std::size_t last) {
    const bool hasChannels = motion.channelCount() > 0;
    for (std::size_t f = first; f < last && f < m_frameCount; ++f)
        computeWorldPose(skeleton, hasChannels ? motion.frame(f) : nullptr, m_positions.get() + f * stride(),
                         m_rotations.get() + f * stride());
}

}  // namespace kinema::core
