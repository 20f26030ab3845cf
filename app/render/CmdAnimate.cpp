// kinema animate FILE -o walk.gif [--range A:B | --cycle left|right[:N]] [--fps F] [--size WxH]
// [--view front|side|top] [--model lines|surfaces|mesh] [--norms SET] [--no-legend] [--no-shadow]: the 3D
// figure over a frame range or one gait cycle as an animated GIF, or as a numbered PNG sequence (-o
// frames.png: frames-0001.png, ...) (ui/report/ImageExport.h, docs/reports.md "Images").

#include <charconv>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <QString>

#include "app/cli/Translate.h"
#include "app/render/ImageCommands.h"
#include "app/render/RenderCommands.h"
#include "core/Error.h"
#include "ui/document/Document.h"
#include "ui/document/GaitModel.h"
#include "ui/report/ImageExport.h"

namespace kinema::cli {
namespace {

struct AnimateOptions {
    std::string file, output, range, cycle, view = "side", model = "surfaces", size = "480x270", norms;
    double fps = 0.0;
    bool noLegend = false, noShadow = false;
};

bool parseLong(const std::string& s, long& v) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size();
}

/// --range "A:B": frames A to B-1 (0-based, as --frames of the other commands; negative counts from the end;
/// an empty B runs to the end); "A" alone is frame A only.
ui::FrameRange parseRange(const std::string& spec, int frames) {
    const std::size_t colon = spec.find(':');
    const std::string a = spec.substr(0, colon);
    const std::string b = colon == std::string::npos ? std::string() : spec.substr(colon + 1);
    long first = 0, end = frames;
    if (!parseLong(a, first) || (colon != std::string::npos && !b.empty() && !parseLong(b, end)))
        throw Error(format(translate("kinema::cli",
                                     "--range \"%1\": not a frame range A:B (0-based, B excluded; e.g. "
                                     "0:120 or 60:)"),
                           {spec}));
    if (colon == std::string::npos) end = first + 1;
    if (first < 0) first += frames;
    if (end < 0) end += frames;
    if (first < 0 || first >= frames || end > frames || end <= first)
        throw Error(format(translate("kinema::cli",
                                     "--range %1: outside the %2 frames of the motion, or empty (A:B "
                                     "draws frames A to B-1, 0 <= A < B <= %2)"),
                           {spec, std::to_string(frames)}));
    return {static_cast<int>(first), static_cast<int>(end - 1)};
}

/// --cycle "left", "right:2": the side and the cycle's number (1-based).
std::pair<core::Side, int> parseCycle(const std::string& spec) {
    const std::size_t colon = spec.find(':');
    const std::string side = spec.substr(0, colon);
    long number = 1;
    if ((side != "left" && side != "right") ||
        (colon != std::string::npos && (!parseLong(spec.substr(colon + 1), number) || number < 1)))
        throw Error(format(translate("kinema::cli",
                                     "--cycle \"%1\": expected left or right, optionally with the "
                                     "cycle's number (right:2)"),
                           {spec}));
    return {side == "left" ? core::Side::Left : core::Side::Right, static_cast<int>(number)};
}

}  // namespace

