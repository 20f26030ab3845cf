#pragma once
// Undo command for one editing gesture of the numeric joint editor: values of some channels (the clinical
// angles of one joint solved to its rotation channels, or its raw channels) at one frame.

#include <vector>

#include "ui/document/Document.h"
#include "ui/document/EditCommand.h"
#include "ui/document/UndoCommandIds.h"

namespace kinema::ui {

/// Sets overrides of some columns at one frame; undo restores the previous overrides (or none).
/// Consecutive commands on the same frame and columns with the same gesture id merge into one.
class SetChannelValuesCommand : public EditCommand {
public:
    /// `gestureId` groups wheel steps / drags of one field: pass the same id while the gesture lasts.
    SetChannelValuesCommand(Document* document, int frame, const std::vector<ChannelValue>& values,
                            const QString& text, int gestureId = 0);

    int id() const override { return kUndoSetChannelValues; }
};

}  // namespace kinema::ui
