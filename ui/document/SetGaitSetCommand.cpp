#include "ui/document/SetGaitSetCommand.h"

#include "ui/document/Document.h"

namespace kinema::ui {

SetGaitSetCommand::SetGaitSetCommand(Document* document, std::shared_ptr<const core::CurveSet> after,
                                     const QString& text, int gestureId)
    : EditCommand(document, document->gaitSetEdit(*after), text, gestureId),
      m_setBefore(document->gaitSet()),
      m_setAfter(std::move(after)) {}

void SetGaitSetCommand::redo() {
    m_document->setGaitSet(m_setAfter);
    EditCommand::redo();
}

void SetGaitSetCommand::undo() {
    EditCommand::undo();
    m_document->setGaitSet(m_setBefore);
}

bool SetGaitSetCommand::mergeWith(const QUndoCommand* other) {
    if (!EditCommand::mergeWith(other)) return false;
    m_setAfter = static_cast<const SetGaitSetCommand*>(other)->m_setAfter;
    return true;
}

}  // namespace kinema::ui
