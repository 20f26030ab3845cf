#include "app/cli/DesktopStart.h"

#include <cstdlib>
#include <filesystem>
#include <set>

#include "app/cli/Translate.h"
#include "core/Escape.h"

namespace kinema::cli {
namespace {

/// Qt's own options that take a value (QGuiApplication and QApplication read them from the command line):
/// their value is not the file to open.
const std::set<std::string>& qtOptionsWithValue() {
    static const std::set<std::string> options{"-platform", "-platformpluginpath", "-platformtheme", "-plugin",
                                               "-qwindowgeometry", "-geometry", "-qwindowicon", "-icon",
                                               "-qwindowtitle", "-title", "-display", "-style", "-stylesheet",
                                               "-session", "-name"};
    return options;
}

bool isSet(const char* variable) {
    const char* value = std::getenv(variable);
    return value != nullptr && *value != '\0';
}

/// The platform plug-in Qt will load: `-platform X` on the command line, else $QT_QPA_PLATFORM, else the
/// default (xcb or wayland, chosen by Qt from the session).
std::string platformOf(const std::vector<std::string>& args) {
    for (std::size_t i = 0; i + 1 < args.size(); ++i)
        if (args[i] == "-platform") return args[i + 1];
    const char* env = std::getenv("QT_QPA_PLATFORM");
    return env != nullptr ? std::string(env) : std::string();
}

std::string commandNames(const std::vector<Registrar>& more) {
    std::string names;
    for (const auto& [name, description] : commandList(more)) names += (names.empty() ? "" : ", ") + name;
    return names;
}

}  // namespace

bool looksLikeFilePath(const std::string& arg) {
    if (arg.find('/') != std::string::npos || arg.find('\\') != std::string::npos) return true;
    const std::size_t dot = arg.rfind('.');
    return dot != std::string::npos && dot > 0 && dot + 1 < arg.size();
}

bool hasDisplay(const std::vector<std::string>& args) {
    const std::string platform = platformOf(args);
    if (platform.rfind("xcb", 0) == 0) return isSet("DISPLAY");
    if (platform.rfind("wayland", 0) == 0) return isSet("WAYLAND_DISPLAY");
    if (!platform.empty()) return true;  // offscreen, vnc, eglfs, ...: Qt needs no X server for those
    return isSet("DISPLAY") || isSet("WAYLAND_DISPLAY");
}

std::optional<int> refuseDesktopStart(const std::vector<std::string>& args, std::ostream& err,
                                      const std::vector<Registrar>& more) {
    // The file to open: the first argument that is neither an option of ours (--screenshot OUT.png) nor Qt's.
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == kScreenshotOption || qtOptionsWithValue().count(a) > 0) {
            ++i;
            continue;
        }
        if (!a.empty() && a.front() == '-') continue;  // Qt's other options (-reverse, -sync, ...)
        std::error_code ec;
        if (std::filesystem::exists(a, ec)) break;
        if (looksLikeFilePath(a)) {
            err << "kinema: " << format(translate("kinema::cli", "%1: no such file"), {core::printableBytes(a)}) << "\n";
            return kExitBadInput;
        }
        err << "kinema: "
            << format(translate("kinema::cli", "'%1' is neither a command nor a file."), {core::printableBytes(a)}) << "\n"
            << translate("kinema::cli", "Commands:") << "\n";
        for (const auto& [name, description] : commandList(more)) err << "  " << padded(name, 12) << description << "\n";
        err << translate("kinema::cli", "Run 'kinema FILE.bvh' to open a capture in the desktop program, "
                                        "'kinema COMMAND --help' for a command's options.")
            << "\n";
        return kExitUsage;
    }
    if (!hasDisplay(args)) {
        err << "kinema: "
            << format(translate("kinema::cli", "no display (DISPLAY is not set), so the desktop program cannot "
                                               "start; these commands work without one: %1."),
                      {commandNames(more)})
            << "\n";
        return kExitBadInput;
    }
    return std::nullopt;
}

}  // namespace kinema::cli
