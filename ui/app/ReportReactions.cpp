#include "ui/app/ReportReactions.h"

#include <QMenu>

#include "ui/app/MainWindow.h"
#include "ui/app/Reaction.h"
#include "ui/document/Document.h"
#include "ui/document/GaitModel.h"
#include "ui/report/ReportDialog.h"

namespace kinema::ui {

void addReportAction(QMenu& menu, MainWindow& window) {
    auto* action = new QAction(QObject::tr("Export &report…"), &menu);
    action->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+R")));
    const QString tip = QObject::tr("Write a PDF report of this motion: the patient and session, the deviation table, "
                                    "a page per joint with its curves and the 3D figure, the gait pages");
    action->setToolTip(tip);
    action->setStatusTip(tip);
    // First of the exports (before Export image…, above Quit), else at the end.
    QAction* before = nullptr;
    for (QAction* a : menu.actions())
        if (a->objectName() == QStringLiteral("exportImage")) before = a;
    action->setObjectName(QStringLiteral("exportReport"));
    menu.insertAction(before, action);
    Document* document = &window.document();
    GaitModel* gait = &window.gaitModel();
    auto* reaction = new FunctionReaction(
        action,
        [document, gait, &window] {
            gait->waitForIdle();  // the gait pages need its cycles; it is computing only just after a load or an edit
            ReportDialog dialog(document, gait->analysis() ? gait : nullptr, &window);
            dialog.exec();
        },
        [document] { return document->hasContent() && document->analysis() && document->analysisIsCurrent(); });
    reaction->updateWhen(document, &Document::analysisChanged).updateWhen(document, &Document::contentReset)
        .updateWhen(document, &Document::framesChanged);
}

}  // namespace kinema::ui
