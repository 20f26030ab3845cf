#pragma once
// The Analysis menu's actions as reactions (ui/app/Reaction.h): what `kinema analyze --reference-frame N` and
// `--mapping FILE` do, in the program. Each changes the document's analysis choices; AnalysisUpdater then
// analyses from scratch and the table's caption says what was chosen. The functions below do the work
// (tests call them); the reactions add when each applies. None throws.

#include <QString>

#include "ui/app/Reaction.h"

class QMenu;
class QWidget;

namespace kinema::ui {

class Document;
class ViewState;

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
/// One Analysis menu action; enabled while a motion is open, Neutral from the motion only while a
/// reference frame is chosen, Clear joint mapping only while a mapping is.
class AnalysisChoiceReaction : public Reaction {
    Q_OBJECT
public:
    enum class Kind { UseFrameAsZero, NeutralFromMotion, MapJoints, LoadJointMapping, ClearJointMapping };
    /// The frame used as zero is `viewState`'s; dialogs open over `dialogParent`.
    AnalysisChoiceReaction(QAction* action, ViewState& viewState, Kind kind, QWidget* dialogParent = nullptr);
    void updateEnabledState() override;

protected:
    void onTriggered() override;

private:
    ViewState& m_viewState;
    Kind m_kind;
    QWidget* m_dialogParent;
};

/// Adds those actions to `menu` (object names useFrameAsZero, neutralFromMotion, mapJoints (the dialog
/// of ui/panels/JointMappingDialog.h), loadJointMapping, clearJointMapping).
void populateAnalysisMenu(QMenu& menu, ViewState& viewState, QWidget* dialogParent);

}  // namespace kinema::ui
