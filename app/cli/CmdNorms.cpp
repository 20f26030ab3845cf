// kinema norms --list | --show NAME|FILE: the range-of-motion norm sets.

#include <CLI/CLI.hpp>
#include <memory>

#include "app/cli/Cli.h"
#include "app/cli/Translate.h"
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
        if (!o->list) throw Error(translate("kinema::cli", "give --list or --show NAME"));
        // id, name, what the set holds, citation.
        for (const core::NormSet& n : io::builtInNormSets())
            out << padded(n.id, 10) << " " << padded(n.name, 28) << " "
                << format(translate("kinema::cli", "tolerance %1 deg"), {printed("%.1f", n.zeroToleranceDeg)})
                << "  " << n.citation << "\n";
        for (const core::NormSet& n : io::builtInGaitNormSets())
            out << padded(n.id, 10) << " " << padded(n.name, 28) << " "
                << translate("kinema::cli", "gait band: mean +- 2 SD per % of the cycle") << "  "
                << n.citation << "\n";
        return kExitOk;
    });
}

}  // namespace kinema::cli
