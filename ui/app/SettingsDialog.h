#pragma once
// Edit ▸ Settings… (Ctrl+,): the program's language (ui/document/Language.h). The choice is stored in
// QSettings ("ui/language") and applies when Kinema starts again: the windows, the reports and the command
// line are then all in the new language (the dialog says so).

#include <QDialog>

#include "ui/app/Reaction.h"

class QComboBox;
class QLabel;
class QMenu;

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

private:
    void showRestartNote();

    QComboBox* m_language;
    QLabel* m_note;
};

/// Opens the settings dialog; the status bar says when a change waits for a restart.
class SettingsReaction : public Reaction {
    Q_OBJECT
public:
    SettingsReaction(QAction* action, QWidget& window);

protected:
    void onTriggered() override;

private:
    QWidget& m_window;
};

/// Adds Settings… (Ctrl+,) at the end of `menu` (the Edit menu).
QAction* addSettingsAction(QMenu& menu, QWidget& window);

}  // namespace kinema::ui
