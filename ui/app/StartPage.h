#pragma once
// What the centre of the main window shows while no document is open (after File ▸ Close, or when the
// file the program was started on could not be opened): an Open… button, the recent files as a clickable
// list (ui/app/RecentFiles.h, kept current) and the built-in demo gaits with their one-sentence
// descriptions (io::demoGaits(), the same list as File ▸ Demo gaits). It only asks: the window opens.

#include <QWidget>

class QLabel;
class QListWidget;
class QPushButton;
class QVBoxLayout;

namespace kinema::ui {

class RecentFiles;

class StartPage : public QWidget {
    Q_OBJECT
public:
    /// Lists `recent`'s files (not owned; must outlive this) and the built-in demos.
    explicit StartPage(RecentFiles& recent, QWidget* parent = nullptr);

    /// Says why no document is open ("Could not open walk.bvh.") above the choices; empty: a plain greeting.
    void setMessage(const QString& message);
    QString message() const;

signals:
    /// The Open… button: the window asks for a file as File ▸ Open does.
    void openFileRequested();
    /// A recent file was clicked (its absolute path).
    void openRecentRequested(const QString& path);
    /// A demo's button was clicked (its name: "normal", "stiff-knee", ...).
    void openDemoRequested(const QString& name);

private:
    void showRecentFiles();
    void addDemos(QVBoxLayout& layout);

    RecentFiles& m_recent;
    QLabel* m_message;
    QListWidget* m_recentList;
    QLabel* m_noRecent;
};

}  // namespace kinema::ui
