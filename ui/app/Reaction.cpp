#include "ui/app/Reaction.h"

namespace kinema::ui {

Reaction::Reaction(QAction* action) : QObject(action), m_action(action) {
    connect(action, &QAction::triggered, this, [this] { onTriggered(); });
}

void Reaction::updateEnabledState() { m_action->setEnabled(true); }

}  // namespace kinema::ui
