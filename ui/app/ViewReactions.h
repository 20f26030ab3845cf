#pragma once
// The View and Playback menus' actions as reactions (ui/app/Reaction.h): body model, body part, cameras and
// the scene's options act on the SceneView; play and step act on the view state. Each knows when it is
// enabled (and, when checkable, when it is checked). None throws.

#include "ui/app/Reaction.h"
#include "ui/scene/Scene.h"

class QMenu;
class QToolBar;

namespace kinema::ui {

class Document;
class SceneView;
class ViewState;

/// View ▸ Lines / Surfaces / Mesh body (Ctrl+1/2/3): checkable, checked while the view shows that model.
class BodyModelReaction : public Reaction {
    Q_OBJECT
public:
    BodyModelReaction(QAction* action, SceneView& view, BodyModel model);
    void updateEnabledState() override;

protected:
    void onTriggered() override;

private:
    SceneView& m_view;
    BodyModel m_model;
};

/// View ▸ Load body part for the selected joint: asks for an OBJ/STL/3DS file and attaches it to the
/// segment that starts at the selected joint (then shows the mesh body), and says so in the window's status
/// bar: "Attached thigh.obj to Left hip (LeftUpLeg)", with the scale when the part's size was far from the
/// segment's. Enabled while a joint is selected.
class LoadBodyPartReaction : public Reaction {
    Q_OBJECT
public:
    LoadBodyPartReaction(QAction* action, SceneView& view, ViewState& viewState);
    void updateEnabledState() override;
    /// Attaches the part in `path` to the selected joint and returns the sentence shown in the status bar;
    /// an error is shown in a message box (and an empty string returned).
    QString attach(const QString& path);

protected:
    void onTriggered() override;

private:
    SceneView& m_view;
    ViewState& m_viewState;
};

/// View ▸ Front / Side / Top view: enabled while a motion is open.
class CameraPresetReaction : public Reaction {
    Q_OBJECT
public:
    CameraPresetReaction(QAction* action, SceneView& view, Document& document, CameraPreset preset);
    void updateEnabledState() override;

protected:
    void onTriggered() override;

private:
    SceneView& m_view;
    Document& m_document;
    CameraPreset m_preset;
};

/// View ▸ Reset camera (R): enabled while a motion is open.
class ResetCameraReaction : public Reaction {
    Q_OBJECT
public:
    ResetCameraReaction(QAction* action, SceneView& view, Document& document);
    void updateEnabledState() override;

protected:
    void onTriggered() override;

private:
    SceneView& m_view;
    Document& m_document;
};

/// A checkable option of the 3D view: Follow the pelvis and Trail of the selected joint (enabled while a
/// motion is open), Floor shadow (always). Checked as the view says (a walking capture turns follow on).
class SceneOptionReaction : public Reaction {
    Q_OBJECT
public:
    enum class Option { FollowRoot, Shadow, Trails };
    SceneOptionReaction(QAction* action, SceneView& view, Document& document, Option option);
    void updateEnabledState() override;

protected:
    void onTriggered() override;

private:
    SceneView& m_view;
    Document& m_document;
    Option m_option;
};

/// Playback ▸ Play / pause (Space): enabled when the motion has two frames or more.
class PlayPauseReaction : public Reaction {
    Q_OBJECT
public:
    PlayPauseReaction(QAction* action, ViewState& viewState);
    void updateEnabledState() override;

protected:
    void onTriggered() override;

private:
    ViewState& m_viewState;
};

/// Playback ▸ Step forward (.) / back (,): stops playback and moves `delta` frames; enabled when that
/// frame exists.
class StepReaction : public Reaction {
    Q_OBJECT
public:
    StepReaction(QAction* action, ViewState& viewState, int delta);
    void updateEnabledState() override;

protected:
    void onTriggered() override;

private:
    ViewState& m_viewState;
    int m_delta;
};

/// Playback ▸ Go to start (Home) / end (End), Back / Forward one second (PageUp / PageDown): moves the
/// view state's frame (playback goes on from there); enabled when that moves the frame.
class JumpReaction : public Reaction {
    Q_OBJECT
public:
    enum class Jump { Start, End, SecondBack, SecondForward };
    JumpReaction(QAction* action, ViewState& viewState, Jump jump);
    void updateEnabledState() override;

protected:
    void onTriggered() override;

private:
    ViewState& m_viewState;
    Jump m_jump;
};

/// Fills the View menu (body models, body part, cameras, follow, reset, frame path, shadow, trail) and puts the body
/// models, the cameras and follow on `tools`. The window adds the panels' toggles.
void populateViewMenu(QMenu& menu, QToolBar& tools, SceneView& view, ViewState& viewState);
/// Fills the Playback menu (play / pause, step forward, step back).
void populatePlaybackMenu(QMenu& menu, ViewState& viewState);

}  // namespace kinema::ui
