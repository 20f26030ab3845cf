// The mesh body model: a segmented mannequin generated from the skeleton (one rounded part per bone,
// attached to the bone's parent joint), and user parts read from OBJ, STL or 3DS files.

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkAppendPolyData.h>
#include <vtk3DSImporter.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSTLReader.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

#include "core/Error.h"
#include "ui/SceneBodies.h"

namespace kinema::ui::detail {
namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

bool hasAny(const std::string& s, std::initializer_list<const char*> words) {
    for (const char* w : words)
        if (s.find(w) != std::string::npos) return true;
    return false;
}

bool isTorso(const std::string& n) {
    return hasAny(n, {"hip", "pelvis", "spine", "chest", "abdomen", "torso", "back", "waist"}) &&
           !hasAny(n, {"uphip", "lefthip", "righthip", "l_hip", "r_hip"});
}

// Radius of the part from joint `from` towards `to`, as a fraction of the standing height.
double partRadius(const std::string& fromName, const std::string& toName, double lengthOverHeight,
                  bool fromIsRoot) {
    const std::string f = lower(fromName);
    const std::string t = lower(toName);
    if (hasAny(f, {"thumb", "index", "middle", "ring", "pinky", "finger", "toe_end", "hand_end"}))
        return 0.007;
    if (fromIsRoot || isTorso(f)) {
        if (isTorso(t) || hasAny(t, {"neck", "head"})) return 0.075;
        return 0.045;  // towards a hip or a shoulder: the girdles
    }
    if (hasAny(f, {"head"})) return std::max(0.055, lengthOverHeight * 0.55);
    if (hasAny(f, {"neck"})) return 0.028;
    if (hasAny(f, {"upleg", "thigh", "femur"}) || f == "lefthip" || f == "righthip") return 0.05;
    if (hasAny(f, {"leg", "shin", "knee", "calf", "tibia"})) return 0.037;
    if (hasAny(f, {"foot", "ankle", "toe"})) return 0.025;
    if (hasAny(f, {"shoulder", "collar", "clavicle"})) return 0.03;
    if (hasAny(f, {"forearm", "elbow", "lowerarm"})) return 0.027;
    if (hasAny(f, {"arm", "humerus"})) return 0.032;
    if (hasAny(f, {"hand", "wrist"})) return 0.022;
    return std::clamp(0.15 * lengthOverHeight, 0.008, 0.04);
}

// A rounded part from the origin to `offset` (joint-local coordinates), radius `radius`.
vtkSmartPointer<vtkPolyData> makePart(const glm::dvec3& offset, double radius) {
    const double length = glm::length(offset);
    const glm::dvec3 u = offset / length;
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(20);
    sphere->SetPhiResolution(12);
    vtkNew<vtkTransform> t;
    t->PostMultiply();
    const double half = std::max(0.5 * length * 1.1, radius);
    t->Scale(half, radius, radius);
    const glm::dvec3 x(1.0, 0.0, 0.0);
    const glm::dvec3 axis = glm::cross(x, u);
    const double angle = glm::degrees(std::atan2(glm::length(axis), glm::dot(x, u)));
    if (glm::length(axis) > 1e-9) t->RotateWXYZ(angle, axis.x, axis.y, axis.z);
    else if (glm::dot(x, u) < 0.0) t->RotateZ(180.0);
    const glm::dvec3 mid = 0.5 * offset;
    t->Translate(mid.x, mid.y, mid.z);
    vtkNew<vtkTransformPolyDataFilter> f;
    f->SetInputConnection(sphere->GetOutputPort());
    f->SetTransform(t);
    f->Update();
    vtkSmartPointer<vtkPolyData> out = f->GetOutput();
    return out;
}

vtkSmartPointer<vtkPolyData> readPart(const std::string& path) {
    const std::string ext = lower(std::filesystem::path(path).extension().string());
    if (!std::filesystem::exists(path)) throw IoError(path + ": no such file");
    vtkSmartPointer<vtkPolyData> poly;
    if (ext == ".obj") {
        vtkNew<vtkOBJReader> r;
        r->SetFileName(path.c_str());
        r->Update();
        poly = r->GetOutput();
    } else if (ext == ".stl") {
        vtkNew<vtkSTLReader> r;
        r->SetFileName(path.c_str());
        r->Update();
        poly = r->GetOutput();
    } else if (ext == ".3ds") {
        vtkNew<vtk3DSImporter> importer;
        importer->SetFileName(path.c_str());
        importer->ComputeNormalsOn();
        importer->Update();
        vtkNew<vtkAppendPolyData> append;
        vtkActorCollection* actors = importer->GetRenderer() ? importer->GetRenderer()->GetActors() : nullptr;
        if (actors) {
            actors->InitTraversal();
            while (vtkActor* a = actors->GetNextActor())
                if (auto* input = vtkPolyData::SafeDownCast(a->GetMapper() ? a->GetMapper()->GetInput() : nullptr))
                    append->AddInputData(input);
        }
        if (append->GetNumberOfInputConnections(0) > 0) {
            append->Update();
            poly = append->GetOutput();
        }
    } else {
        throw Error(path + ": unsupported mesh format \"" + ext + "\" (use .obj, .stl or .3ds)");
    }
    if (!poly || poly->GetNumberOfPoints() == 0) throw Error(path + ": no geometry could be read");
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(poly);
    normals->Update();
    vtkSmartPointer<vtkPolyData> out = normals->GetOutput();
    return out;
}

struct Part {
    int joint = 0;   // the joint whose frame the part is attached to
    int colourJoint = 0;
    bool user = false;
    vtkSmartPointer<vtkActor> actor;
    vtkSmartPointer<vtkActor> shadow;
};

class MeshBody : public BodyActors {
public:
    MeshBody(const core::Skeleton& skeleton, std::vector<Bone> bones, const FigureSizes& sizes,
             const glm::dvec3* positions0, const glm::dquat* rotations0)
        : m_floorY(sizes.floorY), m_shadowMatrix(shadowMatrix(sizes.floorY + 1e-4)) {
        for (const Bone& b : bones) {
            const core::Joint& from = skeleton.joint(b.from);
            const core::Joint& to = skeleton.joint(b.to);
            // The child's offset in the parent's frame at the first frame (position channels may move it).
            const glm::dvec3 offset =
                glm::inverse(rotations0[b.from]) * (positions0[b.to] - positions0[b.from]);
            const double r = sizes.height * partRadius(from.name, to.name, glm::length(offset) / sizes.height,
                                                       from.parent < 0);
            addPart(b.from, b.from, makePart(offset, r), false);
        }
    }

