// kinema bake SET.cset [--skeleton FILE.bvh] -o OUT.bvh [--cycles N] [--fps F] [--cycle-seconds S]
// [--base rest|motion] [--walk] [--mapping FILE]: curves -> BVH channels (docs/curves.md, "Baking").

#include <CLI/CLI.hpp>
#include <memory>

#include "app/cli/Cli.h"
#include "app/cli/Translate.h"
#include "core/CurveBake.h"
#include "core/DefaultSkeleton.h"
#include "core/Error.h"
#include "io/Bvh.h"
#include "io/CurveSetFile.h"
#include "io/DemoGaits.h"
#include "io/JointMappingFile.h"

namespace kinema::cli {

void addBakeCommand(CLI::App& app, Commands& commands) {
    struct Options {
        std::string set, skeleton, output, base, mapping;
        int cycles = 4;
        double fps = 0.0, cycleSeconds = 0.0;
        bool walk = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* sub =
        app.add_subcommand("bake", "Bake a curve set's clinical angles into a skeleton's channels (BVH)");
    sub->add_option("SET", o->set, "Curve set (.cset)")->required();
    sub->add_option("--skeleton", o->skeleton,
                    "BVH file whose skeleton (and motion, with --base motion) is used; default: Kinema's "
                    "default skeleton");
    sub->add_option("-o,--output", o->output, "BVH file to write (atomically)")->required();
    sub->add_option("--cycles", o->cycles, "Gait cycles to bake (gait-cycle sets, rest base)")
        ->check(CLI::Range(1, 100000));
    sub->add_option("--fps", o->fps, "Frame rate (default 60, or the base motion's)")
        ->check(CLI::Range(1.0, 1000.0));
    sub->add_option("--cycle-seconds", o->cycleSeconds,
                    "Duration of one gait cycle (default: the set's cycleSeconds, else 1.1)")
        ->check(CLI::Range(0.05, 100.0));
    sub->add_option("--base", o->base,
                    "Where undriven channels come from: rest (the rest pose) or motion (the --skeleton "
                    "file's motion); default motion for clip sets with --skeleton, else rest")
        ->check(CLI::IsMember({"rest", "motion"}));
    sub->add_flag("--walk", o->walk,
                  "Move the root forward and keep the feet on the floor (in-place gait -> walking)");
    sub->add_option("--mapping", o->mapping, "Joint mapping JSON overriding the roles found from names");
    commands.actions.emplace_back(sub, [o](std::ostream& out, std::ostream& err) {
        std::vector<std::string> warnings;
        const core::CurveSet set = io::readCurveSet(o->set, &warnings);
        io::BvhDocument doc;
        if (o->skeleton.empty()) {
            doc.skeleton = core::makeDefaultSkeleton();
        } else {
            doc = io::readBvhFile(o->skeleton);
            for (const std::string& w : doc.warnings) warnings.push_back(w);
        }
        for (const std::string& w : warnings) err << translate("kinema::cli", "warning: ") << w << "\n";
        const bool clip = set.timeBase() == core::TimeBase::ClipSeconds;
        const std::string base =
            !o->base.empty() ? o->base : (clip && !o->skeleton.empty() ? "motion" : "rest");
        if (base == "motion" && o->skeleton.empty())
            throw Error(translate("kinema::cli", "--base motion needs --skeleton FILE.bvh"));
        if (base == "motion" && doc.motion.frameCount() == 0)
            throw Error(
                format(translate("kinema::cli", "%1 has no motion frames to use as a base"), {o->skeleton}));
        if (base == "motion" && o->fps > 0.0)
            throw Error(translate("kinema::cli",
                                  "--fps cannot change the frame rate of a base motion (use --base rest)"));

        core::JointRoleMap roles = core::findJointRoles(doc.skeleton);
        if (!o->mapping.empty()) io::applyJointMappingFile(o->mapping, doc.skeleton, roles);
        const core::SegmentCalibration cal = core::calibrateSegments(doc.skeleton, roles);
        for (const std::string& m : cal.messages) err << translate("kinema::cli", "warning: ") << m << "\n";
        core::BakeOptions options;
        options.cycles = o->cycles;
        if (o->fps > 0.0) options.frameRate = o->fps;
        options.cycleSeconds = o->cycleSeconds > 0.0
                                   ? o->cycleSeconds
                                   : io::cycleSecondsOf(set).value_or(io::kDefaultCycleSeconds);
        const core::CurveBaker baker(doc.skeleton, cal, set, options,
                                     base == "motion" ? &doc.motion : nullptr);
        for (const std::string& m : baker.messages()) err << translate("kinema::cli", "warning: ") << m << "\n";
        core::Motion motion = baker.motion();
        double speed = 0.0;
        if (o->walk) speed = core::applyWalkingRoot(doc.skeleton, cal, motion);
        io::writeBvhFile(o->output, doc.skeleton, motion);
        // The base is an option's word (rest, motion); the gait cycle's length only for a gait-cycle set.
        const std::string frames = std::to_string(motion.frameCount()),
                          fps = numberText(1.0 / motion.frameTimeSeconds()),
                          curves = std::to_string(set.curves().size()),
                          cycle = numberText(options.cycleSeconds), walking = numberText(speed);
        if (clip && !o->walk)
            out << format(translate("kinema::cli", "wrote %1: %2 frames at %3 fps, %4 curves, base %5"),
                          {o->output, frames, fps, curves, base});
        else if (clip)
            out << format(
                translate("kinema::cli",
                          "wrote %1: %2 frames at %3 fps, %4 curves, base %5, walking at %6 units/s"),
                {o->output, frames, fps, curves, base, walking});
        else if (!o->walk)
            out << format(
                translate("kinema::cli", "wrote %1: %2 frames at %3 fps, %4 curves, base %5, cycle %6 s"),
                {o->output, frames, fps, curves, base, cycle});
        else
            out << format(
                translate(
                    "kinema::cli",
                    "wrote %1: %2 frames at %3 fps, %4 curves, base %5, cycle %6 s, walking at %7 units/s"),
                {o->output, frames, fps, curves, base, cycle, walking});
        out << "\n";
        return kExitOk;
    });
}

}  // namespace kinema::cli
