#pragma once
// The menu actions of the main window, one function each (ParaView's "reactions"): they ask the user
// (file dialogs, questions), call the window's API and report errors in dialogs. None throws.

#include <QString>

class QWidget;

namespace kinema::ui {

class MainWindow;

/// File ▸ Open: asks for a BVH file and opens it.
void openFileReaction(MainWindow& window);
/// File ▸ Save edited motion as: asks for a new file (never the captured file silently) and writes it.
/// Returns true when saved.
bool saveEditedMotionAsReaction(MainWindow& window);
/// View ▸ Load body part: asks for an OBJ/STL/3DS file and attaches it to the selected joint's segment.
void loadBodyPartReaction(MainWindow& window);
/// Before closing or replacing an edited document: Save / Discard / Cancel. True when it may go on.
bool confirmDiscardEditsReaction(MainWindow& window);
/// Help ▸ About.
void aboutReaction(QWidget* parent);
/// A suggested name for the edited motion: "<captured>-edited.bvh" beside it (or in the home folder).
QString suggestedEditedPath(const QString& capturedPath, const QString& displayName);

}  // namespace kinema::ui
