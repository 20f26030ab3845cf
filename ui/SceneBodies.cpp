// The line (stick figure) and surface (capsules and spheres) body models.

#include "ui/SceneBodies.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCylinderSource.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>

namespace kinema::ui::detail {

std::vector<Bone> drawableBones(const core::Skeleton& skeleton, const glm::dvec3* rest, double height) {
    std::vector<Bone> bones;
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const int p = skeleton.joint(j).parent;
        if (p < 0) continue;
        if (glm::length(rest[j] - rest[p]) < 1e-3 * height) continue;
        bones.push_back({p, j});
    }
    return bones;
}

vtkSmartPointer<vtkMatrix4x4> shadowMatrix(double floorY) {
    auto m = vtkSmartPointer<vtkMatrix4x4>::New();
    m->Identity();
    m->SetElement(1, 1, 0.0);
    m->SetElement(1, 3, floorY);
    return m;
}

namespace {

void styleShadow(vtkActor* actor, double floorY) {
    actor->SetUserMatrix(shadowMatrix(floorY + 1e-4));
    actor->GetProperty()->SetColor(kShadowColour[0], kShadowColour[1], kShadowColour[2]);
    actor->GetProperty()->LightingOff();
    actor->PickableOff();
}

vtkSmartPointer<vtkUnsignedCharArray> colourArray(vtkIdType count) {
    auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colours->SetName("colors");
    colours->SetNumberOfComponents(3);
    colours->SetNumberOfTuples(count);
    colours->Fill(180);
    return colours;
}

// Stick figure: joints as round points, bones as tubes of constant pixel width, one actor.
class LineBody : public BodyActors {
public:
    LineBody(const core::Skeleton& skeleton, std::vector<Bone> bones, const FigureSizes& sizes)
        : m_bones(std::move(bones)) {
        const vtkIdType n = skeleton.jointCount();
        m_points->SetDataTypeToFloat();
        m_points->SetNumberOfPoints(n);
        auto verts = vtkSmartPointer<vtkCellArray>::New();
        for (vtkIdType j = 0; j < n; ++j)
            if (!skeleton.joint(static_cast<int>(j)).isEndSite) {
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
        m_actor->GetProperty()->SetLineWidth(5.0f);
        m_actor->GetProperty()->SetPointSize(11.0f);
        m_actor->GetProperty()->RenderLinesAsTubesOn();
        m_actor->GetProperty()->RenderPointsAsSpheresOn();

        auto shadowMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
        shadowMapper->SetInputData(m_poly);
        shadowMapper->ScalarVisibilityOff();
        m_shadow->SetMapper(shadowMapper);
        m_shadow->GetProperty()->SetLineWidth(5.0f);
        m_shadow->GetProperty()->SetPointSize(9.0f);
        styleShadow(m_shadow, sizes.floorY);
    }

    void addTo(vtkRenderer* r) override {
        r->AddActor(m_actor);
        r->AddActor(m_shadow);
    }
    void removeFrom(vtkRenderer* r) override {
        r->RemoveActor(m_actor);
        r->RemoveActor(m_shadow);
    }
    void setVisible(bool visible, bool shadow) override {
        m_actor->SetVisibility(visible);
        m_shadow->SetVisibility(visible && shadow);
    }
    void update(const glm::dvec3* positions, const glm::dquat*) override {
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
    }

private:
    std::vector<Bone> m_bones;
    std::vector<int> m_vertJoints;
    vtkNew<vtkPoints> m_points;
    vtkNew<vtkPolyData> m_poly;
    vtkSmartPointer<vtkUnsignedCharArray> m_colours;
    vtkNew<vtkActor> m_actor;
    vtkNew<vtkActor> m_shadow;
};

// Capsules: a sphere per joint and a cylinder per bone, both instanced glyphs (one draw call each).
class SurfaceBody : public BodyActors {
public:
    SurfaceBody(const core::Skeleton& skeleton, std::vector<Bone> bones, const FigureSizes& sizes)
        : m_bones(std::move(bones)) {
        const vtkIdType n = skeleton.jointCount();
        m_jointPoints->SetDataTypeToFloat();
        m_jointPoints->SetNumberOfPoints(n);
        m_joints->SetPoints(m_jointPoints);
        auto radius = vtkSmartPointer<vtkFloatArray>::New();
        radius->SetName("radius");
        radius->SetNumberOfTuples(n);
        for (vtkIdType j = 0; j < n; ++j)
            radius->SetValue(j, static_cast<float>(skeleton.joint(static_cast<int>(j)).isEndSite
                                                       ? sizes.boneRadius
                                                       : sizes.jointRadius));
        m_joints->GetPointData()->AddArray(radius);
        m_jointColours = colourArray(n);
        m_joints->GetPointData()->SetScalars(m_jointColours);

        const auto b = static_cast<vtkIdType>(m_bones.size());
        m_bonePoints->SetDataTypeToFloat();
        m_bonePoints->SetNumberOfPoints(b);
        m_bonePoly->SetPoints(m_bonePoints);
        m_direction->SetName("direction");
        m_direction->SetNumberOfComponents(3);
        m_direction->SetNumberOfTuples(b);
        m_scale->SetName("scale");
        m_scale->SetNumberOfComponents(3);
        m_scale->SetNumberOfTuples(b);
        m_boneRadius = static_cast<float>(sizes.boneRadius);
        m_bonePoly->GetPointData()->AddArray(m_direction);
        m_bonePoly->GetPointData()->AddArray(m_scale);
        m_boneColours = colourArray(b);
        m_bonePoly->GetPointData()->SetScalars(m_boneColours);

        vtkNew<vtkSphereSource> sphere;
        sphere->SetRadius(1.0);
        sphere->SetThetaResolution(20);
        sphere->SetPhiResolution(14);
        // Unit cylinder from x = 0 to x = 1, radius 1.
        vtkNew<vtkCylinderSource> cylinder;
        cylinder->SetRadius(1.0);
        cylinder->SetHeight(1.0);
        cylinder->SetResolution(18);
        cylinder->CappingOff();
        vtkNew<vtkTransform> toX;
        toX->Translate(0.5, 0.0, 0.0);
        toX->RotateZ(-90.0);
        vtkNew<vtkTransformPolyDataFilter> cylinderX;
        cylinderX->SetInputConnection(cylinder->GetOutputPort());
        cylinderX->SetTransform(toX);

        auto jointMapper = [&](bool colours) {
            auto m = vtkSmartPointer<vtkGlyph3DMapper>::New();
            m->SetInputData(m_joints);
            m->SetSourceConnection(sphere->GetOutputPort());
            m->SetScaleArray("radius");
            m->SetScaleModeToScaleByMagnitude();
            m->OrientOff();
            m->SetColorModeToDirectScalars();
            m->SetScalarVisibility(colours);
            return m;
        };
        auto boneMapper = [&](bool colours) {
            auto m = vtkSmartPointer<vtkGlyph3DMapper>::New();
            m->SetInputData(m_bonePoly);
            m->SetSourceConnection(cylinderX->GetOutputPort());
            m->SetScaleArray("scale");
            m->SetScaleModeToScaleByVectorComponents();
            m->SetOrientationArray("direction");
            m->SetOrientationModeToDirection();
            m->SetColorModeToDirectScalars();
            m->SetScalarVisibility(colours);
            return m;
        };
        m_jointActor->SetMapper(jointMapper(true));
        m_boneActor->SetMapper(boneMapper(true));
        m_jointShadow->SetMapper(jointMapper(false));
        m_boneShadow->SetMapper(boneMapper(false));
        for (vtkActor* a : {m_jointActor.Get(), m_boneActor.Get()}) {
            a->GetProperty()->SetSpecular(0.25);
            a->GetProperty()->SetSpecularPower(20.0);
        }
        styleShadow(m_jointShadow, sizes.floorY);
        styleShadow(m_boneShadow, sizes.floorY);
    }

