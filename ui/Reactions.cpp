#include "ui/Reactions.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QRegularExpression>
#include <QSettings>

#include "core/Error.h"
#include "ui/Document.h"
#include "ui/MainWindow.h"
#include "ui/SceneView.h"

namespace kinema::ui {

void openFileReaction(MainWindow& window) {
    QSettings settings;
    const QString dir = settings.value(QStringLiteral("lastOpenDir"), QDir::homePath()).toString();
    const QString path = QFileDialog::getOpenFileName(&window, QObject::tr("Open motion"), dir,
                                                      QObject::tr("BVH motion (*.bvh);;All files (*)"));
    if (path.isEmpty()) return;
    settings.setValue(QStringLiteral("lastOpenDir"), QFileInfo(path).absolutePath());
    if (!confirmDiscardEditsReaction(window)) return;
    window.openFile(path);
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

bool saveEditedMotionAsReaction(MainWindow& window) {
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

void loadBodyPartReaction(MainWindow& window) {
    const int joint = window.selectedJoint();
    if (joint < 0) {
        QMessageBox::information(&window, QObject::tr("Load body part"),
                                 QObject::tr("Select a joint first: the part is attached to the segment that starts at it."));
        return;
    }
    const QString path = QFileDialog::getOpenFileName(&window, QObject::tr("Load body part"), QDir::homePath(),
                                                      QObject::tr("Meshes (*.obj *.stl *.3ds);;All files (*)"));
    if (path.isEmpty()) return;
    try {
        window.sceneView().scene().loadMeshPart(joint, path.toStdString());
        window.setBodyModel(BodyModel::Mesh);
    } catch (const std::exception& e) {
        QMessageBox::critical(&window, QObject::tr("Load body part"), QString::fromStdString(e.what()));
    }
}

bool confirmDiscardEditsReaction(MainWindow& window) {
    if (!window.document().isModified()) return true;
    const auto answer = QMessageBox::question(
        &window, QObject::tr("Unsaved edits"),
        QObject::tr("The edits of %1 are not saved. Save the edited motion first?").arg(window.document().displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel) return false;
    if (answer == QMessageBox::Save) return saveEditedMotionAsReaction(window);
    return true;
}

void aboutReaction(QWidget* parent) {
    QMessageBox::about(parent, QObject::tr("About Kinema"),
                       QObject::tr("<b>Kinema 0.1</b><p>Clinical joint angles from BVH motion capture, compared "
                                   "with range-of-motion norms; edited demo gaits for teaching.</p>"));
}

}  // namespace kinema::ui
