#include "app/cli/Cli.h"

#include <CLI/CLI.hpp>

#include "core/Error.h"
#include "core/Version.h"

namespace kinema::cli {
namespace {

void registerAll(CLI::App& app, Commands& commands, const std::vector<Registrar>& more) {
    addInfoCommand(app, commands);
    addPositionsCommand(app, commands);
    addConvertCommand(app, commands);
    addDemoCommand(app, commands);
    addBakeCommand(app, commands);
    addFitCommand(app, commands);
    addAnglesCommand(app, commands);
    addAnalyzeCommand(app, commands);
    addGaitCommand(app, commands);
    addNormsCommand(app, commands);
    addDevicesCommand(app, commands);
    addRecordCommand(app, commands);
    addEmulateCommand(app, commands);
    for (Registrar add : more) add(app, commands);
}

}  // namespace

bool isCliCommand(const std::string& firstArg, const std::vector<Registrar>& more) {
    if (firstArg == "--help" || firstArg == "-h" || firstArg == "--version") return true;
    CLI::App app;
    Commands commands;
    registerAll(app, commands, more);
    for (const auto& [sub, action] : commands.actions)
        if (sub->get_name() == firstArg) return true;
    return false;
}

int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
           const std::vector<Registrar>& more) {
    CLI::App app{"Kinema: clinical joint angles from motion capture (BVH)", "kinema"};
    app.set_version_flag("--version", std::string("kinema ") + core::kVersion);
    app.require_subcommand(1);
    Commands commands;
    registerAll(app, commands, more);
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    try {
        app.parse(reversed);
    } catch (const CLI::CallForHelp& e) {
        out << app.help();
        return kExitOk;
    } catch (const CLI::CallForAllHelp& e) {
        out << app.help("", CLI::AppFormatMode::All);
        return kExitOk;
    } catch (const CLI::CallForVersion& e) {
        out << "kinema " << core::kVersion << "\n";
        return kExitOk;
    } catch (const CLI::ParseError& e) {
        // A --help on a subcommand arrives here with exit code 0 and the help in the app that asked.
        if (e.get_exit_code() == 0) {
            for (const auto& [sub, action] : commands.actions)
                if (sub->parsed()) {
                    out << sub->help();
                    return kExitOk;
                }
            out << app.help();
            return kExitOk;
        }
        err << "kinema: " << e.what() << "\n";
        for (const auto& [sub, action] : commands.actions)
            if (sub->parsed()) {
                err << "Run 'kinema " << sub->get_name() << " --help' for usage.\n";
                return kExitUsage;
            }
        err << "Run 'kinema --help' for the list of commands.\n";
        return kExitUsage;
    }
    for (const auto& [sub, action] : commands.actions) {
        if (!sub->parsed()) continue;
        try {
            return action(out, err);
        } catch (const kinema::Error& e) {
            err << "kinema " << sub->get_name() << ": " << e.what() << "\n";
            return kExitBadInput;
        } catch (const std::exception& e) {
            err << "kinema " << sub->get_name() << ": internal error: " << e.what() << "\n";
            return kExitBadInput;
        }
    }
    err << "kinema: no command given\n";
    return kExitUsage;
}

}  // namespace kinema::cli
