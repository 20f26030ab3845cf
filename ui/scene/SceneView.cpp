#include "ui/scene/SceneView.h"

#include <algorithm>
#include <cmath>

#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QSettings>
#include <QVBoxLayout>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindowInteractor.h>

#include "ui/document/Document.h"
#include "ui/document/GaitModel.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/scene/SceneAccess.h"
#include "ui/scene/SceneDocument.h"
#include "ui/document/ViewState.h"

namespace kinema::ui {

void useSceneSurfaceFormat() { QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat()); }
namespace {

QWidget* makeLegend(QWidget* parent) {
    auto* legend = new QWidget(parent);
    legend->setObjectName(QStringLiteral("deviationLegend"));
    auto* row = new QHBoxLayout(legend);
    row->setContentsMargins(6, 2, 6, 2);
    row->addWidget(new QLabel(QObject::tr("Joints:"), legend));
    for (RangeState s : {RangeState::Within, RangeState::Borderline, RangeState::Outside, RangeState::NotAnalysed}) {
        auto* swatch = new QLabel(legend);
        swatch->setFixedSize(14, 14);
        swatch->setStyleSheet(QStringLiteral("background:%1;border:1px solid #444;").arg(rangeStateColor(s).name()));
        row->addWidget(swatch);
        const QString mark = rangeStateMark(s);
        row->addWidget(new QLabel(mark.isEmpty() ? rangeStateName(s) : QStringLiteral("%1 (%2)").arg(rangeStateName(s), mark), legend));
        row->addSpacing(10);
    }
    row->addStretch(1);
    return legend;
}

}  // namespace

SceneView::SceneView(Document* document, ViewState* viewState, QWidget* parent)
    : QWidget(parent), m_document(document), m_viewState(viewState) {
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
    // VTK's trackball dollies by 1.1^(0.2 x MotionFactor x MouseWheelMotionFactor) a notch (1.21 by default).
    style->SetMouseWheelMotionFactor(std::log(kWheelNotchZoom) / std::log(1.1) / (0.2 * style->GetMotionFactor()));
    m_vtk->interactor()->SetInteractorStyle(style);
    m_vtk->installEventFilter(this);
    layout->addWidget(m_vtk, 1);
    layout->addWidget(makeLegend(this));
    const int savedModel = QSettings().value(QStringLiteral("bodyModel"), 1).toInt();
    m_scene.setBodyModel(static_cast<BodyModel>(std::clamp(savedModel, 0, 2)));

    connect(document, &Document::contentReset, this, &SceneView::onContentReset);
    connect(document, &Document::analysisChanged, this, &SceneView::showCurrentFrame);
    connect(document, &Document::framesChanged, this, [this](int first, int last) {
        if (m_viewState->frame() >= first && m_viewState->frame() <= last) showEditedFrame();
    });
    m_editRender.setSingleShot(true);
    connect(&m_editRender, &QTimer::timeout, this, &SceneView::render);
    connect(viewState, &ViewState::frameChanged, this, &SceneView::showCurrentFrame);
    connect(viewState, &ViewState::selectionChanged, this, &SceneView::onSelectionChanged);
}

SceneView::~SceneView() { detail::SceneAccess::attach(m_scene, nullptr); }

void SceneView::render() { m_vtk->renderWindow()->Render(); }

bool SceneView::showsDocument() const { return m_document->hasContent() && m_document->sharedPoses() == m_poses; }

void SceneView::onContentReset() {
    // Keeps the new poses alive as long as the scene draws them (the old ones go with the old content).
    m_poses = m_document->sharedPoses();
    if (!m_document->hasContent()) {
        m_scene.clear();
        m_caption.clear();
        render();
        return;
    }
    m_scene.setSkeleton(m_document->skeleton(), m_document->poses());
    m_scene.setSelectedJoint(m_viewState->selectedJoint());
    updateTrails();
    showCurrentFrame();
    emit optionsChanged();  // a walking capture turned follow on
}

void SceneView::onSelectionChanged() {
    if (!showsDocument()) return;  // onContentReset shows the selection
    m_scene.setSelectedJoint(m_viewState->selectedJoint());
    updateTrails();
    updateCaption();
    render();
}

void SceneView::showCurrentFrame() {
    if (!showsDocument()) return;
    m_editRender.stop();
    showDocumentFrame(m_scene, *m_document, m_gait, m_viewState->frame());
    updateCaption();
    render();
}

void SceneView::showEditedFrame() {
    if (!showsDocument()) return;
    showDocumentFrame(m_scene, *m_document, m_gait, m_viewState->frame());
    updateCaption();
    // AnalysisUpdater brings the edit's analysis (analysisChanged: showCurrentFrame renders); live suit
    // frames and a document without an analysis bring none.
    if (m_document->analysis() && !m_document->isLive())
        m_editRender.start(kEditRenderWaitMs);
    else
        render();
}

void SceneView::setGaitModel(GaitModel* model) {
    m_gait = model;
    connect(model, &GaitModel::eventsChanged, this, [this] {
        if (!showsDocument()) return;
        updateContactMarks();
        render();
    });
}

void SceneView::updateContactMarks() { m_scene.setContactMarks(contactMarksAt(*m_document, m_gait, m_viewState->frame())); }

void SceneView::updateCaption() {
    const int joint = m_viewState->selectedJoint();
    const auto analysis = m_document->analysis();
    if (joint < 0)
        m_caption.clear();
    else
        m_caption = analysis ? analysis->caption(m_document->skeleton(), joint, m_viewState->frame())
                             : m_document->skeleton().joint(joint).name;
    m_scene.setCaption(m_caption);
}

void SceneView::updateTrails() {
    std::vector<int> joints;
    if (m_trails && m_viewState->selectedJoint() >= 0) joints.push_back(m_viewState->selectedJoint());
    m_scene.setTrailJoints(joints, 1.5, m_document->frameTimeSeconds());
}

void SceneView::setBodyModel(BodyModel model) {
    m_scene.setBodyModel(model);
    QSettings().setValue(QStringLiteral("bodyModel"), static_cast<int>(model));
    render();
    emit optionsChanged();
}

void SceneView::setCameraPreset(CameraPreset preset) {
    m_scene.setCameraPreset(preset);
    render();
}

void SceneView::resetCamera() {
    m_scene.resetCamera();
    render();
}

void SceneView::framePath() {
    const bool wasFollowing = followRoot();
    m_scene.framePath();
    render();
    if (wasFollowing) emit optionsChanged();
}

void SceneView::setFollowRoot(bool follow) {
    if (follow == followRoot()) return;
    m_scene.setFollowRoot(follow);
    render();
    emit optionsChanged();
}

void SceneView::setShadowVisible(bool visible) {
    m_shadow = visible;
    m_scene.setShadowVisible(visible);
    render();
    emit optionsChanged();
}

void SceneView::setTrailsVisible(bool visible) {
    m_trails = visible;
    if (showsDocument()) updateTrails();
    render();
    emit optionsChanged();
}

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
                if ((e->pos() - m_pressPos).manhattanLength() <= 3) {
                    const int joint = jointAt(e->pos());
                    m_viewState->selectJoint(joint);
                    emit jointPicked(joint);
                }
            }
        }
    }
    return QWidget::eventFilter(watched, event);
}

}  // namespace kinema::ui
