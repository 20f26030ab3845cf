// The line (stick figure) and surface (capsules and spheres) body models.

#include "ui/scene/SceneBodies.h"

#include "ui/scene/SceneTrunk.h"

#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCylinderSource.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>

namespace kinema::ui::detail {

std::vector<Bone> drawableBones(const core::Skeleton& skeleton, const glm::dvec3* rest, const FigureSizes& sizes) {
    std::vector<Bone> bones;
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const int p = skeleton.joint(j).parent;
        if (p < 0 || sizes.hidden(p)) continue;
        if (glm::length(rest[j] - rest[p]) < 1e-3 * sizes.height) continue;
        bones.push_back({p, j});
    }
    return bones;
}

std::vector<bool> motionlessRoots(const core::Skeleton& skeleton, const core::PoseCache& poses, int pelvis,
                                  double height) {
    std::vector<bool> hidden(static_cast<std::size_t>(skeleton.jointCount()), false);
    const double tolerance = 1e-9 * height;
    for (int r : skeleton.roots()) {
        if (r == pelvis || skeleton.children(r).empty()) continue;
        bool still = true;
        const glm::dvec3 p0 = poses.position(0, r);
        const glm::dquat q0 = poses.rotation(0, r);
        for (std::size_t f = 1; f < poses.frameCount() && still; ++f) {
            const glm::dquat q = poses.rotation(f, r);
            still = glm::length(poses.position(f, r) - p0) <= tolerance &&
                    std::abs(std::abs(glm::dot(q, q0)) - 1.0) <= 1e-12;
        }
        hidden[static_cast<std::size_t>(r)] = still;
    }
    return hidden;
}

vtkSmartPointer<vtkMatrix4x4> shadowMatrix(double floorY) {
    auto m = vtkSmartPointer<vtkMatrix4x4>::New();
    m->Identity();
    m->SetElement(1, 1, 0.0);
    m->SetElement(1, 3, floorY);
    return m;
}

namespace {

vtkSmartPointer<vtkUnsignedCharArray> colourArray(vtkIdType count) {
    auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colours->SetName("colors");
    colours->SetNumberOfComponents(3);
    colours->SetNumberOfTuples(count);
    colours->Fill(180);
    return colours;
}

}  // namespace

TriangleShape triangulated(vtkPolyData* poly) {
    vtkSmartPointer<vtkPolyData> source = poly;
    if (!poly->GetPointData()->GetNormals()) {
        vtkNew<vtkPolyDataNormals> normals;
        normals->SetInputData(poly);
        normals->SplittingOff();
        normals->Update();
        source = normals->GetOutput();
    }
    TriangleShape shape;
    vtkDataArray* normals = source->GetPointData()->GetNormals();
    for (vtkIdType i = 0; i < source->GetNumberOfPoints(); ++i) {
        double p[3];
        source->GetPoint(i, p);
        shape.points.emplace_back(p[0], p[1], p[2]);
        double n[3];
        normals->GetTuple(i, n);
        shape.normals.emplace_back(n[0], n[1], n[2]);
    }
    vtkCellArray* polys = source->GetPolys();
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
        for (vtkIdType k = 1; k + 1 < count; ++k) shape.triangles.insert(shape.triangles.end(), {ids[0], ids[k], ids[k + 1]});
    return shape;
}

void appendTriangles(vtkCellArray* cells, const TriangleShape& shape, vtkIdType base) {
    for (std::size_t t = 0; t + 2 < shape.triangles.size(); t += 3) {
        const vtkIdType ids[3] = {base + shape.triangles[t], base + shape.triangles[t + 1], base + shape.triangles[t + 2]};
        cells->InsertNextCell(3, ids);
    }
}

void PosedMesh::build(vtkIdType pointCount, vtkCellArray* triangles) {
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(pointCount);
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(pointCount);
    colours = colourArray(pointCount);
    poly->SetPoints(points);
    poly->SetPolys(triangles);
    poly->GetPointData()->SetNormals(normals);
    poly->GetPointData()->SetScalars(colours);
    if (!actor->GetMapper()) {
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputData(poly);
        mapper->SetColorModeToDirectScalars();
        mapper->SetScalarModeToUsePointData();
        actor->SetMapper(mapper);
        actor->GetProperty()->SetSpecular(0.25);
        actor->GetProperty()->SetSpecularPower(20.0);
        actor->GetProperty()->BackfaceCullingOn();
    }
}

