#include "ui/app/SettingsDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QStatusBar>
#include <QVBoxLayout>

#include "ui/document/Language.h"

namespace kinema::ui {

SettingsDialog::SettingsDialog(QWidget* parent)
    : QDialog(parent), m_language(new QComboBox(this)), m_note(new QLabel(this)) {
    setObjectName(QStringLiteral("settingsDialog"));
    setWindowTitle(tr("Settings"));
    m_language->setObjectName(QStringLiteral("languageChooser"));
    // The system's language first, named as it would be used now.
    QString systemName = QStringLiteral("English");
    const QString systemCode = resolvedLanguage(QString());
    for (const LanguageChoice& l : availableLanguages()) {
        if (l.code == systemCode) systemName = l.nativeName;
    }
    m_language->addItem(tr("System language (%1)").arg(systemName), QString());
    for (const LanguageChoice& l : availableLanguages()) m_language->addItem(l.nativeName, l.code);
    setLanguage(chosenLanguage());

    auto* form = new QFormLayout;
    form->addRow(tr("&Language:"), m_language);
    m_note->setObjectName(QStringLiteral("languageNote"));
    m_note->setWordWrap(true);
    m_note->setText(tr("The language applies when Kinema starts again: the windows, the reports and the command "
                       "line's messages. Files are always written the same way, whatever the language."));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_note);
    layout->addStretch(1);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_language, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { showRestartNote(); });
    setMinimumWidth(fontMetrics().averageCharWidth() * 60);
}

QString SettingsDialog::language() const { return m_language->currentData().toString(); }

bool SettingsDialog::setLanguage(const QString& code) {
    const int i = m_language->findData(code);
    if (i < 0) return false;
    m_language->setCurrentIndex(i);
    return true;
}

bool SettingsDialog::apply() {
    if (language() == chosenLanguage()) return false;
    setChosenLanguage(language());
    return true;
}

void SettingsDialog::showRestartNote() {
    const bool changed = resolvedLanguage(language()) != programTranslations().language();
    QFont f = m_note->font();
    f.setBold(changed);
    m_note->setFont(f);
}

SettingsReaction::SettingsReaction(QAction* action, QWidget& window) : Reaction(action), m_window(window) {
    updateEnabledState();
}

void SettingsReaction::onTriggered() {
    SettingsDialog dialog(&m_window);
    if (dialog.exec() != QDialog::Accepted || !dialog.apply()) return;
    if (auto* main = qobject_cast<QMainWindow*>(&m_window))
        main->statusBar()->showMessage(tr("The new language applies when Kinema starts again."), 10000);
}

QAction* addSettingsAction(QMenu& menu, QWidget& window) {
    menu.addSeparator();
    QAction* action = addReaction<SettingsReaction>(&menu, QObject::tr("&Settings…"), window);
    action->setObjectName(QStringLiteral("settings"));
    action->setShortcut(QKeySequence(QStringLiteral("Ctrl+,")));
    action->setMenuRole(QAction::PreferencesRole);
    return action;
}

}  // namespace kinema::ui
