#include "app/cli/Cli.h"

#include <string_view>

#include <CLI/CLI.hpp>

#include "app/cli/Translate.h"
#include "core/Error.h"
#include "core/Version.h"
#include "io/ResourcePaths.h"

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

/// `kinema --version`: the version, then where the built-in data is read from and which rule found it
/// (io/ResourcePaths.h), so that an installed or relocated copy can be checked.
std::string versionText() {
    const io::ResourceLocation where = io::resourceLocation();
    return std::string("kinema ") + core::kVersion + "\nResources: " + where.dir.string() + " (" +
           std::string(io::toString(where.origin)) + ")\n";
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

std::vector<std::pair<std::string, std::string>> commandList(const std::vector<Registrar>& more) {
    CLI::App app;
    Commands commands;
    registerAll(app, commands, more);
    std::vector<std::pair<std::string, std::string>> list;
    for (const auto& [sub, action] : commands.actions) list.emplace_back(sub->get_name(), sub->get_description());
    return list;
}

namespace {

/// CLI11's message of a usage error in the user's language: its common sentences are looked up with CLI11's
/// own English as the pattern (so English stays CLI11's text); others stay as CLI11 wrote them.
std::string shownParseError(const std::string& what) {
    const auto startsWith = [&](std::string_view prefix) { return what.compare(0, prefix.size(), prefix) == 0; };
    const auto endsWith = [&](std::string_view suffix) {
        return what.size() >= suffix.size() && what.compare(what.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    const auto rest = [&](std::string_view prefix) { return what.substr(prefix.size()); };
    constexpr std::string_view kOneExtra = "The following argument was not expected: ";
    constexpr std::string_view kExtras = "The following arguments were not expected: ";
    constexpr std::string_view kRequired = " is required";
    constexpr std::string_view kConvert = "Could not convert: ";
    constexpr std::string_view kNoFile = "File does not exist: ";
    if (startsWith(kOneExtra))
        return format(translate("kinema::cli", "The following argument was not expected: %1"), {rest(kOneExtra)});
    if (startsWith(kExtras))
        return format(translate("kinema::cli", "The following arguments were not expected: %1"), {rest(kExtras)});
    if (startsWith(kConvert)) return format(translate("kinema::cli", "Could not convert: %1"), {rest(kConvert)});
    if (startsWith(kNoFile)) return format(translate("kinema::cli", "File does not exist: %1"), {rest(kNoFile)});
    if (what == "A subcommand is required") return translate("kinema::cli", "A subcommand is required");
    if (endsWith(kRequired) && what.find(' ') == what.size() - kRequired.size())
        return format(translate("kinema::cli", "%1 is required"), {what.substr(0, what.size() - kRequired.size())});
    // "--cycles: Value abc not in range 1 to 1000"
    const std::size_t value = what.find(": Value ");
    const std::size_t range = what.find(" not in range ");
    const std::size_t to = range == std::string::npos ? range : what.find(" to ", range + 14);
    if (value != std::string::npos && range != std::string::npos && to != std::string::npos && value < range)
        return format(translate("kinema::cli", "%1: Value %2 not in range %3 to %4"),
                      {what.substr(0, value), what.substr(value + 8, range - value - 8),
                       what.substr(range + 14, to - range - 14), what.substr(to + 4)});
    // "--norms: 1 required TEXT missing"
    const std::size_t colon = what.find(": ");
    if (colon != std::string::npos && endsWith(" missing")) {
        const std::string detail = what.substr(colon + 2, what.size() - colon - 2 - 8);
        const std::size_t required = detail.find(" required ");
        if (required != std::string::npos)
            return format(translate("kinema::cli", "%1: %2 required %3 missing"),
                          {what.substr(0, colon), detail.substr(0, required), detail.substr(required + 10)});
    }
    return what;
}

}  // namespace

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
        out << versionText();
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
        err << "kinema: " << core::printableBytes(shownParseError(e.what()), core::LineBreaks::Keep) << "\n";
        for (const auto& [sub, action] : commands.actions)
            if (sub->parsed()) {
                err << format(translate("kinema::cli", "Run 'kinema %1 --help' for usage."), {sub->get_name()}) << "\n";
                return kExitUsage;
            }
        err << translate("kinema::cli", "Run 'kinema --help' for the list of commands.") << "\n";
        return kExitUsage;
    }
    for (const auto& [sub, action] : commands.actions) {
        if (!sub->parsed()) continue;
        try {
            return action(out, err);
        } catch (const kinema::Error& e) {
            // Bytes of a file quoted in a message never reach the terminal raw (core/Escape.h).
            err << "kinema " << sub->get_name() << ": " << core::printableBytes(e.what(), core::LineBreaks::Keep) << "\n";
            return kExitBadInput;
        } catch (const std::exception& e) {
            err << "kinema " << sub->get_name() << ": "
                << format(translate("kinema::cli", "internal error: %1"),
                          {core::printableBytes(e.what(), core::LineBreaks::Keep)})
                << "\n";
            return kExitBadInput;
        }
    }
    err << "kinema: " << translate("kinema::cli", "no command given") << "\n";
    return kExitUsage;
}

}  // namespace kinema::cli