void ShadowMesh::build(vtkIdType pointCount, vtkCellArray* triangles) {
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(pointCount);
    poly->SetPoints(points);
    poly->SetPolys(triangles);
    if (!actor->GetMapper()) {
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputData(poly);
        mapper->ScalarVisibilityOff();
        actor->SetMapper(mapper);
        actor->GetProperty()->SetColor(kShadowColour[0], kShadowColour[1], kShadowColour[2]);
        actor->GetProperty()->LightingOff();
        actor->PickableOff();
    }
}

namespace {

void styleShadow(vtkActor* actor, double floorY) {
    actor->SetUserMatrix(shadowMatrix(floorY + 1e-4));
    actor->GetProperty()->SetColor(kShadowColour[0], kShadowColour[1], kShadowColour[2]);
    actor->GetProperty()->LightingOff();
    actor->PickableOff();
}


// Stick figure: joints as round points, bones as tubes of constant pixel width, one actor.
class LineBody : public BodyActors {
public:
    LineBody(const core::Skeleton& skeleton, std::vector<Bone> bones, const FigureSizes& sizes, const glm::dvec3* p0,
             const glm::dquat* r0)
        : m_bones(std::move(bones)), m_trunk(skeleton, sizes, p0, r0, false) {
        const vtkIdType n = skeleton.jointCount();
        m_points->SetDataTypeToFloat();
        m_points->SetNumberOfPoints(n);
        auto verts = vtkSmartPointer<vtkCellArray>::New();
        for (vtkIdType j = 0; j < n; ++j)
            if (!skeleton.joint(static_cast<int>(j)).isEndSite && !sizes.hidden(static_cast<int>(j))) {
                verts->InsertNextCell(1, &j);
                m_vertJoints.push_back(static_cast<int>(j));
            }
        auto lines = vtkSmartPointer<vtkCellArray>::New();
        for (const Bone& b : m_bones) {
            const vtkIdType ids[2] = {b.from, b.to};
            lines->InsertNextCell(2, ids);
        }
        m_poly->SetPoints(m_points);
        m_poly->SetVerts(verts);
        m_poly->SetLines(lines);
        m_colours = colourArray(static_cast<vtkIdType>(m_vertJoints.size() + m_bones.size()));
        m_poly->GetCellData()->SetScalars(m_colours);

        auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
        mapper->SetInputData(m_poly);
        mapper->SetColorModeToDirectScalars();
        mapper->SetScalarModeToUseCellData();
        m_actor->SetMapper(mapper);
        m_actor->GetProperty()->RenderLinesAsTubesOn();
        m_actor->GetProperty()->RenderPointsAsSpheresOn();

        auto shadowMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
        shadowMapper->SetInputData(m_poly);
        shadowMapper->ScalarVisibilityOff();
        m_shadow->SetMapper(shadowMapper);
        styleShadow(m_shadow, sizes.floorY);
        setPixelScale(1.0);
    }

    void setPixelScale(double scale) override {
        const auto s = static_cast<float>(scale);
        m_actor->GetProperty()->SetLineWidth(5.0f * s);
        m_actor->GetProperty()->SetPointSize(11.0f * s);
        m_shadow->GetProperty()->SetLineWidth(5.0f * s);
        m_shadow->GetProperty()->SetPointSize(9.0f * s);
    }

