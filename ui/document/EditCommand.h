#pragma once
// The base of the edit commands: one editing gesture as a region of the edit layer before and after it
// (core::EditRegion). Redo puts the after-region in place, undo the before-region; either updates the
// effective motion, the poses and the analysis of the region's frames as one range. Steps of one gesture
// (wheel steps of a field, the moves of a drag) merge into one undo step; ids are in ui/document/UndoCommandIds.h.

#include <QUndoCommand>

#include "core/EditLayer.h"
#include "ui/document/UndoCommandIds.h"

namespace kinema::ui {

class Document;

class EditCommand : public QUndoCommand {
public:
    /// Edits `document` (not owned; must outlive the command) to hold `after`; what it holds there now is
    /// kept for undo. `gestureId` groups the steps of one gesture: pass the same id while the gesture lasts,
    /// 0 for a command that never merges.
    EditCommand(Document* document, core::EditRegion after, const QString& text, int gestureId);

    void redo() override;
    void undo() override;
    /// Never merges unless a subclass names its kind (ui/document/UndoCommandIds.h).
    int id() const override { return kUndoNoMerge; }
    /// Takes in `other` (same id, so the same kind) when it is a step of the same gesture over the same
    /// channels and its frames overlap or touch these: one region over both, the state before the first step
    /// on undo.
    bool mergeWith(const QUndoCommand* other) override;

    const core::EditRegion& before() const { return m_before; }
    const core::EditRegion& after() const { return m_after; }
    int gestureId() const { return m_gestureId; }

protected:
    Document* m_document;

private:
    core::EditRegion m_before;
    core::EditRegion m_after;
    int m_gestureId;
};

}  // namespace kinema::ui