void addAnimateCommand(CLI::App& app, Commands& commands) {
    auto o = std::make_shared<AnimateOptions>();
    CLI::App* sub = app.add_subcommand(
        "animate",
        "Write the 3D figure over a frame range or one gait cycle as an animated GIF or a PNG sequence");
    sub->footer(
        "-o NAME.gif writes an animated GIF (it loops); -o NAME.png a numbered sequence NAME-0001.png, "
        "NAME-0002.png, "
        "... The 3D figure needs OpenGL: without a display, kinema draws on an Xvfb of its own when xvfb-run "
        "is "
        "installed (Debian package xvfb).\n"
        "Examples: kinema animate walk.bvh --range 0:240 -o walk.gif\n"
        "          kinema animate walk.bvh --cycle right:2 --view front --size 1280x720 -o cycle.gif");
    sub->add_option("FILE", o->file, "BVH file, curve set (.cset) or demo:NAME (see 'kinema demo --list')")
        ->required();
    sub->add_option("-o,--output", o->output, "NAME.gif (animated GIF) or NAME.png (PNG sequence)")
        ->required();
    auto* range =
        sub->add_option("--range", o->range,
                        "Frames A:B (0-based, B excluded, as --frames; negative counts from the end; "
                        "default all)");
    sub->add_option(
           "--cycle", o->cycle,
           "One gait cycle instead: left or right, optionally its number (right:2; default the first), "
           "foot strike to the next, looping without a jump")
        ->excludes(range);
    sub->add_option(
        "--fps", o->fps,
        "Frames per second of the result (default: a GIF 15, or the capture's rate when lower; a PNG "
        "sequence every frame). A GIF's frames last whole hundredths of a second, at most 50 fps");
    sub->add_option("--view", o->view, "Camera: front, side or top (default side)")
        ->check(CLI::IsMember({"front", "side", "top"}));
    sub->add_option("--model", o->model, "Body model: lines, surfaces or mesh (default surfaces)")
        ->check(CLI::IsMember({"lines", "surfaces", "mesh"}));
    sub->add_option("--size", o->size,
                    "Frame size in pixels, WIDTHxHEIGHT (default 480x270; a GIF's time grows with it: "
                    "docs/reports.md)")
        ->check(sizeValidator());
    sub->add_option(
        "--norms", o->norms,
        "Norm set for the joint colours: a built-in id (see 'kinema norms --list') or a JSON file "
        "(default aaos)");
    sub->add_flag("--no-legend", o->noLegend, "Leave out the colour legend of the deviation states");
    sub->add_flag("--no-shadow", o->noShadow, "Leave out the figure's shadow on the floor");
    commands.actions.emplace_back(sub, [o](std::ostream& out, std::ostream& err) {
        ui::AnimationRequest request;
        request.path = QString::fromStdString(o->output);
        request.size = parseSize(o->size);
        request.fps = o->fps;
        request.figure.model = parseBodyModel(o->model);
        request.figure.camera = parseCameraPreset(o->view);
        request.figure.legend = !o->noLegend;
        request.figure.shadow = !o->noShadow;
        // What can be refused without the file comes first: the output's kind and folder, the size, the
        // cycle.
        const QString suffix = QString::fromStdString(o->output).section(QLatin1Char('.'), -1).toLower();
        if (suffix != QLatin1String("gif") && suffix != QLatin1String("png"))
            throw Error(format(translate("kinema::cli",
                                         "%1: an animation is written as .gif (animated GIF) or .png (a "
                                         "numbered sequence)"),
                               {o->output}));
        checkOutputFolder(o->output);
        ui::checkExportSize(request.size, QStringLiteral("--size"));
        std::optional<std::pair<core::Side, int>> cycle;
        if (!o->cycle.empty()) cycle = parseCycle(o->cycle);
        require3D("kinema animate");
        const RenderSession session;
        LoadedMotion loaded = loadMotion(o->file, o->norms, true, &err);
        const ui::Document& doc = *loaded.document;
        if (cycle) {
            if (!loaded.gait)
                throw Error(format(translate("kinema::cli", "%1: --cycle: no gait analysis: %2"),
                                   {o->file, doc.analysisError().toStdString()}));
            request.cycle = ui::gaitCycle(*loaded.gait, cycle->first, cycle->second);
        } else if (!o->range.empty()) {
            request.range = parseRange(o->range, doc.frameCount());
        }
        const ui::AnimationPlan plan = ui::planAnimation(doc, request);
        const QStringList files = ui::exportAnimation(doc, loaded.gait.get(), request);
        // The files: the GIF, or the sequence's first and last.
        const std::string written = files.size() == 1
                                        ? files.front().toStdString()
                                        : files.front().toStdString() + " ... " + files.back().toStdString();
        out << format(translate("kinema::cli", "wrote %1: %2 frames of %3x%4 at %5 fps (frames %6-%7)"),
                      {written, std::to_string(plan.frames.size()), std::to_string(request.size.width()),
                       std::to_string(request.size.height()),
                       QString::number(1.0 / plan.frameSeconds, 'g', 4).toStdString(),
                       std::to_string(plan.frames.front()), std::to_string(plan.frames.back())})
            << "\n";
        return kExitOk;
    });
}

}  // namespace kinema::cli
