#include "ui/app/RecentFiles.h"

#include <QFileInfo>
#include <QSettings>

namespace kinema::ui {

RecentFiles::RecentFiles(QMenu* menu, QObject* parent) : QObject(parent), m_menu(menu) {
    m_files = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    rebuildMenu();
}

void RecentFiles::add(const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    m_files.removeAll(absolute);
    m_files.prepend(absolute);
    while (m_files.size() > kMax) m_files.removeLast();
    QSettings().setValue(QStringLiteral("recentFiles"), m_files);
    rebuildMenu();
    emit changed();
}

void RecentFiles::rebuildMenu() {
    m_menu->clear();
    for (int i = 0; i < m_files.size(); ++i) {
        const QString path = m_files[i];
        QAction* a = m_menu->addAction(QStringLiteral("&%1 %2").arg((i + 1) % 10).arg(QFileInfo(path).fileName()));
        a->setToolTip(path);
        a->setStatusTip(path);
        connect(a, &QAction::triggered, this, [this, path] { emit openRequested(path); });
    }
    m_menu->setEnabled(!m_files.isEmpty());
}

}  // namespace kinema::ui
