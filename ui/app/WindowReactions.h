#pragma once
// The window's own View menu entries (ui/app/Reaction.h): View ▸ Reset layout (the default docks and
// their sizes), View ▸ Presentation (for a classroom projector: the docks collapsed to the 3D view and
// the timeline, larger text, thicker lines and caption, the chart's large text; leaving it restores what
// was there exactly) and View ▸ Full screen (F11). Also the geometry maths that keeps a remembered window
// within the screen it opens on.

#include <QByteArray>
#include <QFont>
#include <QRect>

#include "ui/app/Reaction.h"

class QMenu;

namespace kinema::ui {

class MainWindow;

/// `window` (a frame geometry, logical pixels) shrunk to at most `available`'s size and moved so that it
/// lies within `available` (a screen's available geometry). An empty `available` leaves it as it is.
QRect fittedGeometry(const QRect& window, const QRect& available);

/// How much larger presentation mode makes the application's text.
inline constexpr double kPresentationFontScale = 1.5;
/// How much thicker presentation mode draws the 3D view's lines, points and caption.
inline constexpr double kPresentationPixelScale = 2.0;

/// View ▸ Presentation (F5): checkable. On: remembers the docks, toolbars, application font, the chart's
/// large text and the 3D view's line scale, then hides every dock, scales the font by
/// kPresentationFontScale, draws the view's lines and caption kPresentationPixelScale thicker and turns
/// the chart's large text on. Off: puts all of it back as it was. Always enabled.
class PresentationReaction : public Reaction {
    Q_OBJECT
public:
    PresentationReaction(QAction* action, MainWindow& window);
    void updateEnabledState() override;
    bool isOn() const { return m_on; }

protected:
    void onTriggered() override;

private:
    void enter();
    void leave();

    MainWindow& m_window;
    bool m_on = false;
    QByteArray m_state;     ///< the window's dock and toolbar state before
    QFont m_font;           ///< the application font before
    bool m_chartLarge = false;
    double m_pixelScale = 1.0;  ///< the 3D view's pixel scale before
};

/// View ▸ Full screen (F11): checkable, checked while the window is full screen; leaving restores the
/// window as it was (maximised or not). Always enabled.
class FullScreenReaction : public Reaction {
    Q_OBJECT
public:
    FullScreenReaction(QAction* action, MainWindow& window);
    void updateEnabledState() override;

protected:
    void onTriggered() override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    MainWindow& m_window;
    bool m_wasMaximised = false;
};

/// Adds Reset layout, Presentation and Full screen to `menu` (View).
void populateWindowMenu(QMenu& menu, MainWindow& window);

}  // namespace kinema::ui
