#include "ui/app/ViewReactions.h"

#include <QActionGroup>
#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QStatusBar>
#include <QToolBar>

#include <cmath>

#include "ui/document/Document.h"
#include "ui/scene/SceneView.h"
#include "ui/document/ViewState.h"

namespace kinema::ui {
namespace {

/// How long the status bar keeps what Load body part did, milliseconds.
constexpr int kStatusMessageMs = 15000;

}  // namespace

BodyModelReaction::BodyModelReaction(QAction* action, SceneView& view, BodyModel model)
    : Reaction(action), m_view(view), m_model(model) {
    action->setCheckable(true);
    updateOn(&view, &SceneView::optionsChanged);
    updateEnabledState();
}

void BodyModelReaction::updateEnabledState() {
    action()->setEnabled(true);
    action()->setChecked(m_view.bodyModel() == m_model);
}

void BodyModelReaction::onTriggered() { m_view.setBodyModel(m_model); }

LoadBodyPartReaction::LoadBodyPartReaction(QAction* action, SceneView& view, ViewState& viewState)
    : Reaction(action), m_view(view), m_viewState(viewState) {
    updateOn(&viewState, &ViewState::selectionChanged);
    updateEnabledState();
}

void LoadBodyPartReaction::updateEnabledState() { action()->setEnabled(m_viewState.selectedJoint() >= 0); }

void LoadBodyPartReaction::onTriggered() {
    const int joint = m_viewState.selectedJoint();
    if (joint < 0) return;
    const QString path = QFileDialog::getOpenFileName(&m_view, tr("Load body part"), QDir::homePath(),
                                                      tr("Meshes (*.obj *.stl *.3ds);;All files (*)"));
    if (path.isEmpty()) return;
    attach(path);
}

QString LoadBodyPartReaction::attach(const QString& path) {
    const int joint = m_viewState.selectedJoint();
    if (joint < 0) return {};
    QString message;
    try {
        const Scene::MeshPartFit fit = m_view.scene().loadMeshPart(joint, path.toStdString());
        m_view.setBodyModel(BodyModel::Mesh);
        const QString file = QFileInfo(path).fileName();
        const QString where = QString::fromStdString(m_view.scene().jointLabel(joint));
        if (fit.scale == 1.0) {
            message = tr("Attached %1 to %2.").arg(file, where);
        } else {
            const QLocale locale;
            const QString ratio = fit.sizeRatio >= 1.0 ? locale.toString(static_cast<qlonglong>(std::llround(fit.sizeRatio)))
                                                       : locale.toString(fit.sizeRatio, 'g', 2);
            message = tr("Attached %1 to %2, scaled ×%3: it was %4 times the size of the segment (other units?).")
                          .arg(file, where, locale.toString(fit.scale, 'g', 6), ratio);
        }
    } catch (const std::exception& e) {
        QMessageBox::critical(&m_view, tr("Load body part"), QString::fromStdString(e.what()));
        return {};
    }
    if (auto* window = qobject_cast<QMainWindow*>(m_view.window())) window->statusBar()->showMessage(message, kStatusMessageMs);
    return message;
}

CameraPresetReaction::CameraPresetReaction(QAction* action, SceneView& view, Document& document, CameraPreset preset)
    : Reaction(action), m_view(view), m_document(document), m_preset(preset) {
    updateOn(&document, &Document::contentReset);
    updateEnabledState();
}

void CameraPresetReaction::updateEnabledState() { action()->setEnabled(m_document.hasContent()); }

void CameraPresetReaction::onTriggered() { m_view.setCameraPreset(m_preset); }

ResetCameraReaction::ResetCameraReaction(QAction* action, SceneView& view, Document& document)
    : Reaction(action), m_view(view), m_document(document) {
    updateOn(&document, &Document::contentReset);
    updateEnabledState();
}

void ResetCameraReaction::updateEnabledState() { action()->setEnabled(m_document.hasContent()); }

void ResetCameraReaction::onTriggered() { m_view.resetCamera(); }

SceneOptionReaction::SceneOptionReaction(QAction* action, SceneView& view, Document& document, Option option)
    : Reaction(action), m_view(view), m_document(document), m_option(option) {
    action->setCheckable(true);
    updateOn(&document, &Document::contentReset);
    updateOn(&view, &SceneView::optionsChanged);
    updateEnabledState();
}

void SceneOptionReaction::updateEnabledState() {
    switch (m_option) {
    case Option::FollowRoot:
        action()->setEnabled(m_document.hasContent());
        action()->setChecked(m_view.followRoot());
        break;
    case Option::Shadow:
        action()->setEnabled(true);
        action()->setChecked(m_view.shadowVisible());
        break;
    case Option::Trails:
        action()->setEnabled(m_document.hasContent());
        action()->setChecked(m_view.trailsVisible());
        break;
    }
}

void SceneOptionReaction::onTriggered() {
    const bool on = action()->isChecked();
    switch (m_option) {
    case Option::FollowRoot: m_view.setFollowRoot(on); break;
    case Option::Shadow: m_view.setShadowVisible(on); break;
    case Option::Trails: m_view.setTrailsVisible(on); break;
    }
}

PlayPauseReaction::PlayPauseReaction(QAction* action, ViewState& viewState) : Reaction(action), m_viewState(viewState) {
    updateOn(&viewState.document(), &Document::contentReset);
    updateEnabledState();
}

void PlayPauseReaction::updateEnabledState() { action()->setEnabled(m_viewState.frameCount() >= 2); }

void PlayPauseReaction::onTriggered() { m_viewState.togglePlaying(); }

StepReaction::StepReaction(QAction* action, ViewState& viewState, int delta)
    : Reaction(action), m_viewState(viewState), m_delta(delta) {
    updateOn(&viewState.document(), &Document::contentReset);
    updateOn(&viewState, &ViewState::frameChanged);
    updateEnabledState();
}

void StepReaction::updateEnabledState() {
    const int target = m_viewState.frame() + m_delta;
    action()->setEnabled(target >= 0 && target < m_viewState.frameCount());
}

void StepReaction::onTriggered() { m_viewState.stepFrames(m_delta); }

namespace {
/// True when the focused widget or one of its parents has an enabled action of its own on `key` (the chart's
/// Home: Frame all): that one applies there, and two enabled actions on one key would both be ambiguous.
bool focusClaims(const QKeySequence& key, const QAction* mine) {
    if (key.isEmpty()) return false;
    for (QWidget* w = QApplication::focusWidget(); w; w = w->parentWidget())
        for (const QAction* a : w->actions())
            if (a != mine && a->isEnabled() && a->shortcut() == key && a->shortcutContext() != Qt::WindowShortcut &&
                a->shortcutContext() != Qt::ApplicationShortcut)
                return true;
    return false;
}
}  // namespace

JumpReaction::JumpReaction(QAction* action, ViewState& viewState, Jump jump)
    : Reaction(action), m_viewState(viewState), m_jump(jump) {
    updateOn(&viewState.document(), &Document::contentReset);
    updateOn(&viewState, &ViewState::frameChanged);
    if (auto* app = qobject_cast<QApplication*>(QCoreApplication::instance()))
        updateOn(app, &QApplication::focusChanged);
    updateEnabledState();
}

void JumpReaction::updateEnabledState() {
    const int frame = m_viewState.frame(), last = m_viewState.frameCount() - 1;
    const bool backwards = m_jump == Jump::Start || m_jump == Jump::SecondBack;
    action()->setEnabled(last > 0 && (backwards ? frame > 0 : frame < last) && !focusClaims(action()->shortcut(), action()));
}

void JumpReaction::onTriggered() {
    switch (m_jump) {
    case Jump::Start: m_viewState.goToStart(); break;
    case Jump::End: m_viewState.goToEnd(); break;
    case Jump::SecondBack: m_viewState.stepSeconds(-1.0); break;
    case Jump::SecondForward: m_viewState.stepSeconds(1.0); break;
    }
}

void populateViewMenu(QMenu& menu, QToolBar& tools, SceneView& view, ViewState& viewState) {
    Document& doc = viewState.document();
    auto* models = new QActionGroup(&menu);
    const struct { BodyModel model; QString text, icon; } modelItems[] = {
        {BodyModel::Lines, QObject::tr("&Lines (stick figure)"), QStringLiteral("lines")},
        {BodyModel::Surfaces, QObject::tr("&Surfaces (capsules)"), QStringLiteral("surfaces")},
        {BodyModel::Mesh, QObject::tr("&Mesh body"), QStringLiteral("mesh")}};
    int key = 1;
    for (const auto& item : modelItems) {
        QAction* a = addReaction<BodyModelReaction>(&menu, item.text, view, item.model);
        a->setIcon(QIcon(QStringLiteral(":/kinema/icons/%1.svg").arg(item.icon)));
        a->setShortcut(QKeySequence(QStringLiteral("Ctrl+%1").arg(key++)));
        models->addAction(a);
        tools.addAction(a);
    }
    addReaction<LoadBodyPartReaction>(&menu, QObject::tr("Load body &part for the selected joint…"), view, viewState)
        ->setObjectName(QStringLiteral("loadBodyPart"));
    menu.addSeparator();
    tools.addSeparator();
    const struct { CameraPreset preset; QString text, icon; } cams[] = {
        {CameraPreset::Front, QObject::tr("&Front view"), QStringLiteral("front")},
        {CameraPreset::Side, QObject::tr("Si&de view"), QStringLiteral("side")},
        {CameraPreset::Top, QObject::tr("&Top view"), QStringLiteral("top")}};
    for (const auto& c : cams) {
        QAction* a = addReaction<CameraPresetReaction>(&menu, c.text, view, doc, c.preset);
        a->setIcon(QIcon(QStringLiteral(":/kinema/icons/%1.svg").arg(c.icon)));
        tools.addAction(a);
    }
    using Option = SceneOptionReaction::Option;
    QAction* follow = addReaction<SceneOptionReaction>(&menu, QObject::tr("F&ollow the pelvis"), view, doc, Option::FollowRoot);
    follow->setObjectName(QStringLiteral("followRoot"));
    follow->setIcon(QIcon(QStringLiteral(":/kinema/icons/follow.svg")));
    tools.addAction(follow);
    addReaction<ResetCameraReaction>(&menu, QObject::tr("&Reset camera"), view, doc)->setShortcut(QKeySequence(Qt::Key_R));
    // View ▸ Frame the whole path: Follow off, the whole motion's path in view; while a motion is open.
    auto* path = new QAction(QObject::tr("Frame the whole &path"), &menu);
    menu.addAction(path);
    (new FunctionReaction(path, [&view] { view.framePath(); }, [&doc] { return doc.hasContent(); }))
        ->updateWhen(&doc, &Document::contentReset);
    path->setObjectName(QStringLiteral("framePath"));
    path->setToolTip(QObject::tr("Turn Follow off and frame the whole path of the motion"));
    menu.addSeparator();
    addReaction<SceneOptionReaction>(&menu, QObject::tr("Floor &shadow"), view, doc, Option::Shadow);
    addReaction<SceneOptionReaction>(&menu, QObject::tr("&Trail of the selected joint"), view, doc, Option::Trails)
        ->setObjectName(QStringLiteral("trails"));
}

void populatePlaybackMenu(QMenu& menu, ViewState& viewState) {
    QAction* play = addReaction<PlayPauseReaction>(&menu, QObject::tr("&Play / pause"), viewState);
    play->setObjectName(QStringLiteral("playbackPlayPause"));
    play->setShortcut(QKeySequence(Qt::Key_Space));
    QAction* forward = addReaction<StepReaction>(&menu, QObject::tr("Step &forward"), viewState, 1);
    forward->setObjectName(QStringLiteral("playbackStepForward"));
    forward->setShortcut(QKeySequence(Qt::Key_Period));
    QAction* back = addReaction<StepReaction>(&menu, QObject::tr("Step &back"), viewState, -1);
    back->setObjectName(QStringLiteral("playbackStepBack"));
    back->setShortcut(QKeySequence(Qt::Key_Comma));
    menu.addSeparator();
    using Jump = JumpReaction::Jump;
    const struct { Jump jump; QString text, name; Qt::Key key; } jumps[] = {
        {Jump::SecondBack, QObject::tr("Back one &second"), QStringLiteral("playbackSecondBack"), Qt::Key_PageUp},
        {Jump::SecondForward, QObject::tr("Forward one seco&nd"), QStringLiteral("playbackSecondForward"), Qt::Key_PageDown},
        {Jump::Start, QObject::tr("Go to s&tart"), QStringLiteral("playbackGoToStart"), Qt::Key_Home},
        {Jump::End, QObject::tr("Go to &end"), QStringLiteral("playbackGoToEnd"), Qt::Key_End}};
    for (const auto& j : jumps) {
        QAction* a = addReaction<JumpReaction>(&menu, j.text, viewState, j.jump);
        a->setObjectName(j.name);
        a->setShortcut(QKeySequence(j.key));
    }
}

}  // namespace kinema::ui
