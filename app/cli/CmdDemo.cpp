// kinema demo --list | kinema demo NAME -o OUT.bvh: the built-in demo gaits.

#include <CLI/CLI.hpp>
#include <memory>

#include "app/cli/Cli.h"
#include "app/cli/Translate.h"
#include "io/DemoGaits.h"

namespace kinema::cli {

void addDemoCommand(CLI::App& app, Commands& commands) {
    struct Options {
        bool list = false;
        std::string name, output;
        int cycles = 4;
        double fps = 60.0;
    };
    auto o = std::make_shared<Options>();
    CLI::App* sub = app.add_subcommand("demo", "List the built-in demo gaits, or bake one to a BVH file");
    sub->add_flag("--list", o->list, "List the demos with their descriptions");
    sub->add_option("NAME", o->name, "Demo to bake (see --list)");
    sub->add_option("-o,--output", o->output, "BVH file to write (atomically)");
    sub->add_option("--cycles", o->cycles, "Number of gait cycles")->check(CLI::Range(1, 1000));
    sub->add_option("--fps", o->fps, "Frame rate of the baked motion")->check(CLI::Range(1.0, 1000.0));
    commands.actions.emplace_back(sub, [o, sub](std::ostream& out, std::ostream& err) {
        if (o->list || o->name.empty()) {
            for (const io::DemoGaitInfo& d : io::demoGaits()) out << d.name << "\t" << d.title << ": " << d.description << "\n";
            return kExitOk;
        }
        if (o->output.empty()) {
            err << "kinema demo: " << translate("kinema::cli", "-o OUT.bvh is required to bake a demo")
                << "\n"
                << sub->help();
            return kExitUsage;
        }
        const io::BvhDocument doc = io::bakeDemoGait(o->name, o->cycles, o->fps);
        io::writeBvhFile(o->output, doc.skeleton, doc.motion);
        out << format(translate("kinema::cli", "wrote %1: %2 frames of \"%3\""),
                      {o->output, std::to_string(doc.motion.frameCount()), o->name})
            << "\n";
        return kExitOk;
    });
}

}  // namespace kinema::cli
