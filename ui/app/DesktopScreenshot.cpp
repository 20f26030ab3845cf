#include "ui/app/DesktopScreenshot.h"

#include <QApplication>
#include <QPixmap>
#include <QTimer>
#include <cstdio>

#include "ui/app/MainWindow.h"
#include "ui/document/Document.h"

namespace kinema::ui {
namespace {

/// How often the window is looked at; the check is cheap and loading takes seconds.
constexpr int kCheckMilliseconds = 50;
constexpr int kExitFailed = 1;

void fail(const QString& message) {
    std::fprintf(stderr, "kinema: %s\n", message.toLocal8Bit().constData());
    QCoreApplication::exit(kExitFailed);
}

}  // namespace

void screenshotFirstFrameAndQuit(MainWindow& window, const QString& png) {
    auto* timer = new QTimer(&window);
    timer->setInterval(kCheckMilliseconds);
    QObject::connect(timer, &QTimer::timeout, &window, [&window, timer, png] {
        if (!window.lastError().isEmpty()) {
            timer->stop();
            fail(window.lastError());
            return;
        }
        if (!window.document().hasContent() || window.isBusy()) return;
        timer->stop();
        // grab() paints the whole window now, the 3D view's OpenGL frame included.
        if (!window.grab().save(png)) {
            fail(QStringLiteral("cannot write the screenshot %1").arg(png));
            return;
        }
        std::printf("kinema: first frame of %s (%d frames) written to %s\n",
                    window.document().displayName().toLocal8Bit().constData(), window.document().frameCount(),
                    png.toLocal8Bit().constData());
        std::fflush(stdout);
        QCoreApplication::exit(0);
    });
    timer->start();
}

}  // namespace kinema::ui
