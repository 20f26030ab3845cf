// The mesh body model: a segmented mannequin generated from the skeleton (one rounded part per bone,
// attached to the bone's parent joint), and user parts read from OBJ, STL or 3DS files.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkAppendPolyData.h>
#include <vtk3DSImporter.h>
#include <vtkMapper.h>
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
#include "ui/scene/SceneBodies.h"
#include "ui/scene/SceneTrunk.h"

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
    sphere->SetThetaResolution(16);
    sphere->SetPhiResolution(10);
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
        // Without normals the importer hands its meshes to the mappers directly (with normals it puts a
        // normals filter and a stripper in between, whose outputs are empty until rendered); normals are
        // computed below as for the other formats.
        importer->ComputeNormalsOff();
        importer->Update();
        vtkNew<vtkAppendPolyData> append;
        vtkActorCollection* actors = importer->GetRenderer() ? importer->GetRenderer()->GetActors() : nullptr;
        if (actors) {
            actors->InitTraversal();
            while (vtkActor* a = actors->GetNextActor()) {
                if (!a->GetMapper()) continue;
                a->GetMapper()->Update();
                if (auto* input = vtkPolyData::SafeDownCast(a->GetMapper()->GetInput())) append->AddInputData(input);
            }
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

// One part: a shape in the frame of the joint it is attached to.
struct MeshPart {
    int joint = 0;
    bool user = false;
    TriangleShape shape;
};

// All parts in two CPU-posed meshes (generated parts, closed, with back-face culling; users' parts, which
// may be open, without) and one flattened shadow. One actor per part cost 26 ms a frame for 59 parts on
// llvmpipe (RenderBench), most of it per-actor overhead on the UI thread.
class MeshBody : public BodyActors {
public:
    MeshBody(const core::Skeleton& skeleton, std::vector<Bone> bones, const FigureSizes& sizes,
             const glm::dvec3* positions0, const glm::dquat* rotations0)
        : m_trunk(skeleton, sizes, positions0, rotations0, true), m_height(sizes.height), m_floorY(sizes.floorY + 1e-4),
          m_colours(static_cast<std::size_t>(skeleton.jointCount()), Rgb{180, 180, 180}) {
        for (const Bone& b : bones) {
            const double length = glm::length(positions0[b.to] - positions0[b.from]);
            m_segmentLength[b.from] = std::max(m_segmentLength[b.from], length);
            if (m_trunk.coversBone(b.from, b.to)) continue;  // one head and one torso instead
            const core::Joint& from = skeleton.joint(b.from);
            const core::Joint& to = skeleton.joint(b.to);
            // The child's offset in the parent's frame at the first frame (position channels may move it).
            const glm::dvec3 offset =
                glm::inverse(rotations0[b.from]) * (positions0[b.to] - positions0[b.from]);
            const double r = sizes.height * partRadius(from.name, to.name, glm::length(offset) / sizes.height,
                                                       from.parent < 0);
            m_parts.push_back({b.from, false, triangulated(makePart(offset, r))});
        }
        m_user.actor->GetProperty()->BackfaceCullingOff();
        rebuild();
    }

    void addTo(vtkRenderer* r) override {
        for (vtkActor* a : actors()) r->AddActor(a);
        m_trunk.addTo(r);
    }
    void removeFrom(vtkRenderer* r) override {
        for (vtkActor* a : actors()) r->RemoveActor(a);
        m_trunk.removeFrom(r);
    }
    void setVisible(bool visible, bool shadow) override {
        m_generated.actor->SetVisibility(visible);
        m_user.actor->SetVisibility(visible && m_userPoints > 0);
        m_shadow.actor->SetVisibility(visible && shadow);
        m_trunk.setVisible(visible, shadow);
    }
    vtkPolyData* headShape() override { return m_trunk.hasHead() ? m_trunk.head.poly.Get() : nullptr; }
    vtkPolyData* torsoShape() override { return m_trunk.hasTorso() ? m_trunk.torso.poly.Get() : nullptr; }
    void update(const glm::dvec3* positions, const glm::dquat* rotations) override {
        m_trunk.update(positions, rotations);
        float* gp = m_generated.pointData();
        float* gn = m_generated.normalData();
        float* up = m_user.pointData();
        float* un = m_user.normalData();
        float* sp = m_shadow.pointData();
        const auto floorY = static_cast<float>(m_floorY);
        for (const MeshPart* part : m_drawn) {
            const glm::dmat3 r = glm::mat3_cast(rotations[part->joint]);
            const glm::dvec3& t = positions[part->joint];
            float*& pts = part->user ? up : gp;
            float*& nrm = part->user ? un : gn;
            for (std::size_t v = 0; v < part->shape.points.size(); ++v) {
                const glm::dvec3 p = r * glm::dvec3(part->shape.points[v]) + t;
                const glm::dvec3 n = r * glm::dvec3(part->shape.normals[v]);
                for (int k = 0; k < 3; ++k) {
                    pts[k] = static_cast<float>(p[k]);
                    nrm[k] = static_cast<float>(n[k]);
                }
                sp[0] = pts[0];
                sp[1] = floorY;
                sp[2] = pts[2];
                pts += 3;
                nrm += 3;
                sp += 3;
            }
        }
        m_generated.geometryModified();
        m_user.geometryModified();
        m_shadow.points->Modified();
    }
    void setColours(const std::vector<Rgb>& c) override {
        m_colours = c;
        std::uint8_t* out = m_generated.colourData();
        for (const MeshPart* part : m_drawn) {
            if (part->user) continue;
            const Rgb& rgb = c[static_cast<std::size_t>(part->joint)];
            for (std::size_t v = 0; v < part->shape.points.size(); ++v, out += 3) std::copy(rgb.begin(), rgb.end(), out);
        }
        m_generated.colours->Modified();
        m_trunk.setColours(c);
    }
    std::pair<double, double> loadPart(int joint, const std::string& path) override {
        TriangleShape shape = triangulated(readPart(path));
        // A part far from its segment's size was most likely written in other units (millimetres for a
        // skeleton in centimetres or metres...): scale it by the power of ten that brings it nearest.
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (const glm::vec3& p : shape.points) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        const double size = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
        const auto known = m_segmentLength.find(joint);
        const double segment = known != m_segmentLength.end() && known->second > 0.0 ? known->second : m_height * 0.1;
        const double ratio = size > 0.0 ? size / segment : 1.0;
        const double scale = std::pow(10.0, -std::round(std::log10(ratio)));
        if (scale != 1.0)
            for (glm::vec3& p : shape.points) p *= static_cast<float>(scale);
        m_parts.erase(std::remove_if(m_parts.begin(), m_parts.end(),
                                     [joint](const MeshPart& p) { return p.user && p.joint == joint; }),
                      m_parts.end());
        m_parts.push_back({joint, true, std::move(shape)});
        if (joint == m_trunk.headJoint()) m_trunk.setHeadReplaced(true);
        rebuild();
        return {scale, ratio};
    }

private:
    std::array<vtkActor*, 3> actors() { return {m_generated.actor.Get(), m_user.actor.Get(), m_shadow.actor.Get()}; }

    // The parts drawn (a user's part replaces the generated one of its joint) and the meshes' topology.
    void rebuild() {
        m_drawn.clear();
        for (const MeshPart& p : m_parts)
            if (p.user) m_drawn.push_back(&p);
        for (const MeshPart& p : m_parts)
            if (!p.user && std::none_of(m_drawn.begin(), m_drawn.end(), [&p](const MeshPart* u) { return u->user && u->joint == p.joint; }))
                m_drawn.push_back(&p);
        // Generated parts first in the shadow's points, as update() writes them: order m_drawn that way.
        std::stable_partition(m_drawn.begin(), m_drawn.end(), [](const MeshPart* p) { return !p->user; });
        auto generated = vtkSmartPointer<vtkCellArray>::New();
        auto user = vtkSmartPointer<vtkCellArray>::New();
        auto shadow = vtkSmartPointer<vtkCellArray>::New();
        vtkIdType generatedPoints = 0, userPoints = 0;
        for (const MeshPart* p : m_drawn) {
            vtkIdType& base = p->user ? userPoints : generatedPoints;
            appendTriangles(p->user ? user : generated, p->shape, base);
            base += static_cast<vtkIdType>(p->shape.points.size());
        }
        vtkIdType shadowBase = 0;
        for (const MeshPart* p : m_drawn) {
            appendTriangles(shadow, p->shape, shadowBase);
            shadowBase += static_cast<vtkIdType>(p->shape.points.size());
        }
        m_generated.build(generatedPoints, generated);
        m_user.build(userPoints, user);
        m_userPoints = userPoints;
        constexpr Rgb kUserPartColour{217, 199, 173};  // users' parts keep one skin colour
        for (vtkIdType i = 0; i < userPoints; ++i)
            std::copy(kUserPartColour.begin(), kUserPartColour.end(), m_user.colourData() + 3 * i);
        m_shadow.build(shadowBase, shadow);
        setColours(m_colours);
    }

    Trunk m_trunk;
    std::map<int, double> m_segmentLength;  ///< per joint: its longest bone at the first frame, file units
    double m_height = 1.0;
    double m_floorY;
    std::vector<MeshPart> m_parts;
    std::vector<const MeshPart*> m_drawn;
    std::vector<Rgb> m_colours;
    PosedMesh m_generated;
    PosedMesh m_user;
    ShadowMesh m_shadow;
    vtkIdType m_userPoints = 0;
};

}  // namespace

std::unique_ptr<BodyActors> makeMeshBody(const core::Skeleton& skeleton, std::vector<Bone> bones,
                                         const FigureSizes& sizes, const glm::dvec3* positions0,
                                         const glm::dquat* rotations0) {
    return std::make_unique<MeshBody>(skeleton, std::move(bones), sizes, positions0, rotations0);
}

}  // namespace kinema::ui::detail
