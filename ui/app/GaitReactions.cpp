#include "ui/app/GaitReactions.h"

#include <memory>

#include <QApplication>
#include <QClipboard>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QMenu>
#include <QMessageBox>
#include <QUndoStack>
#include <QtConcurrent/QtConcurrentRun>

#include "core/Error.h"
#include "io/GaitBandFile.h"
#include "io/GaitSession.h"
#include "ui/app/Reaction.h"
#include "ui/document/Document.h"
#include "ui/document/GaitModel.h"
#include "ui/document/SetGaitEventsCommand.h"
#include "ui/gait/CycleView.h"

namespace kinema::ui {

namespace {

/// Reads and analyses another session off the UI thread, then hands it to the model.
void compareWithFile(GaitModel& model, const QString& path, QWidget* parent) {
    auto* watcher = new QFutureWatcher<std::shared_ptr<const core::GaitAnalysis>>(parent);
    auto error = std::make_shared<QString>();
    QObject::connect(watcher, &QFutureWatcherBase::finished, parent, [watcher, error, &model, path, parent] {
        watcher->deleteLater();
        const auto result = watcher->result();
        if (!result) {
            QMessageBox::critical(parent, QObject::tr("Could not compare"), *error);
            return;
        }
        model.setComparison(result, QFileInfo(path).fileName());
    });
    watcher->setFuture(QtConcurrent::run([path, bands = model.bands(), error]() -> std::shared_ptr<const core::GaitAnalysis> {
        try {
            io::GaitSession s = io::loadGaitSession(path.toStdString(), bands.get());
            return std::make_shared<const core::GaitAnalysis>(std::move(s.gait));
        } catch (const std::exception& e) {
            *error = QString::fromStdString(e.what());
            return nullptr;
        }
    }));
}

}  // namespace

void populateGaitMenu(QMenu& menu, GaitModel& model, Document& document, CycleView& cycles, QWidget* parent) {
    auto add = [&](const QString& text, const QKeySequence& key, const QString& tip, std::function<void()> run,
                   std::function<bool()> applies) {
        auto* a = new QAction(text, &menu);
        a->setShortcut(key);
        a->setToolTip(tip);
        a->setStatusTip(tip);
        menu.addAction(a);
        auto* r = new FunctionReaction(a, std::move(run), std::move(applies));
        r->updateWhen(&model, &GaitModel::analysisChanged)
            .updateWhen(&model, &GaitModel::comparisonChanged)
            .updateWhen(&model, &GaitModel::eventsChanged)
            .updateWhen(&document, &Document::contentReset);
        return a;
    };
    const auto hasGait = [&model] { return model.analysis() != nullptr; };
    add(QObject::tr("&Compare with another session…"), QKeySequence(QStringLiteral("Ctrl+Shift+O")),
        QObject::tr("Open another capture of the same patient (before or after therapy) and compare its cycles, "
                    "parameters and scores with this one"),
        [&model, parent] {
            const QString path = QFileDialog::getOpenFileName(parent, QObject::tr("Compare with another session"), QString(),
                                                              QObject::tr("BVH motion (*.bvh);;All files (*)"));
            if (!path.isEmpty()) compareWithFile(model, path, parent);
        },
        hasGait);
    add(QObject::tr("C&lear the comparison"), QKeySequence(), QObject::tr("Show this session alone again"),
        [&model] { model.setComparison(nullptr, QString()); }, [&model] { return model.comparison() != nullptr; });
    menu.addSeparator();
    add(QObject::tr("&Detect events again"), QKeySequence(),
        QObject::tr("Replace the edited gait events by those found from the motion (undoable)"),
        [&model, &document] {
            document.undoStack()->push(new SetGaitEventsCommand(&model, {}, QObject::tr("Detect gait events again"), false));
        },
        [&model] { return model.userEvents(); });
    add(QObject::tr("Load &normal bands…"), QKeySequence(),
        QObject::tr("Compare with a lab's own normative bands (gait band JSON, docs/gait-bands.md)"),
        [&model, parent] {
            const QString path = QFileDialog::getOpenFileName(parent, QObject::tr("Load normal bands"), QString(),
                                                              QObject::tr("Gait bands (*.json);;All files (*)"));
            if (path.isEmpty()) return;
            try {
                model.setBands(std::make_shared<const core::GaitBandSet>(io::readGaitBandSet(path.toStdString())));
            } catch (const std::exception& e) {
                QMessageBox::critical(parent, QObject::tr("Could not load the bands"), QString::fromStdString(e.what()));
            }
        },
        [] { return true; });
    add(QObject::tr("Use the &shipped bands (Schwartz 2008)"), QKeySequence(),
        QObject::tr("Typically developing children at five walking speeds (Schwartz et al. 2008)"),
        [&model, parent] {
            try {
                model.setBands(std::make_shared<const core::GaitBandSet>(io::loadGaitBandSet()));
            } catch (const std::exception& e) {
                QMessageBox::critical(parent, QObject::tr("Could not load the bands"), QString::fromStdString(e.what()));
            }
        },
        [] { return true; });
    menu.addSeparator();
    add(QObject::tr("Copy cycle view as &image"), QKeySequence(), QObject::tr("Put the gait cycle page on the clipboard"),
        [&cycles] { QApplication::clipboard()->setImage(cycles.renderImage(2.0)); }, hasGait);
    add(QObject::tr("&Save cycle view as PNG…"), QKeySequence(), QObject::tr("Save the gait cycle page as a PNG image"),
        [&cycles, parent] {
            const QString path = QFileDialog::getSaveFileName(parent, QObject::tr("Save cycle view"), QStringLiteral("gait-cycles.png"),
                                                              QObject::tr("PNG image (*.png)"));
            if (path.isEmpty()) return;
            if (!cycles.renderImage(2.0).save(path, "PNG"))
                QMessageBox::critical(parent, QObject::tr("Could not save"), QObject::tr("Could not write %1").arg(path));
        },
        hasGait);
}

}  // namespace kinema::ui
