#pragma once
// `kinema --screenshot OUT.png [FILE]`: the desktop program started as a user would, drawn once and closed.
// The install test (tests/install/) runs the installed program this way under Xvfb, and a script can take a
// picture of the window without a window manager or a mouse.

#include <QString>

namespace kinema::ui {

class MainWindow;

/// Watches `window` (checking every few tens of milliseconds): once it shows its first motion (the file or
/// demo loaded and its analysis done) it writes the window's picture to `png` and quits the event loop with
/// 0; when the file cannot be opened or the picture cannot be written it prints the reason on stderr and
/// quits with 1.
void screenshotFirstFrameAndQuit(MainWindow& window, const QString& png);

}  // namespace kinema::ui