    void addTo(vtkRenderer* r) override {
        r->AddActor(m_actor);
        r->AddActor(m_shadow);
        m_trunk.addTo(r);
    }
    void removeFrom(vtkRenderer* r) override {
        r->RemoveActor(m_actor);
        r->RemoveActor(m_shadow);
        m_trunk.removeFrom(r);
    }
    void setVisible(bool visible, bool shadow) override {
        m_actor->SetVisibility(visible);
        m_shadow->SetVisibility(visible && shadow);
        m_trunk.setVisible(visible, shadow);
    }
    vtkPolyData* headShape() override { return m_trunk.hasHead() ? m_trunk.head.poly.Get() : nullptr; }
    void update(const glm::dvec3* positions, const glm::dquat* rotations) override {
        m_trunk.update(positions, rotations);
        auto* data = static_cast<vtkFloatArray*>(m_points->GetData())->GetPointer(0);
        for (vtkIdType j = 0; j < m_points->GetNumberOfPoints(); ++j) {
            data[3 * j] = static_cast<float>(positions[j].x);
            data[3 * j + 1] = static_cast<float>(positions[j].y);
            data[3 * j + 2] = static_cast<float>(positions[j].z);
        }
        m_points->Modified();
    }
    void setColours(const std::vector<Rgb>& c) override {
        auto* out = m_colours->GetPointer(0);
        std::size_t k = 0;
        auto put = [&](const Rgb& rgb) {
            out[3 * k] = rgb[0];
            out[3 * k + 1] = rgb[1];
            out[3 * k + 2] = rgb[2];
            ++k;
        };
        for (int j : m_vertJoints) put(c[static_cast<std::size_t>(j)]);
        for (const Bone& b : m_bones) put(c[static_cast<std::size_t>(b.from)]);
        m_colours->Modified();
        m_trunk.setColours(c);
    }

private:
    std::vector<Bone> m_bones;
    Trunk m_trunk;
    std::vector<int> m_vertJoints;
    vtkNew<vtkPoints> m_points;
    vtkNew<vtkPolyData> m_poly;
    vtkSmartPointer<vtkUnsignedCharArray> m_colours;
    vtkNew<vtkActor> m_actor;
    vtkNew<vtkActor> m_shadow;
};

// Unit sphere at the origin.
TriangleShape unitSphere() {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(14);
    sphere->SetPhiResolution(10);
    sphere->Update();
    return triangulated(sphere->GetOutput());
}

// Unit cylinder along x from x = 0 to x = 1, radius 1, open ends (the joint spheres close them).
TriangleShape unitCylinder() {
    vtkNew<vtkCylinderSource> cylinder;
    cylinder->SetRadius(1.0);
    cylinder->SetHeight(1.0);
    cylinder->SetResolution(14);
    cylinder->CappingOff();
    vtkNew<vtkTransform> toX;
    toX->Translate(0.5, 0.0, 0.0);
    toX->RotateZ(-90.0);
    vtkNew<vtkTransformPolyDataFilter> cylinderX;
    cylinderX->SetInputConnection(cylinder->GetOutputPort());
    cylinderX->SetTransform(toX);
    cylinderX->Update();
    return triangulated(cylinderX->GetOutput());
}

// A unit vector perpendicular to `x`, as close as possible to `hint`.
glm::dvec3 perpendicular(const glm::dvec3& x, const glm::dvec3& hint) {
    glm::dvec3 y = hint - glm::dot(hint, x) * x;
    if (glm::dot(y, y) < 1e-12) {
        const glm::dvec3 other = std::abs(x.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
        y = other - glm::dot(other, x) * x;
    }
    return glm::normalize(y);
}

// Capsules: a sphere per joint and a cylinder per bone, all in one triangle mesh that is posed on the CPU
// each frame (about 17,000 points for 60 joints) and drawn in one call. Instanced glyphs drew it too, but
// their per-frame bookkeeping cost about 5.6 ms on the UI thread (RenderBench). The shadow is the outline
// an overhead light casts: a disc per joint and a band per bone on the floor, one more small mesh.
class SurfaceBody : public BodyActors {
public:
    SurfaceBody(const core::Skeleton& skeleton, std::vector<Bone> bones, const FigureSizes& sizes, const glm::dvec3* p0,
                const glm::dquat* r0)
        : m_trunk(skeleton, sizes, p0, r0, true), m_sphere(unitSphere()), m_cylinder(unitCylinder()),
          m_floorY(sizes.floorY + 1e-4) {
        // The torso and the head replace the spheres and capsules inside them.
        for (const Bone& b : bones)
            if (!m_trunk.coversBone(b.from, b.to)) m_bones.push_back(b);
        int n = skeleton.jointCount();
        for (int j = 0; j < n; ++j)
            if (!sizes.hidden(j) && !m_trunk.coversJoint(j)) {
                m_joints.push_back(j);
                m_radius.push_back(skeleton.joint(j).isEndSite ? sizes.boneRadius : sizes.jointRadius);
            }
        m_boneRadius = sizes.boneRadius;
        // The bone's side axis in the frame of the joint it starts at, so that its facets turn with it.
        for (const Bone& b : m_bones) {
            const glm::dvec3 offset = skeleton.joint(b.to).offset;
            const glm::dvec3 x = glm::dot(offset, offset) > 0 ? glm::normalize(offset) : glm::dvec3(1, 0, 0);
            m_boneSide.push_back(perpendicular(x, glm::dvec3(0, 0, 1)));
        }

        const auto sp = static_cast<vtkIdType>(m_sphere.points.size());
        const auto cp = static_cast<vtkIdType>(m_cylinder.points.size());
        n = static_cast<int>(m_joints.size());
        auto triangles = vtkSmartPointer<vtkCellArray>::New();
        for (vtkIdType j = 0; j < n; ++j) appendTriangles(triangles, m_sphere, j * sp);
        for (vtkIdType i = 0; i < static_cast<vtkIdType>(m_bones.size()); ++i)
            appendTriangles(triangles, m_cylinder, sp * n + i * cp);
        m_mesh.build(sp * n + cp * static_cast<vtkIdType>(m_bones.size()), triangles);

        // Shadow: per joint a fan of kDisc triangles around a centre, per bone a quad (two triangles).
        auto shadowTriangles = vtkSmartPointer<vtkCellArray>::New();
        for (vtkIdType j = 0; j < n; ++j) {
            const vtkIdType c = j * (kDisc + 1);
            for (vtkIdType k = 0; k < kDisc; ++k) {
                const vtkIdType ids[3] = {c, c + 1 + k, c + 1 + (k + 1) % kDisc};
                shadowTriangles->InsertNextCell(3, ids);
            }
        }
        for (vtkIdType i = 0; i < static_cast<vtkIdType>(m_bones.size()); ++i) {
            const vtkIdType q = n * (kDisc + 1) + 4 * i;
            const vtkIdType a[3] = {q, q + 1, q + 2};
            const vtkIdType b[3] = {q, q + 2, q + 3};
            shadowTriangles->InsertNextCell(3, a);
            shadowTriangles->InsertNextCell(3, b);
        }
        m_shadow.build(n * (kDisc + 1) + 4 * static_cast<vtkIdType>(m_bones.size()), shadowTriangles);
    }

    void addTo(vtkRenderer* r) override {
        r->AddActor(m_mesh.actor);
        r->AddActor(m_shadow.actor);
        m_trunk.addTo(r);
    }
    void removeFrom(vtkRenderer* r) override {
        r->RemoveActor(m_mesh.actor);
        r->RemoveActor(m_shadow.actor);
        m_trunk.removeFrom(r);
    }
    void setVisible(bool visible, bool shadow) override {
        m_mesh.actor->SetVisibility(visible);
        m_shadow.actor->SetVisibility(visible && shadow);
        m_trunk.setVisible(visible, shadow);
    }
    vtkPolyData* headShape() override { return m_trunk.hasHead() ? m_trunk.head.poly.Get() : nullptr; }
    vtkPolyData* torsoShape() override { return m_trunk.hasTorso() ? m_trunk.torso.poly.Get() : nullptr; }
    void update(const glm::dvec3* positions, const glm::dquat* rotations) override {
        m_trunk.update(positions, rotations);
        float* pts = m_mesh.pointData();
        float* nrm = m_mesh.normalData();
        auto put = [](float* out, const glm::dvec3& v) {
            out[0] = static_cast<float>(v.x);
            out[1] = static_cast<float>(v.y);
            out[2] = static_cast<float>(v.z);
        };
        std::size_t k = 0;
        for (std::size_t j = 0; j < m_radius.size(); ++j) {
            const glm::dvec3 c = positions[m_joints[j]];
            const double r = m_radius[j];
            for (std::size_t v = 0; v < m_sphere.points.size(); ++v, ++k) {
                put(pts + 3 * k, c + r * glm::dvec3(m_sphere.points[v]));
                put(nrm + 3 * k, glm::dvec3(m_sphere.normals[v]));
            }
        }
        for (std::size_t i = 0; i < m_bones.size(); ++i) {
            const glm::dvec3 a = positions[m_bones[i].from];
            const glm::dvec3 d = positions[m_bones[i].to] - a;
            const double length = glm::length(d);
            const glm::dvec3 x = length > 0 ? d / length : glm::dvec3(1, 0, 0);
            const glm::dvec3 y = perpendicular(x, rotations[m_bones[i].from] * m_boneSide[i]);
            const glm::dvec3 z = glm::cross(x, y);
            for (std::size_t v = 0; v < m_cylinder.points.size(); ++v, ++k) {
                const glm::vec3& u = m_cylinder.points[v];
                const glm::vec3& n = m_cylinder.normals[v];
                put(pts + 3 * k, a + (length * u.x) * x + (m_boneRadius * u.y) * y + (m_boneRadius * u.z) * z);
                put(nrm + 3 * k, static_cast<double>(n.y) * y + static_cast<double>(n.z) * z);
            }
        }
        m_mesh.geometryModified();
        updateShadow(positions);
    }
    void setColours(const std::vector<Rgb>& c) override {
        std::uint8_t* out = m_mesh.colourData();
        auto fill = [&out](const Rgb& rgb, std::size_t count) {
            for (std::size_t v = 0; v < count; ++v, out += 3) std::copy(rgb.begin(), rgb.end(), out);
        };
        for (std::size_t j = 0; j < m_radius.size(); ++j) fill(c[static_cast<std::size_t>(m_joints[j])], m_sphere.points.size());
        for (const Bone& b : m_bones) fill(c[static_cast<std::size_t>(b.from)], m_cylinder.points.size());
        m_mesh.colours->Modified();
        m_trunk.setColours(c);
    }

private:
    static constexpr vtkIdType kDisc = 16;

    // The floor outline: discs of the joint radius under each joint, bands of the bone width under each
    // bone (a vertical bone casts no band, only its end discs).
    void updateShadow(const glm::dvec3* positions) {
        float* out = m_shadow.pointData();
        const auto y = static_cast<float>(m_floorY);
        auto put = [&out, y](double px, double pz) {
            out[0] = static_cast<float>(px);
            out[1] = y;
            out[2] = static_cast<float>(pz);
            out += 3;
        };
        for (std::size_t j = 0; j < m_radius.size(); ++j) {
            const glm::dvec3 c = positions[m_joints[j]];
            const double r = m_radius[j];
            put(c.x, c.z);
            for (vtkIdType k = 0; k < kDisc; ++k) {
                const double t = 2.0 * 3.14159265358979323846 * static_cast<double>(k) / kDisc;
                put(c.x + r * std::cos(t), c.z - r * std::sin(t));
            }
        }
        for (const Bone& b : m_bones) {
            const glm::dvec2 a(positions[b.from].x, positions[b.from].z);
            const glm::dvec2 e(positions[b.to].x, positions[b.to].z);
            const glm::dvec2 d = e - a;
            const double length = glm::length(d);
            const glm::dvec2 side = length > 1e-12 ? glm::dvec2(-d.y, d.x) * (m_boneRadius / length) : glm::dvec2(0.0);
            put(a.x + side.x, a.y + side.y);
            put(a.x - side.x, a.y - side.y);
            put(e.x - side.x, e.y - side.y);
            put(e.x + side.x, e.y + side.y);
        }
        m_shadow.points->Modified();
    }

    Trunk m_trunk;
    std::vector<Bone> m_bones;
    TriangleShape m_sphere;
    TriangleShape m_cylinder;
    double m_floorY = 0.0;
    std::vector<int> m_joints;     ///< the joints drawn as spheres
    std::vector<double> m_radius;  ///< their radii
    double m_boneRadius = 1.0;
    std::vector<glm::dvec3> m_boneSide;
    PosedMesh m_mesh;
    ShadowMesh m_shadow;
};

}  // namespace

std::unique_ptr<BodyActors> makeLineBody(const core::Skeleton& skeleton, std::vector<Bone> bones,
                                         const FigureSizes& sizes, const glm::dvec3* positions0,
                                         const glm::dquat* rotations0) {
    return std::make_unique<LineBody>(skeleton, std::move(bones), sizes, positions0, rotations0);
}

std::unique_ptr<BodyActors> makeSurfaceBody(const core::Skeleton& skeleton, std::vector<Bone> bones,
                                            const FigureSizes& sizes, const glm::dvec3* positions0,
                                            const glm::dquat* rotations0) {
    return std::make_unique<SurfaceBody>(skeleton, std::move(bones), sizes, positions0, rotations0);
}

}  // namespace kinema::ui::detail
