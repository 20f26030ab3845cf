#pragma once
// The command-line face of Kinema: `kinema <command> [options]`. Exit codes: 0 success, 1 bad input
// (message on stderr), 2 usage error.

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace kinema::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitUsage = 2;

/// What a command does once its options are parsed; returns the exit code. May throw kinema::Error
/// (reported as bad input, exit 1).
using Action = std::function<int(std::ostream& out, std::ostream& err)>;

/// The commands registered so far: each add*Command below creates a subcommand and its action.
struct Commands {
    std::vector<std::pair<CLI::App*, Action>> actions;
};

/// Adds commands defined outside this library (the drawing commands of app/render, which need the
/// desktop program's views): main() passes them when the program is built with its UI.
using Registrar = void (*)(CLI::App& app, Commands& commands);

/// Runs one command; args excludes the program name. Never throws.
int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
           const std::vector<Registrar>& more = {});

/// True when `firstArg` names a command of the command line (so main() should not start the GUI).
bool isCliCommand(const std::string& firstArg, const std::vector<Registrar>& more = {});

/// Every command's name and one-line description, in the order of `kinema --help`.
std::vector<std::pair<std::string, std::string>> commandList(const std::vector<Registrar>& more = {});

// One function per command (app/cli/Cmd<Name>.cpp).
void addInfoCommand(CLI::App& app, Commands& commands);
void addPositionsCommand(CLI::App& app, Commands& commands);
void addConvertCommand(CLI::App& app, Commands& commands);
void addDemoCommand(CLI::App& app, Commands& commands);
void addBakeCommand(CLI::App& app, Commands& commands);
void addFitCommand(CLI::App& app, Commands& commands);
void addAnglesCommand(CLI::App& app, Commands& commands);
void addAnalyzeCommand(CLI::App& app, Commands& commands);
void addNormsCommand(CLI::App& app, Commands& commands);
void addGaitCommand(CLI::App& app, Commands& commands);
void addDevicesCommand(CLI::App& app, Commands& commands);
void addRecordCommand(CLI::App& app, Commands& commands);
void addEmulateCommand(CLI::App& app, Commands& commands);

}  // namespace kinema::cli
