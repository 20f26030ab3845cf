// kinema snapshot FILE -o IMG.png [--frame N | --time SECONDS] [--view front|side|top] [--size WxH]
// [--model lines|surfaces|mesh] [--what figure|chart|table] [--norms SET] [--no-legend] [--no-shadow]: one
// image of the 3D figure (or the chart, or the deviation table) as PNG, JPEG or TIFF by the extension, with
// Software and ImageDescription (ui/report/ImageExport.h, docs/reports.md "Images").

#include <cmath>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <QString>

#include "app/cli/Translate.h"
#include "app/render/ImageCommands.h"
#include "app/render/RenderCommands.h"
#include "core/Error.h"
#include "io/ImageFile.h"
#include "ui/document/Document.h"
#include "ui/document/GaitModel.h"
#include "ui/document/ViewState.h"
#include "ui/report/ImageExport.h"

namespace kinema::cli {
namespace {

struct SnapshotOptions {
    std::string file, output, view = "side", model = "surfaces", size = "1920x1080", what = "figure", norms;
    long frame = 0;
    double time = 0.0;
    bool noLegend = false, noShadow = false;
};

/// The frame --frame or --time names (0-based; a negative --frame counts from the end).
int chosenFrame(const SnapshotOptions& o, const CLI::App& sub, const ui::Document& document) {
    const int frames = document.frameCount();
    const double ft = document.frameTimeSeconds();
    if (sub.count("--time") > 0) {
        const double last = (frames - 1) * ft;
        if (!std::isfinite(o.time) || o.time < 0.0 || o.time > last + 0.5 * ft)
            throw Error(
                format(translate("kinema::cli", "--time %1: outside the motion (0 to %2 s)"),
                       {QString::number(o.time).toStdString(), QString::number(last, 'f', 3).toStdString()}));
        return std::min(frames - 1, static_cast<int>(std::lround(o.time / ft)));
    }
    long f = o.frame;
    if (f < 0) f += frames;
    if (f < 0 || f >= frames)
        throw Error(
            format(translate("kinema::cli",
                             "--frame %1: outside the %2 frames of the motion (0 to %3, or -1 for the last)"),
                   {std::to_string(o.frame), std::to_string(frames), std::to_string(frames - 1)}));
    return static_cast<int>(f);
}

}  // namespace

void addSnapshotCommand(CLI::App& app, Commands& commands) {
    auto o = std::make_shared<SnapshotOptions>();
    CLI::App* sub = app.add_subcommand(
        "snapshot", "Write an image of the 3D figure at a frame (or of the chart or the deviation table)");
    sub->footer(
        "The image format follows the extension: .png, .jpg/.jpeg, .tif/.tiff. The 3D figure needs OpenGL: "
        "without "
        "a display, kinema draws on an Xvfb of its own when xvfb-run is installed (Debian package xvfb).\n"
        "Example: kinema snapshot walk.bvh --frame 120 --view front --size 3840x2160 -o walk-front.png");
    sub->add_option("FILE", o->file, "BVH file, curve set (.cset) or demo:NAME (see 'kinema demo --list')")
        ->required();
    sub->add_option("-o,--output", o->output, "Image to write (atomically): .png, .jpg, .jpeg, .tif or .tiff")
        ->required();
    auto* frame = sub->add_option("--frame", o->frame,
                                  "Frame to draw (0-based; negative counts from the end; default 0)");
    sub->add_option("--time", o->time,
                    "Time to draw instead, in seconds from the first frame (the nearest frame)")
        ->excludes(frame);
    sub->add_option("--view", o->view, "Camera: front, side or top (default side)")
        ->check(CLI::IsMember({"front", "side", "top"}));
    sub->add_option("--model", o->model, "Body model: lines, surfaces or mesh (default surfaces)")
        ->check(CLI::IsMember({"lines", "surfaces", "mesh"}));
    sub->add_option("--size", o->size,
                    "Image size in pixels, WIDTHxHEIGHT, up to 8192x8192 (default 1920x1080)")
        ->check(sizeValidator());
    sub->add_option(
           "--what", o->what,
           "figure (the 3D view), chart (the joint angles over time, the frame marked) or table (the "
           "deviation table); default figure")
        ->check(CLI::IsMember({"figure", "chart", "table"}));
    sub->add_option(
        "--norms", o->norms,
        "Norm set for the joint colours: a built-in id (see 'kinema norms --list') or a JSON file "
        "(default aaos)");
    sub->add_flag("--no-legend", o->noLegend, "Leave out the colour legend of the deviation states");
    sub->add_flag("--no-shadow", o->noShadow, "Leave out the figure's shadow on the floor");
    commands.actions.emplace_back(sub, [o, sub](std::ostream& out, std::ostream& err) {
        io::imageFormatFor(o->output);  // a bad extension before the work
        checkOutputFolder(o->output);
        const QSize size = parseSize(o->size);
        ui::checkExportSize(size, QStringLiteral("--size"));
        const bool figure = o->what == "figure";
        if (figure) require3D("kinema snapshot");
        const RenderSession session;
        LoadedMotion loaded = loadMotion(o->file, o->norms, true, &err);
        ui::Document& doc = *loaded.document;
        const int f = chosenFrame(*o, *sub, doc);
        ui::FigureOptions options;
        options.model = parseBodyModel(o->model);
        options.camera = parseCameraPreset(o->view);
        options.legend = !o->noLegend;
        options.shadow = !o->noShadow;
        QImage image;
        QString description;
        if (figure) {
            ui::FigureRenderer renderer(doc, loaded.gait.get(), options);
            image = renderer.render(f, size);
            description = ui::figureDescription(doc, f, options);
        } else if (o->what == "chart") {
            if (!doc.analysis())
                throw Error(format(translate("kinema::cli", "%1: no chart: %2"),
                                   {o->file, doc.analysisError().toStdString()}));
            ui::ViewState view(&doc);
            view.setFrame(f);
            image = ui::renderChart(doc, view, loaded.gait.get(), size);
            description = QStringLiteral("%1, joint angles over time, %2")
                              .arg(ui::captureName(doc), ui::frameText(doc, f));
        } else {
            image = ui::renderTable(doc, size);
            description =
                QStringLiteral("%1, deviation table against %2")
                    .arg(ui::captureName(doc), QString::fromStdString(doc.analysis()->norms().name));
        }
        // The description goes into the image file (ImageDescription): English, as the file's other metadata.
        ui::writeImage(QString::fromStdString(o->output), image, description);
        out << format(translate("kinema::cli", "wrote %1: %2x%3, %4"),
                      {o->output, std::to_string(image.width()), std::to_string(image.height()),
                       description.toStdString()})
            << "\n";
        return kExitOk;
    });
}

}  // namespace kinema::cli
