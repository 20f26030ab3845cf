#include "ui/AnalysisReactions.h"

#include <QAction>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>

#include "io/JointMappingFile.h"
#include "ui/Document.h"

namespace kinema::ui {

void useFrameAsZeroReaction(Document& doc, int frame) {
    if (!doc.hasContent() || frame < 0 || frame >= doc.frameCount()) return;
    AnalysisChoices c = doc.analysisChoices();
    c.referenceFrame = static_cast<std::size_t>(frame);
    doc.setAnalysisChoices(c);
}

void neutralFromMotionReaction(Document& doc) {
    AnalysisChoices c = doc.analysisChoices();
    c.referenceFrame.reset();
    doc.setAnalysisChoices(c);
}

QString chooseJointMapping(Document& doc, const QString& path) {
    if (!doc.hasContent()) return QObject::tr("No motion is open.");
    const std::string file = path.toStdString();
    try {
        core::JointRoleMap probe;
        io::applyJointMappingFile(file, doc.skeleton(), probe);  // the reader's own messages
        QFile in(path);
        if (!in.open(QIODevice::ReadOnly)) return QObject::tr("%1: cannot read the file").arg(path);
        const std::string text = in.readAll().toStdString();
        io::applyJointMappingJson(text, file, doc.skeleton(), probe);  // the text kept is the text checked
        AnalysisChoices c = doc.analysisChoices();
        c.mappingPath = file;
        c.mappingJson = text;
        doc.setAnalysisChoices(c);
        return {};
    } catch (const std::exception& e) {
        return QString::fromStdString(e.what());
    }
}

void loadJointMappingFileReaction(QWidget* parent, Document& doc, const QString& path) {
    const QString error = chooseJointMapping(doc, path);
    if (error.isEmpty()) return;
    QMessageBox box(QMessageBox::Warning, QObject::tr("Joint mapping not loaded"), error, QMessageBox::Ok,
                    parent);
    box.setObjectName(QStringLiteral("mappingErrorDialog"));
    box.setInformativeText(
        QObject::tr("The analysis is unchanged. The format: docs/file-formats.md, \"Joint mapping JSON\"."));
    box.setTextInteractionFlags(Qt::TextSelectableByMouse);
    box.exec();
}

void loadJointMappingReaction(QWidget* parent, Document& doc) {
    if (!doc.hasContent()) return;
    QSettings settings;
    const QString fallback =
        doc.filePath().isEmpty() ? QDir::homePath() : QFileInfo(doc.filePath()).absolutePath();
    const QString dir = settings.value(QStringLiteral("lastMappingDir"), fallback).toString();
    const QString path = QFileDialog::getOpenFileName(parent, QObject::tr("Load joint mapping"), dir,
                                                      QObject::tr("Joint mapping (*.json);;All files (*)"));
    if (path.isEmpty()) return;
    settings.setValue(QStringLiteral("lastMappingDir"), QFileInfo(path).absolutePath());
    loadJointMappingFileReaction(parent, doc, path);
}

void clearJointMappingReaction(Document& doc) {
    AnalysisChoices c = doc.analysisChoices();
    c.mappingPath.clear();
    c.mappingJson.clear();
    doc.setAnalysisChoices(c);
}

void populateAnalysisMenu(QMenu& menu, Document& doc, QWidget* dialogParent,
                          std::function<int()> currentFrame) {
    Document* d = &doc;
    QAction* zero = menu.addAction(QObject::tr("Use current frame as &zero"), &menu,
                                   [d, currentFrame] { useFrameAsZeroReaction(*d, currentFrame()); });
    zero->setObjectName(QStringLiteral("useFrameAsZero"));
    zero->setStatusTip(
        QObject::tr("Every joint reads zero at the frame shown, except the shoulder's elevation "
                    "(kinema analyze --reference-frame N)"));
    QAction* motion = menu.addAction(QObject::tr("&Neutral from the motion"), &menu,
                                     [d] { neutralFromMotionReaction(*d); });
    motion->setObjectName(QStringLiteral("neutralFromMotion"));
    motion->setStatusTip(
        QObject::tr("The default: the zero found from the motion itself (knee and elbow axes from "
                    "the frames where they bend, feet levelled where they stand flat)"));
    menu.addSeparator();
    QAction* load = menu.addAction(QObject::tr("Load joint &mapping…"), &menu,
                                   [d, dialogParent] { loadJointMappingReaction(dialogParent, *d); });
    load->setObjectName(QStringLiteral("loadJointMapping"));
    load->setStatusTip(
        QObject::tr("A JSON file naming which joint is the pelvis, each hip, knee, ... when the "
                    "names do not say (kinema analyze --mapping FILE)"));
    QAction* clear =
        menu.addAction(QObject::tr("&Clear joint mapping"), &menu, [d] { clearJointMappingReaction(*d); });
    clear->setObjectName(QStringLiteral("clearJointMapping"));
    const auto update = [d, zero, motion, load, clear] {
        const bool open = d->hasContent();
        zero->setEnabled(open);
        motion->setEnabled(open && d->analysisChoices().referenceFrame.has_value());
        load->setEnabled(open);
        clear->setEnabled(open && d->analysisChoices().hasMapping());
    };
    QObject::connect(&doc, &Document::contentReset, &menu, update);
    QObject::connect(&doc, &Document::analysisChoicesChanged, &menu, update);
    update();
}

}  // namespace kinema::ui
