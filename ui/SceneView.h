#pragma once
// The 3D view widget: a Scene shown in a VTK OpenGL widget (orbit, zoom, pan with the mouse; click a
// joint to pick it), with the colour legend of the deviation states below.

#include <QPoint>
#include <QWidget>

#include "ui/Scene.h"

class QVTKOpenGLNativeWidget;

namespace kinema::ui {

class SceneView : public QWidget {
    Q_OBJECT
public:
    explicit SceneView(QWidget* parent = nullptr);
    ~SceneView() override;

    Scene& scene() { return m_scene; }
    /// Renders now (call after changing the scene).
    void render();
    /// The joint under widget point `pos` (logical pixels), or -1.
    int jointAt(const QPoint& pos) const;

signals:
    /// The user clicked (without dragging) on joint `joint`; -1 for a click on nothing.
    void jointPicked(int joint);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    Scene m_scene;
    QVTKOpenGLNativeWidget* m_vtk = nullptr;
    QPoint m_pressPos;
    bool m_pressed = false;
};

}  // namespace kinema::ui
