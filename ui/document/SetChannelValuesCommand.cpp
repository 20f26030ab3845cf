#include "ui/document/SetChannelValuesCommand.h"

namespace kinema::ui {

SetChannelValuesCommand::SetChannelValuesCommand(Document* document, int frame,
                                                 const std::vector<ChannelValue>& values, const QString& text,
                                                 int gestureId)
    // A negative frame wraps to one beyond the motion: Document::applyEdits ignores it.
    : EditCommand(document, core::frameEdit(static_cast<std::size_t>(frame), values), text, gestureId) {}

}  // namespace kinema::ui
