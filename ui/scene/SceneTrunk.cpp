#include "ui/scene/SceneTrunk.h"

#include <algorithm>
#include <cmath>

#include <vtkCellArray.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

namespace kinema::ui::detail {
namespace {

/// Points around each torso ring.
constexpr int kRingSegments = 20;
constexpr double kPi = 3.14159265358979323846;
/// Head radius as a fraction of the figure's height: without a head End Site, and the bounds with one.
constexpr double kHeadRadiusHeights = 0.062;
constexpr double kHeadRadiusMinHeights = 0.05;
constexpr double kHeadRadiusMaxHeights = 0.068;

bool isAncestor(const core::Skeleton& s, int ancestor, int joint) {
    for (int j = joint; j >= 0; j = s.joint(j).parent)
        if (j == ancestor) return true;
    return false;
}

int commonAncestor(const core::Skeleton& s, int a, int b) {
    for (int j = a; j >= 0; j = s.joint(j).parent)
        if (isAncestor(s, j, b)) return j;
    return -1;
}

void put(float* out, const glm::dvec3& v) {
    out[0] = static_cast<float>(v.x);
    out[1] = static_cast<float>(v.y);
    out[2] = static_cast<float>(v.z);
}

}  // namespace

Trunk::Trunk(const core::Skeleton& skeleton, const FigureSizes& sizes, const glm::dvec3* p0, const glm::dquat* r0,
             bool withTorso)
    : m_covered(static_cast<std::size_t>(skeleton.jointCount()), false), m_floorY(sizes.floorY + 1e-4) {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(20);
    sphere->SetPhiResolution(14);
    sphere->Update();
    m_sphere = triangulated(sphere->GetOutput());
    buildHead(skeleton, sizes, p0, r0);
    if (withTorso) buildTorso(skeleton, sizes, p0);

    auto headCells = vtkSmartPointer<vtkCellArray>::New();
    if (hasHead()) appendTriangles(headCells, m_sphere, 0);
    head.build(hasHead() ? static_cast<vtkIdType>(m_sphere.points.size()) : 0, headCells);
    // Torso: kRingSegments points per ring, then the bottom and top cap centres; quads between rings, fans at
    // the caps, wound outward (the actor culls back faces).
    auto torsoCells = vtkSmartPointer<vtkCellArray>::New();
    const auto rings = static_cast<vtkIdType>(m_rings.size());
    const vtkIdType bottom = rings * kRingSegments, top = bottom + 1;
    for (vtkIdType i = 0; i + 1 < rings; ++i)
        for (vtkIdType k = 0; k < kRingSegments; ++k) {
            const vtkIdType a = i * kRingSegments + k, b = i * kRingSegments + (k + 1) % kRingSegments;
            const vtkIdType c = b + kRingSegments, d = a + kRingSegments;
            const vtkIdType t1[3] = {a, b, c}, t2[3] = {a, c, d};
            torsoCells->InsertNextCell(3, t1);
            torsoCells->InsertNextCell(3, t2);
        }
    if (rings > 0)
        for (vtkIdType k = 0; k < kRingSegments; ++k) {
            const vtkIdType next = (k + 1) % kRingSegments;
            const vtkIdType lower[3] = {bottom, next, k};
            const vtkIdType upper[3] = {top, (rings - 1) * kRingSegments + k, (rings - 1) * kRingSegments + next};
            torsoCells->InsertNextCell(3, lower);
            torsoCells->InsertNextCell(3, upper);
        }
    torso.build(rings > 0 ? bottom + 2 : 0, torsoCells);
    // The shadow: both shapes flattened, the head's points first.
    auto shadowCells = vtkSmartPointer<vtkCellArray>::New();
    shadowCells->DeepCopy(headCells);
    const vtkIdType headPoints = head.points->GetNumberOfPoints();
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    for (torsoCells->InitTraversal(); torsoCells->GetNextCell(count, ids);) {
        const vtkIdType shifted[3] = {ids[0] + headPoints, ids[1] + headPoints, ids[2] + headPoints};
        shadowCells->InsertNextCell(3, shifted);
    }
    shadow.build(headPoints + torso.points->GetNumberOfPoints(), shadowCells);
    head.poly->Modified();
}

void Trunk::buildHead(const core::Skeleton& skeleton, const FigureSizes& sizes, const glm::dvec3* p0, const glm::dquat* r0) {
    const int h = sizes.roles.joint(core::Role::Head);
    if (h < 0) return;
    const double height = sizes.height;
    const int parent = skeleton.joint(h).parent;
    glm::dvec3 up(0.0, 1.0, 0.0);
    if (parent >= 0 && glm::length(p0[h] - p0[parent]) > 1e-6 * height) up = glm::normalize(p0[h] - p0[parent]);
    // The head's End Site (or its child reaching farthest up) gives the head's length.
    int end = -1;
    double best = -1e300;
    for (int c : skeleton.children(h)) {
        const double reach = glm::dot(p0[c] - p0[h], up) + (skeleton.joint(c).isEndSite ? height : 0.0);
        if (reach > best) {
            best = reach;
            end = c;
        }
    }
    const double length = end >= 0 ? glm::length(p0[end] - p0[h]) : 0.0;
    glm::dvec3 centre;
    if (length > 0.03 * height && length < 0.3 * height) {
        m_headRadius = std::clamp(0.6 * length, kHeadRadiusMinHeights * height, kHeadRadiusMaxHeights * height);
        centre = p0[h] + glm::normalize(p0[end] - p0[h]) * std::max(0.5 * length, 0.75 * m_headRadius);
    } else {
        m_headRadius = kHeadRadiusHeights * height;
        centre = p0[h] + up * (0.8 * m_headRadius);
    }
    m_head = h;
    m_headCentreLocal = glm::inverse(r0[h]) * (centre - p0[h]);
}

void Trunk::buildTorso(const core::Skeleton& skeleton, const FigureSizes& sizes, const glm::dvec3* p0) {
    const core::JointRoleMap& roles = sizes.roles;
    const int pelvis = roles.joint(core::Role::Pelvis);
    for (core::Side s : core::kBothSides) {
        m_hips[static_cast<int>(s)] = roles.joint(core::Role::Hip, s);
        m_shoulders[static_cast<int>(s)] = roles.joint(core::Role::Shoulder, s);
    }
    if (pelvis < 0 || m_hips[0] < 0 || m_hips[1] < 0 || m_shoulders[0] < 0 || m_shoulders[1] < 0) return;
    const int chest = commonAncestor(skeleton, m_shoulders[0], m_shoulders[1]);
    if (chest < 0 || !isAncestor(skeleton, pelvis, chest) || !isAncestor(skeleton, pelvis, m_hips[0]) ||
        !isAncestor(skeleton, pelvis, m_hips[1]))
        return;
    const double h = sizes.height;
    const glm::dvec3 hipMid = 0.5 * (p0[m_hips[0]] + p0[m_hips[1]]);
    const glm::dvec3 axis = 0.5 * (p0[m_shoulders[0]] + p0[m_shoulders[1]]) - hipMid;
    const double length = glm::length(axis);
    if (length < 0.1 * h) return;
    const glm::dvec3 up = axis / length;
    const double hipHalf = 0.5 * glm::length(p0[m_hips[1]] - p0[m_hips[0]]) + 0.045 * h;
    const double chestHalf = std::max(0.45 * glm::length(p0[m_shoulders[1]] - p0[m_shoulders[0]]), 0.08 * h);
    m_rings.push_back({-1, pelvis, 0.0, hipHalf - 0.015 * h, 0.055 * h, -0.045 * h});
    m_rings.push_back({-1, pelvis, 0.0, hipHalf, 0.068 * h, 0.0});
    std::vector<Ring> spine;
    for (int j = chest; j >= 0; j = skeleton.joint(j).parent) {
        m_covered[static_cast<std::size_t>(j)] = true;
        const double s = glm::dot(p0[j] - hipMid, up) / length;
        if (s > 0.12 && s < 0.85)
            spine.push_back({j, j, s, (1.0 - s) * hipHalf + s * chestHalf - 0.02 * h * std::sin(kPi * s),
                             (1.0 - s) * 0.068 * h + s * 0.062 * h, 0.0});
        if (j == pelvis) break;
    }
    std::sort(spine.begin(), spine.end(), [](const Ring& a, const Ring& b) { return a.s < b.s; });
    m_rings.insert(m_rings.end(), spine.begin(), spine.end());
    m_rings.push_back({-1, chest, 1.0, chestHalf, 0.06 * h, -0.03 * h});
    m_rings.push_back({-1, chest, 1.0, 0.6 * chestHalf, 0.045 * h, 0.02 * h});
    m_capBelow = -0.065 * h;
    m_capAbove = 0.035 * h;
    // Joints between the pelvis and the hips and between the chest and the clavicles (or shoulders) are inside.
    for (core::Side s : core::kBothSides) {
        const int clavicle = roles.joint(core::Role::Clavicle, s);
        const int girdle = clavicle >= 0 && isAncestor(skeleton, chest, clavicle) ? clavicle : m_shoulders[static_cast<int>(s)];
        for (const int end : {m_hips[static_cast<int>(s)], girdle}) {
            m_girdleEnds.push_back(end);
            for (int j = skeleton.joint(end).parent; j >= 0 && !m_covered[static_cast<std::size_t>(j)]; j = skeleton.joint(j).parent)
                m_covered[static_cast<std::size_t>(j)] = true;
        }
    }
}

bool Trunk::coversJoint(int joint) const {
    return hasTorso() && m_covered[static_cast<std::size_t>(joint)];
}

bool Trunk::coversBone(int from, int to) const {
    if (from == m_head) return true;  // the head segment: inside the head
    if (!coversJoint(from)) return false;
    return m_covered[static_cast<std::size_t>(to)] || std::find(m_girdleEnds.begin(), m_girdleEnds.end(), to) != m_girdleEnds.end();
}

void Trunk::addTo(vtkRenderer* r) {
    r->AddActor(head.actor);
    r->AddActor(torso.actor);
    r->AddActor(shadow.actor);
}

void Trunk::removeFrom(vtkRenderer* r) {
    r->RemoveActor(head.actor);
    r->RemoveActor(torso.actor);
    r->RemoveActor(shadow.actor);
}

void Trunk::setVisible(bool visible, bool withShadow) {
    head.actor->SetVisibility(visible && hasHead() && !m_headReplaced);
    torso.actor->SetVisibility(visible && hasTorso());
    shadow.actor->SetVisibility(visible && withShadow && (hasHead() || hasTorso()));
}

void Trunk::update(const glm::dvec3* positions, const glm::dquat* rotations) {
    if (hasHead()) {
        const glm::dvec3 c = positions[m_head] + rotations[m_head] * m_headCentreLocal;
        float* pts = head.pointData();
        float* nrm = head.normalData();
        for (std::size_t v = 0; v < m_sphere.points.size(); ++v) {
            put(pts + 3 * v, c + m_headRadius * glm::dvec3(m_sphere.points[v]));
            put(nrm + 3 * v, glm::dvec3(m_sphere.normals[v]));
        }
        head.geometryModified();
    }
    if (hasTorso()) {
        const glm::dvec3 hipMid = 0.5 * (positions[m_hips[0]] + positions[m_hips[1]]);
        const glm::dvec3 axis = 0.5 * (positions[m_shoulders[0]] + positions[m_shoulders[1]]) - hipMid;
        const double length = glm::length(axis);
        const glm::dvec3 up = length > 0.0 ? axis / length : glm::dvec3(0.0, 1.0, 0.0);
        auto unit = [](const glm::dvec3& v) { return glm::length(v) > 0.0 ? glm::normalize(v) : glm::dvec3(0.0, 0.0, 1.0); };
        const glm::dvec3 rightLow = unit(positions[m_hips[1]] - positions[m_hips[0]]);
        const glm::dvec3 rightHigh = unit(positions[m_shoulders[1]] - positions[m_shoulders[0]]);
        float* pts = torso.pointData();
        float* nrm = torso.normalData();
        for (std::size_t i = 0; i < m_rings.size(); ++i) {
            const Ring& ring = m_rings[i];
            const glm::dvec3 centre = (ring.joint >= 0 ? positions[ring.joint] : hipMid + ring.s * axis) + ring.lift * up;
            glm::dvec3 lateral = (1.0 - ring.s) * rightLow + ring.s * rightHigh;
            lateral = unit(lateral - glm::dot(lateral, up) * up);
            const glm::dvec3 anterior = glm::cross(up, lateral);
            for (int k = 0; k < kRingSegments; ++k) {
                const double t = 2.0 * kPi * k / kRingSegments;
                const double c = std::cos(t), s = std::sin(t);
                const std::size_t v = i * kRingSegments + static_cast<std::size_t>(k);
                put(pts + 3 * v, centre + ring.halfWidth * c * lateral + ring.halfDepth * s * anterior);
                put(nrm + 3 * v, glm::normalize(ring.halfDepth * c * lateral + ring.halfWidth * s * anterior));
            }
        }
        const std::size_t caps = m_rings.size() * kRingSegments;
        put(pts + 3 * caps, hipMid + m_capBelow * up);
        put(nrm + 3 * caps, -up);
        put(pts + 3 * (caps + 1), hipMid + axis + m_capAbove * up);
        put(nrm + 3 * (caps + 1), up);
        torso.geometryModified();
    }
    float* out = shadow.pointData();
    const auto floorY = static_cast<float>(m_floorY);
    for (const PosedMesh* mesh : {&head, &torso}) {
        const vtkIdType n = mesh->points->GetNumberOfPoints();
        const float* in = static_cast<vtkFloatArray*>(mesh->points->GetData())->GetPointer(0);
        for (vtkIdType v = 0; v < n; ++v, out += 3) {
            out[0] = in[3 * v];
            out[1] = floorY;
            out[2] = in[3 * v + 2];
        }
    }
    shadow.points->Modified();
}

void Trunk::setColours(const std::vector<Rgb>& c) {
    if (hasHead()) {
        std::uint8_t* out = head.colourData();
        for (std::size_t v = 0; v < m_sphere.points.size(); ++v) std::copy(c[static_cast<std::size_t>(m_head)].begin(), c[static_cast<std::size_t>(m_head)].end(), out + 3 * v);
        head.colours->Modified();
    }
    if (hasTorso()) {
        std::uint8_t* out = torso.colourData();
        for (std::size_t i = 0; i < m_rings.size(); ++i) {
            const Rgb& rgb = c[static_cast<std::size_t>(m_rings[i].colourJoint)];
            for (int k = 0; k < kRingSegments; ++k, out += 3) std::copy(rgb.begin(), rgb.end(), out);
        }
        const Rgb& low = c[static_cast<std::size_t>(m_rings.front().colourJoint)];
        const Rgb& high = c[static_cast<std::size_t>(m_rings.back().colourJoint)];
        std::copy(low.begin(), low.end(), out);
        std::copy(high.begin(), high.end(), out + 3);
        torso.colours->Modified();
    }
}

}  // namespace kinema::ui::detail
