#pragma once
// The recent-files list, kept in QSettings ("recentFiles"), newest first, at most kMax entries.

#include <QMenu>
#include <QObject>
#include <QStringList>

namespace kinema::ui {

class RecentFiles : public QObject {
    Q_OBJECT
public:
    static constexpr int kMax = 10;
    explicit RecentFiles(QMenu* menu, QObject* parent = nullptr);
    /// Moves `path` to the front and saves the list.
    void add(const QString& path);
    QStringList files() const { return m_files; }

signals:
    void openRequested(const QString& path);
    /// The list changed (a file was added or moved to the front).
    void changed();

private:
    void rebuildMenu();
    QMenu* m_menu;
    QStringList m_files;
};

}  // namespace kinema::ui
