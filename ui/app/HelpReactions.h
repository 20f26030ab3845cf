#pragma once
// The Help menu: Help ▸ User guide (the bundled guide, README.md and docs/, in a window of its own) and
// Help ▸ About (version, licence, the libraries and their versions, the norm sets' citations). Both are
// reactions (ui/app/Reaction.h), always enabled; where the guide and the norm sets are read from is
// io/ResourcePaths.h's choice.

#include <QDialog>
#include <QString>
#include <QTextBrowser>

#include "ui/app/Reaction.h"

class QMenu;

namespace kinema::ui {

/// The About text as HTML: "Kinema <version>", the licence, a table of libraries (Qt and VTK running and
/// built with, the io libraries), each built-in norm set and gait band set with its citation (and the
/// band's licence), and the resource folder in use. A broken norm file shows its message instead.
QString aboutHtml();

/// Help ▸ About's dialog: the program's icon and aboutHtml() in a scrollable, selectable text.
class AboutDialog : public QDialog {
    Q_OBJECT
public:
    explicit AboutDialog(QWidget* parent);
};

/// The user guide's text: Markdown pages with links between them; pictures wider than the window are
/// shown at the window's width (the screenshots are 1600 pixels wide).
class GuideBrowser : public QTextBrowser {
    Q_OBJECT
public:
    explicit GuideBrowser(QWidget* parent);
    QVariant loadResource(int type, const QUrl& name) override;
};

/// Help ▸ User guide's window: Back and Contents buttons over the guide, opened on `frontPage`
/// (io::userGuidePath(): README.md).
class UserGuideWindow : public QWidget {
    Q_OBJECT
public:
    UserGuideWindow(const QString& frontPage, QWidget* parent);
    GuideBrowser& browser() { return *m_browser; }

private:
    GuideBrowser* m_browser;
};

/// Help ▸ About: opens the AboutDialog.
class AboutReaction : public Reaction {
    Q_OBJECT
public:
    AboutReaction(QAction* action, QWidget* dialogParent);

protected:
    void onTriggered() override;

private:
    QWidget* m_parent;
};

/// Help ▸ User guide (F1): shows the UserGuideWindow (one, raised again when open); when the guide is not
/// where io::userGuidePath() says, a dialog names that path.
class UserGuideReaction : public Reaction {
    Q_OBJECT
public:
    UserGuideReaction(QAction* action, QWidget* window);

protected:
    void onTriggered() override;

private:
    QWidget* m_window;
};

/// Fills the Help menu: User guide, then About Kinema.
void populateHelpMenu(QMenu& menu, QWidget& window);

}  // namespace kinema::ui