    void addTo(vtkRenderer* r) override {
        for (vtkActor* a : actors()) r->AddActor(a);
    }
    void removeFrom(vtkRenderer* r) override {
        for (vtkActor* a : actors()) r->RemoveActor(a);
    }
    void setVisible(bool visible, bool shadow) override {
        m_jointActor->SetVisibility(visible);
        m_boneActor->SetVisibility(visible);
        m_jointShadow->SetVisibility(visible && shadow);
        m_boneShadow->SetVisibility(visible && shadow);
    }
    void update(const glm::dvec3* positions, const glm::dquat*) override {
        float* jp = static_cast<vtkFloatArray*>(m_jointPoints->GetData())->GetPointer(0);
        for (vtkIdType j = 0; j < m_jointPoints->GetNumberOfPoints(); ++j)
            for (int k = 0; k < 3; ++k) jp[3 * j + k] = static_cast<float>(positions[j][k]);
        float* bp = static_cast<vtkFloatArray*>(m_bonePoints->GetData())->GetPointer(0);
        float* dir = m_direction->GetPointer(0);
        float* scale = m_scale->GetPointer(0);
        for (std::size_t i = 0; i < m_bones.size(); ++i) {
            const glm::dvec3& a = positions[m_bones[i].from];
            const glm::dvec3 d = positions[m_bones[i].to] - a;
            for (int k = 0; k < 3; ++k) {
                bp[3 * i + static_cast<std::size_t>(k)] = static_cast<float>(a[k]);
                dir[3 * i + static_cast<std::size_t>(k)] = static_cast<float>(d[k]);
            }
            scale[3 * i] = static_cast<float>(glm::length(d));
            scale[3 * i + 1] = m_boneRadius;
            scale[3 * i + 2] = m_boneRadius;
        }
        m_jointPoints->Modified();
        m_bonePoints->Modified();
        m_direction->Modified();
        m_scale->Modified();
        m_joints->Modified();
        m_bonePoly->Modified();
    }
    void setColours(const std::vector<Rgb>& c) override {
        std::uint8_t* jc = m_jointColours->GetPointer(0);
        for (std::size_t j = 0; j < c.size(); ++j)
            for (std::size_t k = 0; k < 3; ++k) jc[3 * j + k] = c[j][k];
        std::uint8_t* bc = m_boneColours->GetPointer(0);
        for (std::size_t i = 0; i < m_bones.size(); ++i)
            for (std::size_t k = 0; k < 3; ++k) bc[3 * i + k] = c[static_cast<std::size_t>(m_bones[i].from)][k];
        m_jointColours->Modified();
        m_boneColours->Modified();
        m_joints->Modified();
        m_bonePoly->Modified();
    }

private:
    std::array<vtkActor*, 4> actors() {
        return {m_jointActor.Get(), m_boneActor.Get(), m_jointShadow.Get(), m_boneShadow.Get()};
    }

