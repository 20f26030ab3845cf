#pragma once
// The drawing commands of the command line: `kinema report`, `kinema snapshot`, `kinema animate`. They
// draw with the desktop program's views (the chart, the cycle page, the table, the 3D scene), so they live
// beside app/cli in a library of their own that links the UI; main() registers them (cli::Registrar).

#include <optional>

#include "app/cli/Cli.h"

namespace kinema::cli {

/// Registers report, snapshot and animate.
void addRenderCommands(CLI::App& app, Commands& commands);

// One function per command (app/render/Cmd<Name>.cpp).
void addReportCommand(CLI::App& app, Commands& commands);
void addSnapshotCommand(CLI::App& app, Commands& commands);
void addAnimateCommand(CLI::App& app, Commands& commands);

/// For main(), before any Qt object exists: when `args` run a drawing command, there is no display and
/// `xvfb-run` is installed, runs the same command under its own Xvfb (`xvfb-run -a`) and returns its exit
/// code; nullopt when the command should run here (a display exists, xvfb-run is missing, or this already
/// is the relaunched process).
std::optional<int> runUnderOwnXvfb(int argc, char** argv);

}  // namespace kinema::cli
