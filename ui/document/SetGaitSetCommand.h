#pragma once
// Undo command for an edit of a gait's curve set (a demo gait, a .cset file): the set after the edit and the
// motion it bakes to, as one region of the edit layer over every channel and frame. Redo installs both, undo
// puts back the set and the motion from before. Steps of one gesture merge (the first step's set is the
// one undo restores).

#include <memory>

#include "core/CurveSet.h"
#include "ui/document/EditCommand.h"
#include "ui/document/UndoCommandIds.h"

namespace kinema::ui {

class Document;

class SetGaitSetCommand : public EditCommand {
public:
    /// Throws kinema::Error as Document::gaitSetEdit (no gait set, a set that cannot be baked).
    SetGaitSetCommand(Document* document, std::shared_ptr<const core::CurveSet> after, const QString& text,
                      int gestureId = 0);

    void redo() override;
    void undo() override;
    int id() const override { return kUndoSetGaitSet; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    std::shared_ptr<const core::CurveSet> m_setBefore;
    std::shared_ptr<const core::CurveSet> m_setAfter;
};

}  // namespace kinema::ui
