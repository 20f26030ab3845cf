#include "ui/app/Reactions.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QRegularExpression>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QUndoStack>

#include "io/CurveSetFile.h"
#include "ui/app/ChartReactions.h"
#include "ui/chart/ChartView.h"
#include "io/DemoGaits.h"
#include "ui/panels/DeviationPanel.h"
#include "ui/document/Document.h"
#include "ui/app/MainWindow.h"
#include "ui/app/RecentFiles.h"
#include "ui/document/Vocabulary.h"

namespace kinema::ui {

OpenFileReaction::OpenFileReaction(QAction* action, MainWindow& window) : Reaction(action), m_window(window) {
    updateEnabledState();
}

void OpenFileReaction::onTriggered() {
    QSettings settings;
    const QString dir = settings.value(QStringLiteral("lastOpenDir"), QDir::homePath()).toString();
    const QString path = QFileDialog::getOpenFileName(&m_window, tr("Open motion"), dir,
                                                      tr("Motion or gait curve set (*.bvh *.cset);;BVH motion (*.bvh);;Gait curve set (*.cset);;All files (*)"));
    if (path.isEmpty()) return;
    settings.setValue(QStringLiteral("lastOpenDir"), QFileInfo(path).absolutePath());
    if (confirmDiscardEdits(m_window)) m_window.openFile(path);
}

OpenDemoReaction::OpenDemoReaction(QAction* action, MainWindow& window, QString name)
    : Reaction(action), m_window(window), m_name(std::move(name)) {
    updateEnabledState();
}

void OpenDemoReaction::onTriggered() {
    if (confirmDiscardEdits(m_window)) m_window.openDemo(m_name);
}

SaveEditedMotionReaction::SaveEditedMotionReaction(QAction* action, MainWindow& window)
    : Reaction(action), m_window(window) {
    updateOn(&window.document(), &Document::contentReset);
    updateOn(&window.document(), &Document::modifiedChanged);
    updateEnabledState();
}

void SaveEditedMotionReaction::updateEnabledState() {
    action()->setEnabled(m_window.document().hasContent() && m_window.document().isModified());
}

void SaveEditedMotionReaction::onTriggered() { saveEditedMotionAs(m_window); }

SaveGaitSetReaction::SaveGaitSetReaction(QAction* action, MainWindow& window) : Reaction(action), m_window(window) {
    updateOn(&window.document(), &Document::contentReset);
    updateEnabledState();
}

void SaveGaitSetReaction::updateEnabledState() { action()->setEnabled(m_window.document().gaitSet() != nullptr); }

void SaveGaitSetReaction::onTriggered() {
    Document& doc = m_window.document();
    const auto set = doc.gaitSet();
    if (!set) return;
    QString suggestion = doc.gaitSetPath();
    if (suggestion.isEmpty()) {
        QString base = doc.displayName();
        base.remove(QStringLiteral("Demo: "));
        base = base.toLower().replace(QRegularExpression(QStringLiteral("[^a-z0-9]+")), QStringLiteral("-"));
        suggestion = QDir::home().filePath(base + QStringLiteral("-edited.cset"));
    }
    QString path = QFileDialog::getSaveFileName(&m_window, tr("Save gait curve set as"), suggestion,
                                                tr("Gait curve set (*.cset)"));
    if (path.isEmpty()) return;
    if (!path.endsWith(QStringLiteral(".cset"), Qt::CaseInsensitive)) path += QStringLiteral(".cset");
    try {
        io::writeCurveSet(path.toStdString(), *set);
        m_window.statusBar()->showMessage(tr("Curve set saved to %1.").arg(path), 8000);
    } catch (const std::exception& e) {
        QMessageBox::warning(&m_window, tr("Could not save the curve set"), QString::fromStdString(e.what()));
    }
}

ExportBakedMotionReaction::ExportBakedMotionReaction(QAction* action, MainWindow& window)
    : Reaction(action), m_window(window) {
    updateOn(&window.document(), &Document::contentReset);
    updateOn(&window.document(), &Document::modifiedChanged);
    updateEnabledState();
}

void ExportBakedMotionReaction::updateEnabledState() {
    const Document& doc = m_window.document();
    action()->setEnabled(doc.hasContent() && (doc.gaitSet() != nullptr || doc.isModified()));
}

void ExportBakedMotionReaction::onTriggered() {
    Document& doc = m_window.document();
    if (!doc.hasContent()) return;
    QString path = QFileDialog::getSaveFileName(&m_window, tr("Export baked motion as BVH"),
                                                suggestedBakedPath(doc.gaitSetPath(), doc.displayName()),
                                                tr("BVH motion (*.bvh)"));
    if (path.isEmpty()) return;
    if (!path.endsWith(QStringLiteral(".bvh"), Qt::CaseInsensitive)) path += QStringLiteral(".bvh");
    if (!doc.filePath().isEmpty() && QFileInfo(path) == QFileInfo(doc.filePath())) {
        QMessageBox::warning(&m_window, tr("Not over the captured file"),
                             tr("%1 is the captured file: export the baked motion to a new file.").arg(path));
        return;
    }
    exportBakedMotion(m_window, path);
}

bool exportBakedMotion(MainWindow& window, const QString& path) {
    return window.saveEditedMotion(path);  // the effective motion, written atomically
}

QString suggestedBakedPath(const QString& gaitSetPath, const QString& displayName) {
    if (!gaitSetPath.isEmpty()) {
        const QFileInfo info(gaitSetPath);
        return info.dir().filePath(info.completeBaseName() + QStringLiteral("-baked.bvh"));
    }
    QString base = displayName;
    base.remove(QStringLiteral("Demo: "));
    base = base.toLower().replace(QRegularExpression(QStringLiteral("[^a-z0-9]+")), QStringLiteral("-"));
    return QDir::home().filePath(base + QStringLiteral("-baked.bvh"));
}

UndoRedoReaction::UndoRedoReaction(QAction* action, QUndoStack& stack, Kind kind)
    : Reaction(action), m_stack(stack), m_kind(kind) {
    if (kind == Kind::Undo) {
        updateOn(&stack, &QUndoStack::canUndoChanged);
        updateOn(&stack, &QUndoStack::undoTextChanged);
    } else {
        updateOn(&stack, &QUndoStack::canRedoChanged);
        updateOn(&stack, &QUndoStack::redoTextChanged);
    }
    updateEnabledState();
}

void UndoRedoReaction::updateEnabledState() {
    const bool undo = m_kind == Kind::Undo;
    action()->setEnabled(undo ? m_stack.canUndo() : m_stack.canRedo());
    const QString step = undo ? m_stack.undoText() : m_stack.redoText();
    const QString verb = undo ? tr("&Undo") : tr("&Redo");
    action()->setText(step.isEmpty() ? verb : QStringLiteral("%1 %2").arg(verb, step));
}

void UndoRedoReaction::onTriggered() { m_kind == Kind::Undo ? m_stack.undo() : m_stack.redo(); }

CopyDeviationTableReaction::CopyDeviationTableReaction(QAction* action, DeviationPanel& panel, Document& document)
    : Reaction(action), m_panel(panel), m_document(document) {
    updateOn(&document, &Document::contentReset);
    updateOn(&document, &Document::analysisChanged);
    updateEnabledState();
}

void CopyDeviationTableReaction::updateEnabledState() { action()->setEnabled(m_document.analysis() != nullptr); }

void CopyDeviationTableReaction::onTriggered() { m_panel.copyAsText(); }

QuitReaction::QuitReaction(QAction* action, QWidget& window) : Reaction(action), m_window(window) {
    updateEnabledState();
}

void QuitReaction::onTriggered() { m_window.close(); }

RecentFiles* populateFileMenu(QMenu& menu, QToolBar& tools, MainWindow& window) {
    QAction* open = addReaction<OpenFileReaction>(&menu, QObject::tr("&Open…"), window);
    open->setObjectName(QStringLiteral("openFile"));
    open->setIcon(window.style()->standardIcon(QStyle::SP_DialogOpenButton));
    open->setShortcut(QKeySequence::Open);
    auto* recent = new RecentFiles(menu.addMenu(QObject::tr("Open &recent")), &window);
    QObject::connect(recent, &RecentFiles::openRequested, &window, [&window](const QString& path) {
        if (confirmDiscardEdits(window)) window.openFile(path);
    });
    // The built-in demos by name, with what each shows (the first is the one the program opens on).
    QMenu* demos = menu.addMenu(QObject::tr("&Demo gaits"));
    demos->setObjectName(QStringLiteral("demoGaits"));
    demos->setToolTipsVisible(true);
    try {
        for (const io::DemoGaitInfo& d : io::demoGaits()) {
            QAction* a = addReaction<OpenDemoReaction>(demos, vocabulary(d.title), window,
                                                       QString::fromStdString(d.name));
            a->setToolTip(vocabulary(d.description));
            a->setStatusTip(vocabulary(d.description));
            if (d.name == "normal") a->setObjectName(QStringLiteral("openDemo"));
        }
    } catch (const std::exception& e) {  // a broken resources folder: say so in the menu, open nothing
        demos->addAction(QObject::tr("(demos unavailable: %1)").arg(QString::fromStdString(e.what())))->setEnabled(false);
    }
    QAction* save = addReaction<SaveEditedMotionReaction>(&menu, QObject::tr("&Save edited motion as…"), window);
    save->setObjectName(QStringLiteral("saveEditedMotion"));
    save->setIcon(window.style()->standardIcon(QStyle::SP_DialogSaveButton));
    save->setShortcuts({QKeySequence::Save, QKeySequence::SaveAs});
    addReaction<SaveGaitSetReaction>(&menu, QObject::tr("Save gait &curve set as…"), window)
        ->setObjectName(QStringLiteral("saveGaitSet"));
    QAction* exportBaked = addReaction<ExportBakedMotionReaction>(&menu, QObject::tr("Export &baked motion as BVH…"), window);
    exportBaked->setObjectName(QStringLiteral("exportBakedMotion"));
    exportBaked->setToolTip(QObject::tr("Write the motion as it plays (the gait's curve set baked, with every edit) to a BVH file"));
    exportBaked->setStatusTip(exportBaked->toolTip());
    // File ▸ Close: back to the start page (ui/app/StartPage.h).
    auto* close = new QAction(QObject::tr("&Close"), &menu);
    close->setObjectName(QStringLiteral("closeDocument"));
    close->setShortcut(QKeySequence::Close);
    menu.addAction(close);
    (new FunctionReaction(close, [&window] { window.closeDocument(); }, [&window] { return window.document().hasContent(); }))
        ->updateWhen(&window.document(), &Document::contentReset);
    menu.addSeparator();
    QAction* quit = addReaction<QuitReaction>(&menu, QObject::tr("&Quit"), window);
    quit->setShortcut(QKeySequence::Quit);
    tools.addAction(open);
    tools.addAction(save);
    return recent;
}

void populateEditMenu(QMenu& menu, QToolBar& tools, MainWindow& window) {
    QUndoStack& stack = *window.document().undoStack();
    QAction* undo = addReaction<UndoRedoReaction>(&menu, QObject::tr("&Undo"), stack, UndoRedoReaction::Kind::Undo);
    undo->setObjectName(QStringLiteral("undo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setIcon(QIcon(QStringLiteral(":/kinema/icons/undo.svg")));
    QAction* redo = addReaction<UndoRedoReaction>(&menu, QObject::tr("&Redo"), stack, UndoRedoReaction::Kind::Redo);
    redo->setObjectName(QStringLiteral("redo"));
    redo->setShortcut(QKeySequence::Redo);
    redo->setIcon(QIcon(QStringLiteral(":/kinema/icons/redo.svg")));
    menu.addSeparator();
    addReaction<CopyDeviationTableReaction>(&menu, QObject::tr("&Copy deviation table"), window.deviationPanel(),
                                            window.document())
        ->setObjectName(QStringLiteral("copyDeviationTable"));
    // The Chart menu's Copy chart as image, here too with a window-wide shortcut.
    auto* copyChart = new QAction(QObject::tr("Copy c&hart as image"), &menu);
    copyChart->setObjectName(QStringLiteral("copyChartImage"));
    copyChart->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+C")));
    copyChart->setToolTip(QObject::tr("Put the chart as it is shown on the clipboard"));
    copyChart->setStatusTip(copyChart->toolTip());
    menu.addAction(copyChart);
    (new FunctionReaction(copyChart, [&window] { copyChartAsImage(window.chartView()); },
                          [&window] { return window.document().hasContent(); }))
        ->updateWhen(&window.document(), &Document::contentReset);
    tools.addAction(undo);
    tools.addAction(redo);
}

QString suggestedEditedPath(const QString& capturedPath, const QString& displayName) {
    if (capturedPath.isEmpty()) {
        QString base = displayName;
        base.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9_-]+")), QStringLiteral("-"));
        return QDir::home().filePath(base.toLower() + QStringLiteral("-edited.bvh"));
    }
    const QFileInfo info(capturedPath);
    return info.dir().filePath(info.completeBaseName() + QStringLiteral("-edited.bvh"));
}

bool saveEditedMotionAs(MainWindow& window) {
    Document& doc = window.document();
    if (!doc.hasContent()) return false;
    const QString suggestion = doc.savedPath().isEmpty() ? suggestedEditedPath(doc.filePath(), doc.displayName())
                                                         : doc.savedPath();
    QString path = QFileDialog::getSaveFileName(&window, QObject::tr("Save edited motion as"), suggestion,
                                                QObject::tr("BVH motion (*.bvh)"));
    if (path.isEmpty()) return false;
    if (!path.endsWith(QStringLiteral(".bvh"), Qt::CaseInsensitive)) path += QStringLiteral(".bvh");
    if (!doc.filePath().isEmpty() && QFileInfo(path) == QFileInfo(doc.filePath())) {
        const auto answer = QMessageBox::warning(
            &window, QObject::tr("Replace the captured file?"),
            QObject::tr("%1 is the captured file. Replacing it loses the measured data; the edits are "
                        "normally saved to a new file.").arg(path),
            QMessageBox::Save | QMessageBox::Cancel, QMessageBox::Cancel);
        if (answer != QMessageBox::Save) return false;
    }
    return window.saveEditedMotion(path);
}

bool confirmDiscardEdits(MainWindow& window) {
    if (!window.document().isModified()) return true;
    const auto answer = QMessageBox::question(
        &window, QObject::tr("Unsaved edits"),
        QObject::tr("The edits of %1 are not saved. Save the edited motion first?").arg(window.document().displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel) return false;
    if (answer == QMessageBox::Save) return saveEditedMotionAs(window);
    return true;
}

}  // namespace kinema::ui
