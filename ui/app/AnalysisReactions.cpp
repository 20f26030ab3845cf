#include "ui/app/AnalysisReactions.h"

#include <QAction>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>

#include "io/JointMappingFile.h"
#include "ui/document/Document.h"
#include "ui/document/ViewState.h"
#include "ui/panels/JointMappingDialog.h"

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

AnalysisChoiceReaction::AnalysisChoiceReaction(QAction* action, ViewState& viewState, Kind kind, QWidget* dialogParent)
    : Reaction(action), m_viewState(viewState), m_kind(kind), m_dialogParent(dialogParent) {
    updateOn(&viewState.document(), &Document::contentReset);
    updateOn(&viewState.document(), &Document::analysisChoicesChanged);
    updateEnabledState();
}

void AnalysisChoiceReaction::updateEnabledState() {
    const Document& doc = m_viewState.document();
    bool enabled = doc.hasContent();
    if (m_kind == Kind::NeutralFromMotion) enabled = enabled && doc.analysisChoices().referenceFrame.has_value();
    if (m_kind == Kind::ClearJointMapping) enabled = enabled && doc.analysisChoices().hasMapping();
    action()->setEnabled(enabled);
}

void AnalysisChoiceReaction::onTriggered() {
    Document& doc = m_viewState.document();
    switch (m_kind) {
    case Kind::UseFrameAsZero: useFrameAsZeroReaction(doc, m_viewState.frame()); break;
    case Kind::NeutralFromMotion: neutralFromMotionReaction(doc); break;
    case Kind::MapJoints: mapJointsReaction(m_dialogParent, doc); break;
    case Kind::LoadJointMapping: loadJointMappingReaction(m_dialogParent, doc); break;
    case Kind::ClearJointMapping: clearJointMappingReaction(doc); break;
    }
}

void populateAnalysisMenu(QMenu& menu, ViewState& viewState, QWidget* dialogParent) {
    using Kind = AnalysisChoiceReaction::Kind;
    const struct { Kind kind; QString text, name, tip; } items[] = {
        {Kind::UseFrameAsZero, QObject::tr("Use current frame as &zero"), QStringLiteral("useFrameAsZero"),
         QObject::tr("Every joint reads zero at the frame shown, except the shoulder's elevation "
                     "(kinema analyze --reference-frame N)")},
        {Kind::NeutralFromMotion, QObject::tr("&Neutral from the motion"), QStringLiteral("neutralFromMotion"),
         QObject::tr("The default: the zero found from the motion itself (knee and elbow axes from "
                     "the frames where they bend, feet levelled where they stand flat)")},
        {Kind::MapJoints, QObject::tr("Map &joints…"), QStringLiteral("mapJoints"),
         QObject::tr("Choose which joint is the pelvis, each hip, knee, ... from a list; the choice can be "
                     "saved as a joint mapping file")},
        {Kind::LoadJointMapping, QObject::tr("Load joint &mapping…"), QStringLiteral("loadJointMapping"),
         QObject::tr("A JSON file naming which joint is the pelvis, each hip, knee, ... when the "
                     "names do not say (kinema analyze --mapping FILE)")},
        {Kind::ClearJointMapping, QObject::tr("&Clear joint mapping"), QStringLiteral("clearJointMapping"), QString()}};
    for (const auto& item : items) {
        if (item.kind == Kind::MapJoints) menu.addSeparator();
        QAction* a = addReaction<AnalysisChoiceReaction>(&menu, item.text, viewState, item.kind, dialogParent);
        a->setObjectName(item.name);
        a->setStatusTip(item.tip);
    }
}

}  // namespace kinema::ui
