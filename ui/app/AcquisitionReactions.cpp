#include "ui/app/AcquisitionReactions.h"

#include <QDockWidget>
#include <QMenu>
#include <QPushButton>

#include "ui/acquisition/AcquisitionModel.h"
#include "ui/acquisition/AcquisitionPanel.h"
#include "ui/app/MainWindow.h"
#include "ui/app/Reaction.h"

namespace kinema::ui {

void populateSuitMenu(QMenu& menu, MainWindow& window) {
    AcquisitionModel* model = &window.acquisition();
    AcquisitionPanel* panel = &window.acquisitionPanel();
    auto showPanel = [&window] {
        if (auto* d = window.findChild<QDockWidget*>(QStringLiteral("dockAcquisition"))) {
            d->show();
            d->raise();
        }
    };
    QAction* show = addReaction<FunctionReaction>(&menu, QObject::tr("&Acquisition panel"), showPanel, [] { return true; });
    show->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+U")));
    show->setToolTip(QObject::tr("Show the suit's Acquisition panel"));
    menu.addSeparator();
    // The panel's buttons, so that the menu does exactly what the panel does (and is enabled when it is).
    const struct {
        const char* text;
        const char* key;
        QPushButton* button;
    } buttons[] = {
        {QT_TRANSLATE_NOOP("QObject", "&Connect or disconnect"), "Ctrl+Shift+J", &panel->connectButton()},
        {QT_TRANSLATE_NOOP("QObject", "Ca&librate"), "Ctrl+Shift+K", &panel->calibrateButton()},
        {QT_TRANSLATE_NOOP("QObject", "&Record or stop"), "Ctrl+Shift+L", &panel->recordButton()},
    };
    for (const auto& b : buttons) {
        QPushButton* button = b.button;
        auto& reaction = *new FunctionReaction(
            menu.addAction(QObject::tr(b.text)),
            [button, showPanel] {
                showPanel();
                button->click();
            },
            [button] { return button->isEnabled(); });
        reaction.updateWhen(model, &AcquisitionModel::statusChanged).updateWhen(model, &AcquisitionModel::connectionChanged);
        reaction.action()->setShortcut(QKeySequence(QString::fromLatin1(b.key)));
        reaction.action()->setToolTip(button->toolTip());
    }
}

}  // namespace kinema::ui
