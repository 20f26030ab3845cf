#pragma once
// Internal to ui/scene: the Scene's VTK objects and state (Scene.cpp builds and poses them; SceneOffscreen.cpp
// renders them into images). Nothing outside ui/scene includes this.

#include <algorithm>
#include <array>
#include <cmath>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkFollower.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include "core/Error.h"
#include "core/JointRoles.h"
#include "core/SegmentFrames.h"
#include "core/SkeletonMetrics.h"
#include "ui/scene/SceneBodies.h"

namespace kinema::ui {

using detail::BodyActors;
using detail::Rgb;

namespace detail {
/// Sets `font` for `text`: a font file with Chinese glyphs when it needs them, else Courier or Arial (VTK's).
void setTextFont(vtkTextProperty* font, const std::string& text, bool courier);
}  // namespace detail

/// The selection label's text size, points at pixel scale 1.
inline constexpr double kLabelFontSize = 16.0;

struct Scene::Impl {
    vtkNew<vtkRenderer> renderer;
    vtkSmartPointer<vtkRenderWindow> ownWindow;
    vtkRenderWindow* window = nullptr;

    core::Skeleton skeleton;
    const core::PoseCache* poses = nullptr;
    std::vector<detail::Bone> bones;
    core::JointRoleMap roles;  ///< from the names, completed from the shape (core::searchJointRoles)
    /// The joint Follow and the walk direction track: the pelvis role's joint, else the first root.
    int pelvis = 0;
    detail::FigureSizes sizes;
    core::Bounds motionBounds;
    /// Horizontal unit direction the figure walks in (pelvis's first to last frame), or +Z when it stays put:
    /// the camera presets' anterior when the pelvis frame is not known.
    glm::dvec3 walkDirection{0.0, 0.0, 1.0};
    /// The pelvis's anatomical frame (core::calibrateFromMotion, the frames of the clinical angles): X anterior,
    /// Y superior, Z to the patient's right, fixed to joint `pelvisFrame.joint` (-1: not found).
    core::SegmentFrame pelvisFrame;
    std::array<std::unique_ptr<BodyActors>, 3> bodies;
    BodyModel model = BodyModel::Surfaces;

    vtkNew<vtkActor> grid;
    /// Layer 1 over `renderer`, same camera: the selection ring and its label, never hidden by the figure.
    vtkNew<vtkRenderer> overlay;
    vtkNew<vtkFollower> ring;     ///< the selected joint's ring, facing the camera (SceneSelection.cpp)
    vtkNew<vtkTextActor> label;   ///< the selected joint's name beside the ring
    std::array<vtkNew<vtkActor>, 2> contacts;  ///< the feet in contact: flat discs on the floor
    vtkNew<vtkActor> trail;
    vtkNew<vtkPolyData> trailPoly;
    vtkNew<vtkTextActor> caption;

    std::vector<RangeState> states;
    std::vector<int> trailJoints;
    int trailFrames = 0;
    int frame = 0;
    int selected = -1;
    double pixelScale = 1.0;
    CameraPreset preset = CameraPreset::Side;
    bool follow = false;
    bool shadow = true;
    glm::dvec3 followAnchor{0.0};

    Impl();
    BodyActors& body(BodyModel m);
    void buildGrid();
    /// Line widths and text size for pixelScale.
    void applyPixelScale();
    /// The offscreen window's image, rows from the top.
    QImage grabWindow();
    /// An image of width x height drawn as tiles x tiles parts (renderOffscreen).
    QImage renderTiles(int width, int height, int tiles);
    void updateColours();
    /// The selection ring and label (SceneSelection.cpp): built once, placed at the selected joint each frame.
    void buildSelection();
    void updateSelection();
    /// Before the overlay draws (its StartEvent): the label just right of the ring, vertically centred on the
    /// joint, in this render's display pixels (so also in each tile of a large image).
    static void placeLabel(vtkObject* caller, unsigned long event, void* impl, void* callData);
    /// The name the label shows for `joint`: "Left knee (LeftLeg)" for a clinical joint, else its file name.
    std::string shownName(int joint) const;
    /// Puts `renderer` and the overlay into `window` (two layers).
    void addRenderers(vtkRenderWindow* window);
    void updateFrameGeometry();
    void updateTrail();
    /// The pelvis's segment frame from the motion (SceneCamera.cpp).
    void findBodyFrame();
    /// The patient's horizontal anterior and left (unit, world) at frame `f`: the pelvis frame's, else the
    /// walk direction's.
    void bodyAxes(int f, glm::dvec3& anterior, glm::dvec3& left) const;
    /// Points the camera from `preset` at the patient and frames the figure at the frame shown, or the whole
    /// motion's path (SceneCamera.cpp).
    void placeCamera(bool wholePath = false);
    /// Bounds of the drawn joints of frame `f` (hidden joints left out), file units.
    core::Bounds frameBounds(int f) const;
};

}  // namespace kinema::ui
