// Kinema's entry point: a command (`kinema info FILE`, ...) runs the command line; anything else
// opens the desktop program (when built) on the given file or on the built-in demo.

#include <iostream>
#include <string>
#include <vector>

#include "app/cli/Cli.h"

#ifdef KINEMA_HAVE_UI
#include <QApplication>

#include "app/render/RenderCommands.h"
#include "ui/app/DesktopApp.h"
#include "ui/scene/SceneView.h"
#endif

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
#ifdef KINEMA_HAVE_UI
    const std::vector<kinema::cli::Registrar> drawing{&kinema::cli::addRenderCommands};
    if (args.empty() || !kinema::cli::isCliCommand(args.front(), drawing)) {
        kinema::ui::useSceneSurfaceFormat();
        QApplication app(argc, argv);
        const QStringList rest = QApplication::arguments().mid(1);
        return kinema::ui::runDesktop(rest.isEmpty() ? QString() : rest.front());
    }
    // A drawing command without a display draws its 3D figures on an Xvfb of its own when it can.
    if (const auto code = kinema::cli::runUnderOwnXvfb(argc, argv)) return *code;
    return kinema::cli::runCli(args, std::cout, std::cerr, drawing);
#else
    return kinema::cli::runCli(args, std::cout, std::cerr);
#endif
}
