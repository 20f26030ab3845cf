#include "ui/app/DesktopApp.h"

#include <QApplication>

#include "core/Version.h"
#include "ui/app/DesktopScreenshot.h"
#include "ui/app/MainWindow.h"

namespace kinema::ui {

int runDesktop(const QString& file, const QString& screenshot) {
    QCoreApplication::setOrganizationName(QStringLiteral("Kinema"));
    QCoreApplication::setApplicationName(QStringLiteral("Kinema"));
    QCoreApplication::setApplicationVersion(QString::fromLatin1(core::kVersion));
    // The menu entry's name (packaging/io.github.kinema.Kinema.desktop): desktops match the window to it.
    QGuiApplication::setDesktopFileName(QStringLiteral("io.github.kinema.Kinema"));
    MainWindow window;
    window.show();
    if (file.isEmpty()) window.openDemo(QStringLiteral("normal"));
    else window.openFile(file);
    if (!screenshot.isEmpty()) screenshotFirstFrameAndQuit(window, screenshot);
    return QApplication::exec();
}

}  // namespace kinema::ui