    std::vector<Bone> m_bones;
    float m_boneRadius = 1.0f;
    vtkNew<vtkPoints> m_jointPoints;
    vtkNew<vtkPolyData> m_joints;
    vtkSmartPointer<vtkUnsignedCharArray> m_jointColours;
    vtkNew<vtkPoints> m_bonePoints;
    vtkNew<vtkPolyData> m_bonePoly;
    vtkNew<vtkFloatArray> m_direction;
    vtkNew<vtkFloatArray> m_scale;
    vtkSmartPointer<vtkUnsignedCharArray> m_boneColours;
    vtkNew<vtkActor> m_jointActor;
    vtkNew<vtkActor> m_boneActor;
    vtkNew<vtkActor> m_jointShadow;
    vtkNew<vtkActor> m_boneShadow;
};

}  // namespace

std::unique_ptr<BodyActors> makeLineBody(const core::Skeleton& skeleton, std::vector<Bone> bones,
                                         const FigureSizes& sizes) {
    return std::make_unique<LineBody>(skeleton, std::move(bones), sizes);
}

std::unique_ptr<BodyActors> makeSurfaceBody(const core::Skeleton& skeleton, std::vector<Bone> bones,
                                            const FigureSizes& sizes) {
    return std::make_unique<SurfaceBody>(skeleton, std::move(bones), sizes);
}

}  // namespace kinema::ui::detail
