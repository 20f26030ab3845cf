// kinema norms --list | --show NAME|FILE: the range-of-motion norm sets.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "app/cli/Cli.h"
#include "core/Error.h"
#include "io/NormSetFile.h"

namespace kinema::cli {

void addNormsCommand(CLI::App& app, Commands& commands) {
    struct Options {
        bool list = false;
        std::string show;
    };
    auto o = std::make_shared<Options>();
    CLI::App* sub =
        app.add_subcommand("norms", "Norm sets: ranges of motion (norms/) and gait bands (gait/) of the resource folder that kinema --version names");
    sub->add_flag("--list", o->list, "List the built-in norm sets: id, name, citation");
    sub->add_option("--show", o->show,
                    "Print one norm set (id, name or JSON file) as JSON in Kinema's signs");
    commands.actions.emplace_back(sub, [o](std::ostream& out, std::ostream&) {
        if (!o->show.empty()) {
            out << io::normSetToJson(io::loadNormSet(o->show));
            return kExitOk;
        }
        if (!o->list) throw Error("give --list or --show NAME");
        for (const core::NormSet& n : io::builtInNormSets()) {
            char line[256];
            std::snprintf(line, sizeof line, "%-10s %-28s tolerance %.1f deg  ", n.id.c_str(), n.name.c_str(),
                          n.zeroToleranceDeg);
            out << line << n.citation << "\n";
        }
        for (const core::NormSet& n : io::builtInGaitNormSets()) {
            char line[256];
            std::snprintf(line, sizeof line, "%-10s %-28s gait band: mean +- 2 SD per %% of the cycle  ", n.id.c_str(),
                          n.name.c_str());
            out << line << n.citation << "\n";
        }
        return kExitOk;
    });
}

}  // namespace kinema::cli
