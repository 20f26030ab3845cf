#include "ui/document/SetDofCurveCommand.h"

#include "ui/document/Document.h"

namespace kinema::ui {

SetDofCurveCommand::SetDofCurveCommand(Document* document, core::DofId dof, int first,
                                       const std::vector<double>& valuesDeg, const QString& text,
                                       int gestureId)
    : EditCommand(document, document->dofCurveEdit(dof, first, valuesDeg), text, gestureId), m_dof(dof) {}

bool SetDofCurveCommand::mergeWith(const QUndoCommand* other) {
    if (!(static_cast<const SetDofCurveCommand*>(other)->m_dof == m_dof)) return false;
    return EditCommand::mergeWith(other);
}

}  // namespace kinema::ui
