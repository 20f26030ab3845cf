#pragma once
// The Suit menu (ui/acquisition): show the Acquisition panel, connect or disconnect the chosen suit,
// calibrate, reset the heading, record and stop. Each is the panel's own button, so the menu, the keyboard
// and the panel do one thing.

class QMenu;

namespace kinema::ui {

class MainWindow;

/// Fills the Suit menu.
void populateSuitMenu(QMenu& menu, MainWindow& window);

}  // namespace kinema::ui
