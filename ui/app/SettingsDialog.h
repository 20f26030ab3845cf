#pragma once
// Edit ▸ Settings… (Ctrl+,): the program's language (ui/document/Language.h). The choice is stored in
// QSettings ("ui/language") and applies when Kinema starts again: the windows, the reports and the command
// line are then all in the new language (the dialog says so). "Restart now" starts it again at once, on the
// file that is open, after the usual question about unsaved edits.

#include <functional>

#include <QDialog>
#include <QStringList>

#include "ui/app/Reaction.h"

class QComboBox;
class QLabel;
class QMenu;
class QPushButton;

namespace kinema::ui {

class SettingsDialog : public QDialog {
    Q_OBJECT
public:
    explicit SettingsDialog(QWidget* parent = nullptr);
    /// The language chosen in the box: "" for the system's, else a code ("en", "zh_CN").
    QString language() const;
    /// Chooses `code` in the box ("" for the system's); false when it is not offered.
    bool setLanguage(const QString& code);
    /// Stores the choice (what OK does); true when it differs from the stored one.
    bool apply();
    /// True when the dialog was closed with "Restart now" (shown while the choice differs from the language
    /// the program runs in).
    bool restartChosen() const { return m_restartChosen; }
    QPushButton* restartButton() const { return m_restart; }

private:
    void showRestartNote();

    QComboBox* m_language;
    QLabel* m_note;
    QPushButton* m_restart;
    bool m_restartChosen = false;
};

/// Starts a program: QProcess::startDetached's signature, replaced by the tests.
using ProgramLauncher = std::function<bool(const QString& program, const QStringList& arguments)>;

/// Closes `window` (which asks about unsaved edits first) and starts Kinema again on the file it showed (a
/// demo: on the demo). False when the user kept the window open or the program could not be started.
bool restartProgram(QWidget& window, const ProgramLauncher& launch);

/// Opens the settings dialog; the status bar says when a change waits for a restart.
class SettingsReaction : public Reaction {
    Q_OBJECT
public:
    SettingsReaction(QAction* action, QWidget& window);
    /// What "Restart now" starts the program with (QProcess::startDetached unless a test sets another).
    void setLauncher(ProgramLauncher launch) { m_launch = std::move(launch); }

protected:
    void onTriggered() override;

private:
    QWidget& m_window;
    ProgramLauncher m_launch;
};

/// Adds Settings… (Ctrl+,) at the end of `menu` (the Edit menu).
QAction* addSettingsAction(QMenu& menu, QWidget& window);

}  // namespace kinema::ui
