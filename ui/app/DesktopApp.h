#pragma once
// Starts the desktop program: the main window on a file or on the built-in demo gait.

#include <QString>

namespace kinema::ui {

/// Shows the main window and runs the event loop (a QApplication must exist). `file` empty: the
/// normal demo gait. `screenshot` not empty: writes the window to that PNG once the first frame shows,
/// then quits (ui/app/DesktopScreenshot.h). Returns the exit code.
int runDesktop(const QString& file, const QString& screenshot = QString());

}  // namespace kinema::ui
