#pragma once
// Internal to ui/: lets SceneView attach a Scene's renderer to its widget's render window.

class vtkRenderer;
class vtkRenderWindow;

namespace kinema::ui {
class Scene;
namespace detail {

struct SceneAccess {
    static vtkRenderer* renderer(Scene& scene);
    /// Puts the scene's renderer into `window` (the widget's), replacing any offscreen window.
    static void attach(Scene& scene, vtkRenderWindow* window);
};

}  // namespace detail
}  // namespace kinema::ui
