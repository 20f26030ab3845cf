// kinema convert IN.bvh -o OUT.bvh: read and write back.

#include <CLI/CLI.hpp>
#include <memory>

#include "app/cli/Cli.h"
#include "app/cli/Translate.h"
#include "io/Bvh.h"

namespace kinema::cli {

void addConvertCommand(CLI::App& app, Commands& commands) {
    struct Options {
        std::string input, output;
    };
    auto o = std::make_shared<Options>();
    CLI::App* sub = app.add_subcommand("convert", "Read a BVH file and write it back (names, channel orders and values kept)");
    sub->add_option("IN", o->input, "BVH file to read")->required();
    sub->add_option("-o,--output", o->output, "BVH file to write (written atomically)")->required();
    commands.actions.emplace_back(sub, [o](std::ostream& out, std::ostream& err) {
        const io::BvhDocument doc = io::readBvhFile(o->input);
        for (const std::string& w : doc.warnings) err << translate("kinema::cli", "warning: ") << w << "\n";
        io::writeBvhFile(o->output, doc.skeleton, doc.motion);
        out << format(translate("kinema::cli", "wrote %1: %2 joints, %3 frames"),
                      {o->output, std::to_string(doc.skeleton.realJointCount()),
                       std::to_string(doc.motion.frameCount())})
            << "\n";
        return kExitOk;
    });
}

}  // namespace kinema::cli
