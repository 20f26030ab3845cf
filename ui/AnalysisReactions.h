#pragma once
// The Analysis menu's actions (ParaView's "reactions"): what `kinema analyze --reference-frame N` and
// `--mapping FILE` do, in the program. Each changes the document's analysis choices; AnalysisUpdater then
// analyses from scratch and the table's caption says what was chosen. None throws.

#include <functional>

#include <QString>

class QMenu;
class QWidget;

namespace kinema::ui {

class Document;

/// Analysis ▸ Use current frame as zero: every joint reads zero at `frame` (0-based) but the shoulder's
/// elevation, as --reference-frame. Does nothing without a document or for a frame outside it.
void useFrameAsZeroReaction(Document& doc, int frame);
/// Analysis ▸ Neutral from the motion: back to the default (no reference frame).
void neutralFromMotionReaction(Document& doc);
/// Reads the joint mapping file `path` and, when it applies to the document's skeleton, makes it the
/// document's choice (read once: later changes of the file do not count). Returns the reader's message
/// (e.g. "map.json: roles.left_hip: the skeleton has no joint 'X'") and changes nothing when it does not.
QString chooseJointMapping(Document& doc, const QString& path);
/// Analysis ▸ Load joint mapping…: asks for a JSON file, then as loadJointMappingFileReaction.
void loadJointMappingReaction(QWidget* parent, Document& doc);
/// chooseJointMapping, with the reader's message in a warning dialog when the file is bad.
void loadJointMappingFileReaction(QWidget* parent, Document& doc, const QString& path);
/// Analysis ▸ Clear joint mapping: roles from the names (and the shape) again.
void clearJointMappingReaction(Document& doc);
/// Adds those actions to `menu`, each enabled when it applies (a document is open; a reference frame or a
/// mapping is set). `currentFrame` gives the timeline's frame; dialogs open over `dialogParent`.
void populateAnalysisMenu(QMenu& menu, Document& doc, QWidget* dialogParent,
                          std::function<int()> currentFrame);

}  // namespace kinema::ui
