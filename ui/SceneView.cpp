#include "ui/SceneView.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindowInteractor.h>

#include "ui/SceneAccess.h"

namespace kinema::ui {
namespace {

QWidget* makeLegend(QWidget* parent) {
    auto* legend = new QWidget(parent);
    legend->setObjectName(QStringLiteral("deviationLegend"));
    auto* row = new QHBoxLayout(legend);
    row->setContentsMargins(6, 2, 6, 2);
    row->addWidget(new QLabel(QObject::tr("Joints:"), legend));
    for (JointState s : {JointState::Within, JointState::Near, JointState::Beyond, JointState::NotAnalysed}) {
        auto* swatch = new QLabel(legend);
        swatch->setFixedSize(14, 14);
        swatch->setStyleSheet(QStringLiteral("background:%1;border:1px solid #444;").arg(jointStateColor(s).name()));
        row->addWidget(swatch);
        const QString mark = jointStateMark(s);
        row->addWidget(new QLabel(mark.isEmpty() ? jointStateName(s) : QStringLiteral("%1 (%2)").arg(jointStateName(s), mark), legend));
        row->addSpacing(10);
    }
    row->addStretch(1);
    return legend;
}

}  // namespace

SceneView::SceneView(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    m_vtk = new QVTKOpenGLNativeWidget(this);
    m_vtk->setObjectName(QStringLiteral("vtkView"));
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    window->SetMultiSamples(0);
    m_vtk->setRenderWindow(window);
    detail::SceneAccess::attach(m_scene, window);
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    m_vtk->interactor()->SetInteractorStyle(style);
    m_vtk->installEventFilter(this);
    layout->addWidget(m_vtk, 1);
    layout->addWidget(makeLegend(this));
}

SceneView::~SceneView() { detail::SceneAccess::attach(m_scene, nullptr); }

void SceneView::render() { m_vtk->renderWindow()->Render(); }

int SceneView::jointAt(const QPoint& pos) const {
    const double ratio = m_vtk->devicePixelRatioF();
    return const_cast<Scene&>(m_scene).pickJoint(static_cast<int>(pos.x() * ratio), static_cast<int>(pos.y() * ratio));
}

bool SceneView::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_vtk) {
        if (event->type() == QEvent::MouseButtonPress) {
            auto* e = static_cast<QMouseEvent*>(event);
            if (e->button() == Qt::LeftButton) {
                m_pressed = true;
                m_pressPos = e->pos();
            }
        } else if (event->type() == QEvent::MouseButtonRelease) {
            auto* e = static_cast<QMouseEvent*>(event);
            if (e->button() == Qt::LeftButton && m_pressed) {
                m_pressed = false;
                if ((e->pos() - m_pressPos).manhattanLength() <= 3) emit jointPicked(jointAt(e->pos()));
            }
        }
    }
    return QWidget::eventFilter(watched, event);
}

}  // namespace kinema::ui
