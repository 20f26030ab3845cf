// Kinema's entry point: a command (`kinema info FILE`, ...) runs the command line; anything else
// opens the desktop program (when built) on the given file or on the built-in demo (`--screenshot OUT.png`
// first: draws the first frame into OUT.png and quits). A word that is neither a command nor a file, a
// missing file and a missing display are refused before Qt starts (app/cli/DesktopStart.h).

#include <iostream>
#include <string>
#include <vector>

#include "app/cli/Cli.h"
#include "app/cli/DesktopStart.h"

#ifdef KINEMA_HAVE_UI
#include <QApplication>

#include "app/render/RenderCommands.h"
#include "core/Translate.h"
#include "ui/app/DesktopApp.h"
#include "ui/document/Language.h"
#include "ui/scene/SceneView.h"
#endif

#ifdef KINEMA_HAVE_UI
namespace {

/// core's look-up (core/Translate.h) for the messages of core, io and the command line: the program's
/// translation, loaded on first use.
std::string translateText(const char* context, const char* text, const char* disambiguation, int n) {
    return kinema::ui::programTranslations().translate(context, text, disambiguation, n).toStdString();
}

}  // namespace
#endif

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
#ifdef KINEMA_HAVE_UI
    const std::vector<kinema::cli::Registrar> drawing{&kinema::cli::addRenderCommands};
    kinema::core::setTranslateHook(&translateText);  // messages in the user's language; csv/json stay as they are
    if (args.empty() || !kinema::cli::isCliCommand(args.front(), drawing)) {
        if (const auto code = kinema::cli::refuseDesktopStart(args, std::cerr, drawing)) return *code;
        kinema::ui::useSceneSurfaceFormat();
        QApplication app(argc, argv);
        kinema::ui::installProgramTranslations();  // the Settings' language, else the system's
        QStringList rest = QApplication::arguments().mid(1);
        // `kinema --screenshot OUT.png [FILE]`: draw the first frame into OUT.png and quit (the install test).
        QString screenshot;
        if (rest.size() >= 2 && rest.front() == QLatin1String(kinema::cli::kScreenshotOption)) {
            screenshot = rest.at(1);
            rest = rest.mid(2);
        }
        return kinema::ui::runDesktop(rest.isEmpty() ? QString() : rest.front(), screenshot);
    }
    // A drawing command without a display draws its 3D figures on an Xvfb of its own when it can.
    if (const auto code = kinema::cli::runUnderOwnXvfb(argc, argv)) return *code;
    return kinema::cli::runCli(args, std::cout, std::cerr, drawing);
#else
    return kinema::cli::runCli(args, std::cout, std::cerr);
#endif
}
