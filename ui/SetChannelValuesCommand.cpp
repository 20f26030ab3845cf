#include "ui/SetChannelValuesCommand.h"

namespace kinema::ui {

SetChannelValuesCommand::SetChannelValuesCommand(Document* document, int frame, std::vector<ChannelValue> values,
                                                 const QString& text, int gestureId)
    : m_document(document), m_frame(frame), m_values(std::move(values)), m_gestureId(gestureId) {
    setText(text);
    for (const auto& v : m_values) m_previous.push_back(m_document->edits().find(m_frame, v.column));
}

void SetChannelValuesCommand::redo() { m_document->setOverrides(m_frame, m_values); }

void SetChannelValuesCommand::undo() {
    std::vector<ChannelValue> restore;
    std::vector<int> clear;
    for (std::size_t i = 0; i < m_values.size(); ++i) {
        if (m_previous[i]) restore.push_back({m_values[i].column, *m_previous[i]});
        else clear.push_back(m_values[i].column);
    }
    if (!clear.empty()) m_document->clearOverrides(m_frame, clear);
    if (!restore.empty()) m_document->setOverrides(m_frame, restore);
}

bool SetChannelValuesCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const SetChannelValuesCommand*>(other);
    if (m_gestureId == 0 || o->m_gestureId != m_gestureId || o->m_frame != m_frame ||
        o->m_values.size() != m_values.size())
        return false;
    for (std::size_t i = 0; i < m_values.size(); ++i)
        if (o->m_values[i].column != m_values[i].column) return false;
    m_values = o->m_values;
    return true;
}

}  // namespace kinema::ui