    void addTo(vtkRenderer* r) override {
        m_renderer = r;
        for (auto& p : m_parts) {
            r->AddActor(p.actor);
            r->AddActor(p.shadow);
        }
    }
    void removeFrom(vtkRenderer* r) override {
        for (auto& p : m_parts) {
            r->RemoveActor(p.actor);
            r->RemoveActor(p.shadow);
        }
        m_renderer = nullptr;
    }
    void setVisible(bool visible, bool shadow) override {
        m_visible = visible;
        m_shadowVisible = shadow;
        for (auto& p : m_parts) {
            const bool on = visible && (p.user || !hasUserPart(p.joint));
            p.actor->SetVisibility(on);
            p.shadow->SetVisibility(on && shadow);
        }
    }
    void update(const glm::dvec3* positions, const glm::dquat* rotations) override {
        for (auto& p : m_parts) {
            const glm::dmat3 r = glm::mat3_cast(rotations[p.joint]);
            const glm::dvec3& t = positions[p.joint];
            vtkMatrix4x4* m = p.actor->GetUserMatrix();
            for (int i = 0; i < 3; ++i) {
                for (int k = 0; k < 3; ++k) m->SetElement(i, k, r[k][i]);  // glm is column-major
                m->SetElement(i, 3, t[i]);
            }
            m->Modified();
            vtkMatrix4x4::Multiply4x4(m_shadowMatrix, m, p.shadow->GetUserMatrix());
            p.shadow->GetUserMatrix()->Modified();
        }
    }
    void setColours(const std::vector<Rgb>& c) override {
        for (auto& p : m_parts) {
            if (p.user) continue;
            const Rgb& rgb = c[static_cast<std::size_t>(p.colourJoint)];
            p.actor->GetProperty()->SetColor(rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0);
        }
    }
    void loadPart(int joint, const std::string& path) override {
        vtkSmartPointer<vtkPolyData> poly = readPart(path);
        for (auto it = m_parts.begin(); it != m_parts.end();)
            if (it->user && it->joint == joint) {
                if (m_renderer) {
                    m_renderer->RemoveActor(it->actor);
                    m_renderer->RemoveActor(it->shadow);
                }
                it = m_parts.erase(it);
            } else {
                ++it;
            }
        Part& p = addPart(joint, joint, poly, true);
        p.actor->GetProperty()->SetColor(0.85, 0.78, 0.68);
        if (m_renderer) {
            m_renderer->AddActor(p.actor);
            m_renderer->AddActor(p.shadow);
        }
        setVisible(m_visible, m_shadowVisible);
    }

private:
    Part& addPart(int joint, int colourJoint, vtkPolyData* poly, bool user) {
        Part p;
        p.joint = joint;
        p.colourJoint = colourJoint;
        p.user = user;
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputData(poly);
        mapper->ScalarVisibilityOff();
        p.actor = vtkSmartPointer<vtkActor>::New();
        p.actor->SetMapper(mapper);
        p.actor->SetUserMatrix(vtkSmartPointer<vtkMatrix4x4>::New());
        p.actor->GetProperty()->SetSpecular(0.2);
        p.actor->GetProperty()->SetSpecularPower(15.0);
        p.shadow = vtkSmartPointer<vtkActor>::New();
        p.shadow->SetMapper(mapper);
        p.shadow->SetUserMatrix(vtkSmartPointer<vtkMatrix4x4>::New());
        p.shadow->GetProperty()->SetColor(kShadowColour[0], kShadowColour[1], kShadowColour[2]);
        p.shadow->GetProperty()->LightingOff();
        p.shadow->PickableOff();
        m_parts.push_back(p);
        return m_parts.back();
    }
    bool hasUserPart(int joint) const {
        return std::any_of(m_parts.begin(), m_parts.end(), [joint](const Part& p) { return p.user && p.joint == joint; });
    }

    double m_floorY;
    vtkSmartPointer<vtkMatrix4x4> m_shadowMatrix;
    std::vector<Part> m_parts;
    vtkRenderer* m_renderer = nullptr;
    bool m_visible = true;
    bool m_shadowVisible = true;
};

}  // namespace

std::unique_ptr<BodyActors> makeMeshBody(const core::Skeleton& skeleton, std::vector<Bone> bones,
                                         const FigureSizes& sizes, const glm::dvec3* positions0,
                                         const glm::dquat* rotations0) {
    return std::make_unique<MeshBody>(skeleton, std::move(bones), sizes, positions0, rotations0);
}

}  // namespace kinema::ui::detail
