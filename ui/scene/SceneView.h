#pragma once
// The 3D view widget, a view of the document and the view state: a Scene shown in a VTK OpenGL widget
// (orbit, zoom, pan with the mouse; click a joint to select it), with the colour legend of the deviation
// states below. It draws the view state's frame with the joints coloured by their deviation state there,
// highlights the selected joint, writes its angles in the caption and draws its trail; a click selects
// in the view state. Its own options (body model, camera, follow, shadow, trails) are not view state.

#include <memory>
#include <string>

#include <QPoint>
#include <QTimer>
#include <QWidget>

#include "core/ForwardKinematics.h"
#include "ui/scene/Scene.h"

class QVTKOpenGLNativeWidget;

namespace kinema::ui {

class Document;
class GaitModel;
class ViewState;

/// One notch of the mouse wheel moves the camera this many times nearer (forward) or farther (back): a tenth
/// of the distance, gentle enough to go from the whole body to the legs in several notches.
inline constexpr double kWheelNotchZoom = 1.1;

/// Sets the OpenGL surface format the 3D view needs as the default; call before the QApplication is made.
void useSceneSurfaceFormat();

class SceneView : public QWidget {
    Q_OBJECT
public:
    /// Observes `document` and `viewState` (not owned; they must outlive this). The body model is the
    /// one last chosen (QSettings "bodyModel").
    SceneView(Document* document, ViewState* viewState, QWidget* parent = nullptr);
    ~SceneView() override;

    Scene& scene() { return m_scene; }
    /// Renders now (call after changing the scene).
    void render();
    /// The joint under widget point `pos` (logical pixels), or -1.
    int jointAt(const QPoint& pos) const;
    /// The caption shown (the selected joint's angles at the frame shown; empty for none).
    const std::string& caption() const { return m_caption; }

    /// Shows `model` and remembers it (QSettings "bodyModel"); emits optionsChanged.
    void setBodyModel(BodyModel model);
    BodyModel bodyModel() const { return m_scene.bodyModel(); }
    void setCameraPreset(CameraPreset preset);
    /// Frames the figure again from the current camera preset.
    void resetCamera();
    /// Turns follow off (emits optionsChanged when it was on) and frames the whole path of the motion.
    void framePath();
    /// Keeps the camera on the root as it moves (a new walking capture turns it on); emits optionsChanged.
    void setFollowRoot(bool follow);
    bool followRoot() const { return m_scene.followRoot(); }
    void setShadowVisible(bool visible);
    bool shadowVisible() const { return m_shadow; }
    /// Draws the path of the selected joint over the last 1.5 s (on) or none; emits optionsChanged.
    void setTrailsVisible(bool visible);
    bool trailsVisible() const { return m_trails; }
    /// Marks the feet in contact with the floor from `model`'s gait events (not owned; may be null).
    void setGaitModel(GaitModel* model);

signals:
    /// The user clicked (without dragging) on joint `joint`; -1 for a click on nothing. The view state
    /// has selected it already.
    void jointPicked(int joint);
    /// A view option changed (body model, follow, shadow, trails), also when a new motion turned follow on.
    void optionsChanged();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void onContentReset();
    void onSelectionChanged();
    /// Draws the view state's frame: pose, joint colours, caption; renders.
    void showCurrentFrame();
    /// An edit changed the frame shown: the pose now, the render with the analysis of the edit that
    /// follows within milliseconds (its joint colours and caption), or after kEditRenderWaitMs without one.
    /// One render and one window update per step of a drag instead of two (docs/performance.md).
    void showEditedFrame();
    static constexpr int kEditRenderWaitMs = 40;
    void updateCaption();
    void updateTrails();
    /// True once the scene shows the document's content (during a content reset the view state may
    /// speak before this view has the new skeleton).
    bool showsDocument() const;

    void updateContactMarks();

    Document* m_document;
    ViewState* m_viewState;
    GaitModel* m_gait = nullptr;
    Scene m_scene;
    std::shared_ptr<const core::PoseCache> m_poses;  ///< the poses the scene draws (kept alive with it)
    std::string m_caption;
    QTimer m_editRender;  ///< showEditedFrame's render, when no analysis comes
    QVTKOpenGLNativeWidget* m_vtk = nullptr;
    QPoint m_pressPos;
    bool m_pressed = false;
    bool m_shadow = true;
    bool m_trails = false;
};

}  // namespace kinema::ui
