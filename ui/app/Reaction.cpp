#include "ui/app/Reaction.h"

namespace kinema::ui {

Reaction::Reaction(QAction* action) : QObject(action), m_action(action) {
    connect(action, &QAction::triggered, this, [this] { onTriggered(); });
}

void Reaction::updateEnabledState() { m_action->setEnabled(true); }

FunctionReaction::FunctionReaction(QAction* action, std::function<void()> run, std::function<bool()> applies,
                                   std::function<bool()> checked)
    : Reaction(action), m_run(std::move(run)), m_applies(std::move(applies)), m_checked(std::move(checked)) {
    if (m_checked) action->setCheckable(true);
    updateEnabledState();
}

void FunctionReaction::updateEnabledState() {
    action()->setEnabled(!m_applies || m_applies());
    if (m_checked) action()->setChecked(m_checked());
}

void FunctionReaction::onTriggered() {
    m_run();
    updateEnabledState();
}

}  // namespace kinema::ui
