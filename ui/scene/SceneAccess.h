#pragma once
// Internal to ui/: lets SceneView attach a Scene's renderer to its widget's render window, and the scene's
// own tests look inside it.

#include <utility>
#include <vector>

class vtkActor;
class vtkPolyData;
class vtkRenderer;
class vtkTextActor;
class vtkRenderWindow;

namespace kinema::ui {
class Scene;
namespace detail {

struct SceneAccess {
    static vtkRenderer* renderer(Scene& scene);
    /// Puts the scene's renderer into `window` (the widget's), replacing any offscreen window.
    static void attach(Scene& scene, vtkRenderWindow* window);
    /// The bones drawn, as (parent, child) joint indices (tests).
    static std::vector<std::pair<int, int>> drawnBones(const Scene& scene);
    /// The selected joint's ring (a camera-facing follower in the overlay layer) and its name label.
    static vtkActor* selectionRing(Scene& scene);
    static vtkTextActor* selectionLabel(Scene& scene);
    /// The shown body model's head and torso shapes (SceneTrunk.h); null when it has none.
    static vtkPolyData* headShape(Scene& scene);
    static vtkPolyData* torsoShape(Scene& scene);
};

}  // namespace detail
}  // namespace kinema::ui
