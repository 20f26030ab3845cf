#include "ui/document/EditCommand.h"

#include "ui/document/Document.h"

namespace kinema::ui {

EditCommand::EditCommand(Document* document, core::EditRegion after, const QString& text, int gestureId)
    : m_document(document), m_after(std::move(after)), m_gestureId(gestureId) {
    setText(text);
    m_before = m_document->editRegion(m_after.columns, m_after.first, m_after.last);
}

void EditCommand::redo() {
    m_document->applyEdits(m_after);
}

void EditCommand::undo() {
    m_document->applyEdits(m_before);
}

bool EditCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const EditCommand*>(other);  // same id(): the same kind of command
    if (m_gestureId == 0 || o->m_gestureId != m_gestureId || o->m_document != m_document ||
        !core::canCombine(m_after, o->m_after))
        return false;
    m_after = core::overlay(m_after, o->m_after);
    m_before = core::overlay(o->m_before, m_before);
    return true;
}

}  // namespace kinema::ui
