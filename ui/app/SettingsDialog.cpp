#include "ui/app/SettingsDialog.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QProcess>
#include <QPushButton>
#include <QStatusBar>
#include <QVBoxLayout>

#include "ui/app/MainWindow.h"
#include "ui/document/Document.h"
#include "ui/document/Language.h"

namespace kinema::ui {

SettingsDialog::SettingsDialog(QWidget* parent)
    : QDialog(parent), m_language(new QComboBox(this)), m_note(new QLabel(this)), m_restart(nullptr) {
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
    m_restart = buttons->addButton(tr("&Restart now"), QDialogButtonBox::AcceptRole);
    m_restart->setObjectName(QStringLiteral("restartNow"));
    m_restart->setToolTip(tr("Store the language and start Kinema again in it, on the file that is open"));
    connect(m_restart, &QPushButton::clicked, this, [this] { m_restartChosen = true; });
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_note);
    layout->addStretch(1);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_language, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { showRestartNote(); });
    showRestartNote();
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
    m_restart->setVisible(changed);
}

bool restartProgram(QWidget& window, const ProgramLauncher& launch) {
    QStringList arguments;
    if (auto* main = qobject_cast<MainWindow*>(&window)) {
        const QString path = main->document().hasContent() ? main->document().filePath() : QString();
        if (!path.isEmpty() && QFileInfo(path).isFile()) arguments << path;
    }
    if (!window.close()) return false;  // the user kept unsaved edits open
    return launch(QCoreApplication::applicationFilePath(), arguments);
}

SettingsReaction::SettingsReaction(QAction* action, QWidget& window)
    : Reaction(action), m_window(window), m_launch([](const QString& program, const QStringList& arguments) {
          return QProcess::startDetached(program, arguments);
      }) {
    updateEnabledState();
}

void SettingsReaction::onTriggered() {
    SettingsDialog dialog(&m_window);
    if (dialog.exec() != QDialog::Accepted) return;
    const bool changed = dialog.apply();
    if (dialog.restartChosen() && restartProgram(m_window, m_launch)) return;
    if (!changed) return;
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
