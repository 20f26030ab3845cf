#pragma once
// Internal to ui/: the VTK actors of the three body models. Only Scene.cpp and the body model files
// include this header.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <vtkActor.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include "core/ForwardKinematics.h"
#include "core/JointRoles.h"
#include "core/Skeleton.h"

class vtkCellArray;
class vtkRenderer;
class vtkMatrix4x4;

namespace kinema::ui::detail {

/// A drawn bone from joint `from` to its child joint `to`.
struct Bone {
    int from = 0;
    int to = 0;
};

/// Sizes of the drawn figure in file units, from its standing height.
struct FigureSizes {
    double height = 1.0;
    double jointRadius = 0.02;
    double boneRadius = 0.012;
    double floorY = 0.0;
    /// Per joint: drawn as nothing (a root that carries no motion, e.g. a game studio's `joint_Root` at the
    /// origin above the hips); bones from it are not drawn either. Empty: every joint is drawn.
    std::vector<bool> hiddenJoints;
    /// The joints' roles (pelvis, hips, shoulders, head...): where the head and the torso go (SceneTrunk.h).
    core::JointRoleMap roles;
    bool hidden(int joint) const {
        return static_cast<std::size_t>(joint) < hiddenJoints.size() && hiddenJoints[static_cast<std::size_t>(joint)];
    }
};

using Rgb = std::array<std::uint8_t, 3>;

/// The bones worth drawing: parent-child pairs apart by more than a tiny fraction of the height in
/// the pose `positions` (world, file units) whose parent is not one of `sizes.hiddenJoints`.
std::vector<Bone> drawableBones(const core::Skeleton& skeleton, const glm::dvec3* positions, const FigureSizes& sizes);
/// Per joint: a root that carries no motion (no channels, or a world position and rotation that stay the
/// same, to 1e-9 of the height, over every frame of `poses`) and is not `pelvis` (the pelvis role's
/// joint, never hidden: a capture standing still keeps its legs).
std::vector<bool> motionlessRoots(const core::Skeleton& skeleton, const core::PoseCache& poses, int pelvis,
                                  double height);

/// A matrix that flattens geometry onto the floor plane y = floorY (the shadow of a light overhead).
vtkSmartPointer<vtkMatrix4x4> shadowMatrix(double floorY);
/// Colour of the figure's shadow on the floor. Opaque on purpose: a translucent shadow sends every frame
/// through VTK's translucent pass, which cost 12 ms of the 17 ms of a frame on llvmpipe (RenderBench).
inline constexpr double kShadowColour[3] = {0.62, 0.64, 0.68};

/// Geometry of one shape as triangles: points, normals, and three point ids per triangle.
struct TriangleShape {
    std::vector<glm::vec3> points;
    std::vector<glm::vec3> normals;
    std::vector<vtkIdType> triangles;
};
/// The polygons of `poly` as triangles, with its point normals (computed when it has none).
TriangleShape triangulated(vtkPolyData* poly);
/// Appends the triangles of `shape` to `cells`, its point ids offset by `base`.
void appendTriangles(vtkCellArray* cells, const TriangleShape& shape, vtkIdType base);

/// A triangle mesh posed on the CPU every frame and drawn in one call: one buffer upload and no
/// per-actor cost (one actor per segment, or instanced glyphs, cost 5-18 ms a frame on llvmpipe).
struct PosedMesh {
    vtkNew<vtkPoints> points;
    vtkNew<vtkFloatArray> normals;
    vtkSmartPointer<vtkUnsignedCharArray> colours;
    vtkNew<vtkPolyData> poly;
    vtkNew<vtkActor> actor;
    /// Sizes the arrays for `pointCount` points and sets the triangles. Closed shapes only: the actor
    /// culls back faces (half the rasterising).
    void build(vtkIdType pointCount, vtkCellArray* triangles);
    float* pointData() { return static_cast<vtkFloatArray*>(points->GetData())->GetPointer(0); }
    float* normalData() { return normals->GetPointer(0); }
    std::uint8_t* colourData() { return colours->GetPointer(0); }
    void geometryModified() {
        points->Modified();
        normals->Modified();
    }
};

/// The figure's shadow on the floor: flat triangles in the shadow colour, unlit.
struct ShadowMesh {
    vtkNew<vtkPoints> points;
    vtkNew<vtkPolyData> poly;
    vtkNew<vtkActor> actor;
    void build(vtkIdType pointCount, vtkCellArray* triangles);
    float* pointData() { return static_cast<vtkFloatArray*>(points->GetData())->GetPointer(0); }
};

/// One body model's actors (and their shadow).
class BodyActors {
public:
    virtual ~BodyActors() = default;
    virtual void addTo(vtkRenderer* renderer) = 0;
    virtual void removeFrom(vtkRenderer* renderer) = 0;
    virtual void setVisible(bool visible, bool shadow) = 0;
    /// World positions (file units) and world rotations of every joint.
    virtual void update(const glm::dvec3* positions, const glm::dquat* rotations) = 0;
    /// One colour per joint; a bone takes the colour of the joint it starts at (whose rotation moves it).
    virtual void setColours(const std::vector<Rgb>& jointColours) = 0;
    /// Attaches a user's part to the segment starting at `joint` (mesh model only), scaled by a power of ten
    /// when its size is far from the segment's; returns {scale applied, part size / segment length before}.
    /// Throws kinema::Error.
    virtual std::pair<double, double> loadPart(int /*joint*/, const std::string& /*path*/) { return {1.0, 1.0}; }
    /// Multiplies the widths drawn in pixels (lines, points) by `scale` (Scene::setPixelScale); models drawn
    /// in file units ignore it.
    virtual void setPixelScale(double /*scale*/) {}
    /// The head's and the torso's shapes (tests): null when the model has none.
    virtual vtkPolyData* headShape() { return nullptr; }
    virtual vtkPolyData* torsoShape() { return nullptr; }
};

/// The stick figure with a round head; `positions0`, `rotations0`: the first frame (world), for the head.
std::unique_ptr<BodyActors> makeLineBody(const core::Skeleton& skeleton, std::vector<Bone> bones,
                                         const FigureSizes& sizes, const glm::dvec3* positions0,
                                         const glm::dquat* rotations0);
/// Capsules and spheres, with one head and one torso (SceneTrunk.h) instead of the spine's capsules.
std::unique_ptr<BodyActors> makeSurfaceBody(const core::Skeleton& skeleton, std::vector<Bone> bones,
                                            const FigureSizes& sizes, const glm::dvec3* positions0,
                                            const glm::dquat* rotations0);
/// The segmented mannequin: one generated part per bone, in the parent joint's frame, shaped after the
/// pose (positions, rotations: world) of the first frame; one head and one torso (SceneTrunk.h) instead of
/// the head's and the spine's parts.
std::unique_ptr<BodyActors> makeMeshBody(const core::Skeleton& skeleton, std::vector<Bone> bones,
                                         const FigureSizes& sizes, const glm::dvec3* positions0,
                                         const glm::dquat* rotations0);

}  // namespace kinema::ui::detail
