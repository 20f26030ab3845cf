#include "core/ShoulderIsb.h"

#include <cmath>
#include <limits>

#include "core/ClinicalAngles.h"

namespace kinema::core {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// The nearest equivalent of `angle` (degrees) in (-180, 180].
double wrap180(double angle) {
    return angle - 360.0 * std::ceil((angle - 180.0) / 360.0);
}

}  // namespace

glm::dvec3 isbShoulderAngles(const SegmentCalibration& cal, const glm::dquat* world, Side side) {
    if (!cal.isAvailable(ClinicalJoint::Shoulder, side))
        return glm::dvec3(std::numeric_limits<double>::quiet_NaN());
    const SegmentFrame& thorax = cal.segment(proximalSegment(ClinicalJoint::Shoulder, side));
    const SegmentFrame& humerus = cal.segment(distalSegment(ClinicalJoint::Shoulder, side));
    // Humerus in thorax anatomical axes (X anterior, Y superior, Z to the right), as for the clinical angles.
    const glm::dquat rel =
        glm::conjugate(world[thorax.joint] * thorax.anatomical) * (world[humerus.joint] * humerus.anatomical);
    const glm::dmat3 r = glm::mat3_cast(rel);
    auto at = [&r](int row, int col) { return r[col][row]; };
    // Where the clinical angles move the arm: flexion (Z) toward anterior, abduction (X) toward lateral.
    const double anteriorSign = clinicalSign(ClinicalJoint::Shoulder, side, 0);
    const double lateralSign = -clinicalSign(ClinicalJoint::Shoulder, side, 1);
    const glm::dvec3 distal = r * glm::dvec3(0.0, -1.0, 0.0);
    const double anterior = anteriorSign * distal.x, lateral = lateralSign * distal.z, down = -distal.y;
    const double elevation = std::atan2(std::sqrt(anterior * anterior + lateral * lateral), down) * kRadToDeg;
    const double plane = std::atan2(anterior, lateral) * kRadToDeg;
    // R = Ry(a) Rx(b) Ry(c): R00 + R22 = cos(a + c)(1 + cos b), R02 - R20 = sin(a + c)(1 + cos b), well
    // conditioned with the arm hanging (b = 0) where a and c alone are not; undefined only overhead (b =
    // 180).
    const double axial = std::atan2(at(0, 2) - at(2, 0), at(0, 0) + at(2, 2));
    return {plane, elevation, wrap180(clinicalSign(ClinicalJoint::Shoulder, side, 2) * axial * kRadToDeg)};
}

}  // namespace kinema::core
