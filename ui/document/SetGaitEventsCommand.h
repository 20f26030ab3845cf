#pragma once
// Undo command for an edit of the gait events (a foot strike or foot off moved, added or deleted on the
// timeline or the chart): the events before and after; redo and undo hand them to the GaitModel, which
// saves them beside the capture. The motion is not touched.

#include <vector>

#include <QUndoCommand>

#include "core/Gait.h"
#include "ui/document/UndoCommandIds.h"

namespace kinema::ui {

class GaitModel;

class SetGaitEventsCommand : public QUndoCommand {
public:
    /// Before: the model's events and whether they were the user's, as they are now. After: `after`, the
    /// user's when `afterUser` (else the detected events: `after` is then ignored).
    SetGaitEventsCommand(GaitModel* model, std::vector<core::GaitEvent> after, const QString& text,
                         bool afterUser = true);

    void redo() override;
    void undo() override;
    int id() const override { return kUndoSetGaitEvents; }

private:
    GaitModel* m_model;
    std::vector<core::GaitEvent> m_before, m_after;
    bool m_beforeUser = false;
    bool m_afterUser = true;
};

}  // namespace kinema::ui
