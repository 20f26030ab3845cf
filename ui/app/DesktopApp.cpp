#include "ui/app/DesktopApp.h"

#include <QApplication>

#include "core/Version.h"
#include "ui/app/MainWindow.h"

namespace kinema::ui {

int runDesktop(const QString& file) {
    QCoreApplication::setOrganizationName(QStringLiteral("Kinema"));
    QCoreApplication::setApplicationName(QStringLiteral("Kinema"));
    QCoreApplication::setApplicationVersion(QString::fromLatin1(core::kVersion));
    MainWindow window;
    window.show();
    if (file.isEmpty()) window.openDemo(QStringLiteral("normal"));
    else window.openFile(file);
    return QApplication::exec();
}

}  // namespace kinema::ui
