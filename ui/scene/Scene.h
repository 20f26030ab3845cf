#pragma once
// The 3D scene of a skeleton: body models (lines, surfaces, mesh), floor grid and shadow, selection,
// trails, caption and camera. No VTK type appears here; SceneView shows a Scene in a widget, and
// benchmarks and image tests render it offscreen.

#include <memory>
#include <string>
#include <vector>

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QSize>

#include "core/ForwardKinematics.h"
#include "core/Skeleton.h"
#include "ui/document/RangeStateStyle.h"

namespace kinema::ui {

/// The three body models of the source paper.
enum class BodyModel { Lines, Surfaces, Mesh };
/// Camera directions named after the patient, whatever world direction the capture faces: Front looks at
/// the patient's front (anterior), Side at the patient's left side, Top down with the anterior up on screen.
/// The patient's axes are the pelvis's anatomical frame (the clinical angles' frame) at the frame shown when
/// the preset is chosen; Y is up.
enum class CameraPreset { Front, Side, Top };

namespace detail {
struct SceneAccess;
}

class Scene {
public:
    Scene();
    ~Scene();
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    /// Builds the actors for `skeleton`; `poses` (owned by the caller, must outlive its use here)
    /// gives world positions per frame, in file units. Frames the camera on the motion; a motion whose
    /// root travels more than 1.5 heights turns "follow the root" on.
    void setSkeleton(const core::Skeleton& skeleton, const core::PoseCache& poses);
    /// Removes every actor (no document).
    void clear();
    /// Shows frame `frame` (clamped); cheap: updates geometry in place.
    void showFrame(int frame);
    int currentFrame() const;

    void setBodyModel(BodyModel model);
    BodyModel bodyModel() const;

    /// Points the camera from `preset` and frames the figure at the frame shown: its joints fill most of the
    /// view's height (or width).
    void setCameraPreset(CameraPreset preset);
    CameraPreset cameraPreset() const;
    /// Keeps the camera on the pelvis as it moves (translation only; the pelvis role's joint, not a root
    /// that carries no motion).
    void setFollowRoot(bool follow);
    bool followRoot() const;
    /// Frames the figure again from the current preset.
    void resetCamera();
    /// Turns follow off and frames the whole motion's path (every joint over every frame) from the current
    /// preset.
    void framePath();

    /// Selected joint index, -1 for none (highlighted, shown in the caption).
    void setSelectedJoint(int joint);
    int selectedJoint() const;
    /// Deviation state of every joint at the current frame (index = joint index); colours joints
    /// and the bones that end in them. Missing entries count as NotAnalysed.
    void setJointStates(const std::vector<RangeState>& states);
    /// Joints whose paths are drawn over the last `seconds` (frame time from `frameTimeSeconds`).
    void setTrailJoints(const std::vector<int>& joints, double seconds, double frameTimeSeconds);
    /// Text in the upper-left corner (the selected joint's angles); empty hides it.
    void setCaption(const std::string& text);
    /// Marks on the floor under the feet in contact at the current frame (at most two shown): each at
    /// `position`'s floor projection, in `colour`.
    struct ContactMark {
        glm::dvec3 position{0.0};
        QColor colour;
    };
    void setContactMarks(const std::vector<ContactMark>& marks);
    void setShadowVisible(bool visible);
    void setGridVisible(bool visible);
    /// Multiplies what is drawn in pixels (the stick figure's lines and points, the grid, trails, the caption's
    /// text) by `scale` (1: as on screen), so that an image larger than the screen looks as the view does.
    void setPixelScale(double scale);
    double pixelScale() const;

    /// How a user's part was fitted to its segment.
    struct MeshPartFit {
        double scale = 1.0;      ///< the factor applied (1, or a power of ten)
        double sizeRatio = 1.0;  ///< the file's largest extent / the segment's length, before scaling
    };
    /// Attaches a user's mesh (OBJ, STL, 3DS; coordinates in the joint's local frame, file units) to
    /// the segment that starts at `joint`, replacing the generated part there. A part more than about three
    /// times larger or smaller than the segment (sqrt(10)) is scaled by the power of ten nearest to fit it
    /// (a part in millimetres on a skeleton in metres: x0.001). Throws kinema::Error when the file cannot be
    /// read.
    MeshPartFit loadMeshPart(int joint, const std::string& path);
    /// The name shown for `joint` beside its selection ring: "Left knee (LeftLeg)" for a clinical joint,
    /// else its name in the file.
    std::string jointLabel(int joint) const;

    /// The joint drawn nearest to display point (x, y) (pixels, origin top-left) within a few pixels
    /// of its drawn size, or -1.
    int pickJoint(int x, int y) const;

    /// Where joint `joint` of the current frame is drawn: display pixels, origin top-left (for tests
    /// and for checking that the camera frames the figure).
    QPointF projectJoint(int joint) const;
    /// The size of the render area, pixels.
    QSize viewportSize() const;

    /// Whether a scene can be drawn at all in this process: VTK draws through the display's OpenGL (X11), so
    /// not without one (DISPLAY unset: a server without Xvfb).
    static bool canRender();

    /// Renders into the attached window.
    void render();
    /// Waits until the GPU finished the last render (benchmarks).
    void finish();
    /// Renders into an own offscreen window of width x height pixels, multisampling off, and returns
    /// the image (for benchmarks and image tests). The first call switches the scene to offscreen.
    QImage renderOffscreen(int width, int height);

private:
    friend struct detail::SceneAccess;
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace kinema::ui
