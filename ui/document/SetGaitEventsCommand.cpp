#include "ui/document/SetGaitEventsCommand.h"

#include "ui/document/GaitModel.h"

namespace kinema::ui {

SetGaitEventsCommand::SetGaitEventsCommand(GaitModel* model, std::vector<core::GaitEvent> after, const QString& text,
                                           bool afterUser)
    : QUndoCommand(text),
      m_model(model),
      m_before(model->events()),
      m_after(std::move(after)),
      m_beforeUser(model->userEvents()),
      m_afterUser(afterUser) {}

void SetGaitEventsCommand::redo() { m_model->setEvents(m_after, m_afterUser); }

void SetGaitEventsCommand::undo() { m_model->setEvents(m_before, m_beforeUser); }

}  // namespace kinema::ui
