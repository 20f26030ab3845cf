// kinema fit FILE.bvh -o SET.cset [--tolerance DEG] [--joints hip,knee_left_flexion,...] [--frames A:B |
// --cycle A:B] [--mapping FILE] [--reference-frame N]: clinical angles -> few-key curves (docs/curves.md).

#include <CLI/CLI.hpp>
#include <charconv>
#include <memory>

#include "app/cli/Cli.h"
#include "app/cli/Translate.h"
#include "app/cli/FrameSelection.h"
#include "core/ClinicalAngles.h"
#include "core/Error.h"
#include "core/MotionFit.h"
#include "io/Bvh.h"
#include "io/CurveSetFile.h"
#include "io/JointMappingFile.h"

namespace kinema::cli {
namespace {

/// Angle columns named by a comma list of joints ("knee") or column names ("knee_left_flexion").
std::vector<int> parseColumns(const std::string& list) {
    std::vector<int> columns;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        const std::string name = list.substr(start, comma - start);
        start = comma + 1;
        if (name.empty()) continue;
        bool found = false;
        for (int c = 0; c < core::kAngleColumnCount; ++c) {
            const core::DofId d = core::dofOfColumn(c);
            if (core::toString(d.joint) == name || core::columnName(d) == name) {
                columns.push_back(c);
                found = true;
            }
        }
        if (!found)
            throw Error(format(translate("kinema::cli",
                                         "--joints: unknown joint or angle '%1' (expected hip, knee, "
                                         "ankle, shoulder, elbow or a column such as knee_left_flexion)"),
                               {name}));
    }
    return columns;
}

/// Three decimals, independent of the C locale.
std::string fixed3(double v) {
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 3).ptr);
}

std::pair<std::size_t, std::size_t> parseRange(const std::string& option, const std::string& spec,
                                               std::size_t frames) {
    if (spec.find(':') == std::string::npos)
        throw Error(
            format(translate("kinema::cli", "%1 expects FIRST:LAST (a half-open frame range)"), {option}));
    const std::vector<std::size_t> rows = parseFrameSelection(spec, frames);
    if (rows.size() < 2)
        throw Error(format(translate("kinema::cli", "%1 %2 holds fewer than 2 frames"), {option, spec}));
    return {rows.front(), rows.back() + 1};
}

}  // namespace

void addFitCommand(CLI::App& app, Commands& commands) {
    struct Options {
        std::string file, output, joints, frames, cycle, mapping;
        double tolerance = 0.5;
        long referenceFrame = -1;
    };
    auto o = std::make_shared<Options>();
    CLI::App* sub =
        app.add_subcommand("fit", "Fit a capture's clinical joint angles with few-key Bézier curves (.cset)");
    sub->add_option("FILE", o->file, "BVH file")->required();
    sub->add_option("-o,--output", o->output, "Curve set to write (.cset, atomically)")->required();
    sub->add_option("--tolerance", o->tolerance, "Largest allowed difference, degrees (default 0.5)")
        ->check(CLI::Range(1e-4, 90.0));
    sub->add_option("--joints", o->joints,
                    "Joints (hip,knee,...) or angles (knee_left_flexion,...) to fit; default all found");
    auto* frames = sub->add_option("--frames", o->frames,
                                   "Half-open frame range FIRST:LAST of a clip (times in seconds)");
    sub->add_option("--cycle", o->cycle,
                    "Frames FIRST:LAST of one gait cycle (heel strike to the next), normalised to 0-100 %")
        ->excludes(frames);
    sub->add_option("--mapping", o->mapping, "Joint mapping JSON overriding the roles found from names");
    sub->add_option("--reference-frame", o->referenceFrame,
                    "Frame (0-based) taken as zero instead of the rest pose");
    commands.actions.emplace_back(sub, [o](std::ostream& out, std::ostream& err) {
        const io::BvhDocument doc = io::readBvhFile(o->file);
        for (const std::string& w : doc.warnings) err << translate("kinema::cli", "warning: ") << w << "\n";
        const core::Skeleton& s = doc.skeleton;
        const core::Motion& m = doc.motion;
        core::JointRoleMap roles = core::findJointRoles(s);
        if (!o->mapping.empty()) io::applyJointMappingFile(o->mapping, s, roles);
        core::SegmentCalibration cal;
        if (o->referenceFrame >= 0) {
            if (static_cast<std::size_t>(o->referenceFrame) >= m.frameCount())
                throw Error(format(translate("kinema::cli", "--reference-frame %1 is beyond the last frame"),
                                   {std::to_string(o->referenceFrame)}));
            const std::size_t ref = static_cast<std::size_t>(o->referenceFrame);
            cal = core::calibrateSegments(s, roles, m.frame(ref), ref);
        } else {
            cal = core::calibrateSegments(s, roles);
        }
        for (const std::string& msg : cal.messages) err << translate("kinema::cli", "warning: ") << msg << "\n";
        const core::ClinicalAngleSeries series =
            core::computeClinicalAngleSeries(cal, core::PoseCache(s, m), m.frameTimeSeconds());

        core::MotionFitOptions fo;
        fo.toleranceDeg = o->tolerance;
        fo.columns = parseColumns(o->joints);
        fo.sourceFile = std::filesystem::path(o->file).filename().string();
        if (!o->frames.empty())
            std::tie(fo.firstFrame, fo.lastFrame) = parseRange("--frames", o->frames, m.frameCount());
        if (!o->cycle.empty()) {
            std::tie(fo.firstFrame, fo.lastFrame) = parseRange("--cycle", o->cycle, m.frameCount());
            fo.gaitCycle = true;
        }
        const core::CurveSet set = core::fitClinicalAngles(series, fo);
        if (set.curves().empty())
            throw Error(
                format(translate("kinema::cli", "nothing to fit: none of the chosen joints was found in %1"),
                       {o->file}));
        io::writeCurveSet(o->output, set);
        const std::initializer_list<std::string> wrote{
            o->output, std::to_string(set.curves().size()), std::to_string(fo.firstFrame),
            std::to_string(std::min(fo.lastFrame, m.frameCount())), numberText(o->tolerance)};
        out << (fo.gaitCycle ? format(translate("kinema::cli",
                                                "wrote %1: %2 curves fitted to frames %3..%4 (one gait "
                                                "cycle, 0-100 %) within %5 deg"),
                                      wrote)
                             : format(translate("kinema::cli",
                                                "wrote %1: %2 curves fitted to frames %3..%4 within %5 deg"),
                                      wrote))
            << "\n";
        // The table's headers are words to read; its rows hold the curves' ids and numbers.
        out << translate("kinema::cli::CmdFit", "curve") << "\t" << translate("kinema::cli::CmdFit", "keys")
            << "\t" << translate("kinema::cli::CmdFit", "rms_deg") << "\t"
            << translate("kinema::cli::CmdFit", "max_error_deg") << "\n";
        for (const core::CurveEntry& e : set.curves()) {
            out << e.joint << "_" << e.side << "_" << e.dof << "\t" << e.curve.size() << "\t"
                << fixed3(e.fit->rmsDeg) << "\t" << fixed3(e.fit->maxErrorDeg) << "\n";
        }
        return kExitOk;
    });
}

}  // namespace kinema::cli
