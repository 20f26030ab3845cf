#pragma once
// What main() checks before it starts the desktop program on `kinema [FILE]`: that the first word is a
// file (an unknown word is a usage error, a missing file says so) and that there is a display to draw on
// (without one, Qt's xcb plug-in would abort the process with a core dump).

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "app/cli/Cli.h"

namespace kinema::cli {

/// `kinema --screenshot OUT.png [FILE]`: the desktop program draws its first frame into OUT.png and quits.
inline constexpr const char* kScreenshotOption = "--screenshot";

/// True when `arg` is meant as a file name: it has a folder separator or an extension ("walk.bvh").
bool looksLikeFilePath(const std::string& arg);

/// True when Qt will find a display for the desktop program with these arguments (Qt's `-platform X`,
/// $QT_QPA_PLATFORM, $DISPLAY, $WAYLAND_DISPLAY).
bool hasDisplay(const std::vector<std::string>& args);

/// For main() when the first argument is not a command: nullopt when the desktop program may start.
/// Otherwise writes one message on `err` and returns the exit code: kExitUsage (with the list of
/// commands) for a word that is neither a command nor a file, kExitBadInput for a file name that does not
/// exist ("kinema: walk.bvh: no such file") and, with no display, one line naming the commands that work
/// without one. `more` as for runCli. Never throws.
std::optional<int> refuseDesktopStart(const std::vector<std::string>& args, std::ostream& err,
                                      const std::vector<Registrar>& more = {});

}  // namespace kinema::cli
