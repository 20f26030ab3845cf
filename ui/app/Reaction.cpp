#include "ui/app/Reaction.h"

namespace kinema::ui {

namespace {
const char* const kBaseToolTip = "kinemaBaseToolTip";    ///< the tooltip without the shortcut
const char* const kShownToolTip = "kinemaShownToolTip";  ///< the tooltip as last set here
const char* const kToolTipFromText = "kinemaToolTipFromText";  ///< no tooltip of its own: the text's

/// The tooltip QAction makes of its text when it has none of its own (Qt's qt_strippedText: without "..."
/// and mnemonic ampersands).
QString qtToolTipOfText(QString text) {
    text.remove(QStringLiteral("..."));
    for (int i = 0; i < text.size(); ++i)
        if (text.at(i) == QLatin1Char('&')) text.remove(i, 1);
    return text.trimmed();
}

/// The text as a tooltip shows it here: also without a trailing ellipsis ("Open…" reads "Open").
QString shownText(const QString& text) {
    QString t = qtToolTipOfText(text);
    if (t.endsWith(QChar(0x2026))) t.chop(1);
    return t;
}

void updateShortcutToolTip(QAction& action) {
    const QString current = action.toolTip();
    if (current != action.property(kShownToolTip).toString()) {
        // Set from outside: a tooltip of its own, unless it is still the one Qt makes of the (new) text.
        if (current != qtToolTipOfText(action.text())) action.setProperty(kToolTipFromText, false);
        action.setProperty(kBaseToolTip, current);
    }
    const QString base = action.property(kToolTipFromText).toBool() ? shownText(action.text())
                                                                   : action.property(kBaseToolTip).toString();
    const QString key = action.shortcut().toString(QKeySequence::NativeText);
    const QString shown = key.isEmpty() ? base : QStringLiteral("%1 (%2)").arg(base, key);
    action.setProperty(kShownToolTip, shown);
    if (shown != current) action.setToolTip(shown);  // says changed() again: then current == shown
}
}  // namespace

void showShortcutInToolTip(QAction& action) {
    if (action.property(kToolTipFromText).isValid()) return;
    action.setProperty(kToolTipFromText, action.toolTip() == qtToolTipOfText(action.text()));
    action.setProperty(kBaseToolTip, action.toolTip());
    action.setProperty(kShownToolTip, action.toolTip());
    QObject::connect(&action, &QAction::changed, &action, [a = &action] { updateShortcutToolTip(*a); });
    updateShortcutToolTip(action);
}

Reaction::Reaction(QAction* action) : QObject(action), m_action(action) {
    connect(action, &QAction::triggered, this, [this] { onTriggered(); });
    showShortcutInToolTip(*action);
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
