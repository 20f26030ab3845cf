#pragma once
// File ▸ Export image… and File ▸ Export frames / animation… (ui/app/Reaction.h): images of the views through
// ui/report/ImageExport.h. Each asks in a small dialog (what, size, file; the last folder and size are
// remembered in QSettings "export/..."), draws on the UI thread (VTK renders there) with a progress dialog
// whose Cancel stops a long export (events are processed between frames: the window never freezes), shows
// errors in a message box naming the file, and opens the result in the desktop's viewer when asked.

#include <QString>

#include "ui/app/Reaction.h"

class QMenu;

namespace kinema::ui {

class MainWindow;

/// What both exports share: the window, and when they apply.
class ExportReaction : public Reaction {
    Q_OBJECT
public:
    /// Enabled while a motion is open and not loading (updated on the document's and the loader's signals).
    ExportReaction(QAction* action, MainWindow& window);
    void updateEnabledState() override;

protected:
    MainWindow& m_window;
};

/// Export image…: the 3D view (the view's body model and camera preset, at twice the view's size or a chosen
/// one, larger than the screen), the chart or the deviation table, as PNG, JPEG or TIFF by the extension.
/// Enabled while a motion is open and not loading.
class ExportImageReaction : public ExportReaction {
    Q_OBJECT
public:
    using ExportReaction::ExportReaction;

protected:
    void onTriggered() override;
};

/// Export frames / animation…: the 3D figure over all frames, the view state's range or one gait cycle, as an
/// animated GIF or a numbered PNG sequence. Enabled while a motion is open and not loading.
class ExportAnimationReaction : public ExportReaction {
    Q_OBJECT
public:
    using ExportReaction::ExportReaction;

protected:
    void onTriggered() override;
};

/// Adds both actions to the File menu after its save and export entries (before the separator above Quit).
void addExportActions(QMenu& fileMenu, MainWindow& window);

/// What the user chose in the export dialogs, remembered between them.
struct ExportSettings {
    static QString lastFolder();
    static void setLastFolder(const QString& folder);
};

}  // namespace kinema::ui
