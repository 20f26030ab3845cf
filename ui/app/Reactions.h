#pragma once
// The File and Edit menus' actions as reactions (ui/app/Reaction.h, ParaView's pqReaction): each asks
// the user (file dialogs, questions), calls the window's API, reports errors in dialogs and knows when it
// is enabled. None throws. The View and Playback menus: ui/app/ViewReactions.h; Analysis:
// ui/app/AnalysisReactions.h; Help: ui/app/HelpReactions.h.

#include <QString>

#include "ui/app/Reaction.h"

class QMenu;
class QToolBar;
class QUndoStack;

namespace kinema::ui {

class DeviationPanel;
class Document;
class MainWindow;
class RecentFiles;

/// File ▸ Open: asks for a BVH file and opens it (after asking about unsaved edits). Always enabled.
class OpenFileReaction : public Reaction {
    Q_OBJECT
public:
    OpenFileReaction(QAction* action, MainWindow& window);

protected:
    void onTriggered() override;

private:
    MainWindow& m_window;
};

/// File ▸ Demo gaits ▸ one of the built-in demos (normal walking, crouch, stiff knee, ...), after asking
/// about unsaved edits. Always enabled.
class OpenDemoReaction : public Reaction {
    Q_OBJECT
public:
    OpenDemoReaction(QAction* action, MainWindow& window, QString name);

protected:
    void onTriggered() override;

private:
    MainWindow& m_window;
    QString m_name;
};

/// File ▸ Save edited motion as: enabled while there are edits not yet saved.
class SaveEditedMotionReaction : public Reaction {
    Q_OBJECT
public:
    SaveEditedMotionReaction(QAction* action, MainWindow& window);
    void updateEnabledState() override;

protected:
    void onTriggered() override;

private:
    MainWindow& m_window;
};

/// File ▸ Export baked motion as BVH: the effective motion (a gait's curve set baked, with every edit) written
/// to a BVH file (atomic), named for the curve set (".../normal-baked.bvh"), the paper's .cset → .bvh.
/// Enabled while the motion is made from a curve set or has edits.
class ExportBakedMotionReaction : public Reaction {
    Q_OBJECT
public:
    ExportBakedMotionReaction(QAction* action, MainWindow& window);
    void updateEnabledState() override;

protected:
    void onTriggered() override;

private:
    MainWindow& m_window;
};

/// File ▸ Save gait curve set as: writes the gait's curve set as edited (a demo, a .cset file) to a .cset
/// file (atomic), to open again or bake with `kinema bake`. Enabled while the motion is made from a set.
class SaveGaitSetReaction : public Reaction {
    Q_OBJECT
public:
    SaveGaitSetReaction(QAction* action, MainWindow& window);
    void updateEnabledState() override;

protected:
    void onTriggered() override;

private:
    MainWindow& m_window;
};

/// Edit ▸ Undo (or Redo): enabled when the stack can; the text names the step ("Undo Edit LeftLeg ...").
class UndoRedoReaction : public Reaction {
    Q_OBJECT
public:
    enum class Kind { Undo, Redo };
    UndoRedoReaction(QAction* action, QUndoStack& stack, Kind kind);
    void updateEnabledState() override;

protected:
    void onTriggered() override;

private:
    QUndoStack& m_stack;
    Kind m_kind;
};

/// Edit ▸ Copy deviation table: enabled while the document has an analysis (the table has rows).
class CopyDeviationTableReaction : public Reaction {
    Q_OBJECT
public:
    CopyDeviationTableReaction(QAction* action, DeviationPanel& panel, Document& document);
    void updateEnabledState() override;

protected:
    void onTriggered() override;

private:
    DeviationPanel& m_panel;
    Document& m_document;
};

/// File ▸ Quit: closes the window (which asks about unsaved edits). Always enabled.
class QuitReaction : public Reaction {
    Q_OBJECT
public:
    QuitReaction(QAction* action, QWidget& window);

protected:
    void onTriggered() override;

private:
    QWidget& m_window;
};

/// Fills the File menu (Open, Open recent, Open demo gait, Save edited motion as, Quit) and puts Open and
/// Save on `tools`; returns the recent-files list (File ▸ Open recent), which the window adds to.
RecentFiles* populateFileMenu(QMenu& menu, QToolBar& tools, MainWindow& window);
/// Fills the Edit menu (Undo, Redo, Copy deviation table) and puts Undo and Redo on `tools`.
void populateEditMenu(QMenu& menu, QToolBar& tools, MainWindow& window);

/// Asks for a new file (never the captured file silently) and writes the edited motion there. True when saved.
bool saveEditedMotionAs(MainWindow& window);
/// Writes the effective motion (baked, with every edit) to `path` (atomic), what File ▸ Export baked motion
/// as BVH does after its dialog. True when written (a failure is shown in a message box).
bool exportBakedMotion(MainWindow& window, const QString& path);
/// The file name Export baked motion as BVH suggests: the curve set's file (or the demo's name) with
/// "-baked.bvh", beside the set or in the home folder.
QString suggestedBakedPath(const QString& gaitSetPath, const QString& displayName);
/// Before closing or replacing an edited document: Save / Discard / Cancel. True when it may go on.
bool confirmDiscardEdits(MainWindow& window);
/// A suggested name for the edited motion: "<captured>-edited.bvh" beside it (or in the home folder).
QString suggestedEditedPath(const QString& capturedPath, const QString& displayName);

}  // namespace kinema::ui
