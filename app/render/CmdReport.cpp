// kinema report FILE -o REPORT.pdf [--norms NAME] [--patient ...] [--birth ...] [--session-date ...]
// [--clinician ...] [--notes TEXT] [--cset SET] [--paper a4|letter] [--no-gait] [--no-figures]: the PDF
// report the program exports (ui/report/ReportWriter.h, docs/reports.md).

#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <QFileInfo>
#include <QString>

#include "app/cli/Translate.h"
#include "app/render/RenderCommands.h"
#include "app/render/RenderSession.h"
#include "core/Error.h"
#include "io/AtomicFile.h"
#include "ui/document/Document.h"
#include "ui/report/ReportWriter.h"

namespace kinema::cli {

void addReportCommand(CLI::App& app, Commands& commands) {
    struct Options {
        std::string file, output, norms, patient, birth, sessionDate, clinician, notes, notesFile, cset, paper = "a4";
        bool noGait = false, noFigures = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* sub = app.add_subcommand(
        "report", "Write the PDF report of a motion: summary, deviation table, a page per joint, the gait pages");
    sub->add_option("FILE", o->file, "BVH file, curve set (.cset) or demo:NAME (see 'kinema demo --list')")->required();
    sub->add_option("-o,--output", o->output, "PDF file to write (atomically)")->required();
    sub->add_option("--norms", o->norms,
                    "Norm set: a built-in id (see 'kinema norms --list') or a JSON file (default aaos)");
    sub->add_option("--patient", o->patient, "Patient name or ID");
    sub->add_option("--birth", o->birth, "Date of birth or age");
    sub->add_option("--session-date", o->sessionDate, "Date of the session (e.g. 2026-12-15)");
    sub->add_option("--clinician", o->clinician, "The clinician's name (also the PDF's author)");
    sub->add_option("--notes", o->notes, "The clinician's notes (text)");
    sub->add_option("--notes-file", o->notesFile, "The clinician's notes from a text file")->excludes("--notes");
    sub->add_option("--cset", o->cset,
                    "Curve set applied as an edit first (gait-cycle curves onto a demo gait, clip-time curves "
                    "onto a capture): the report marks what it changed");
    sub->add_option("--paper", o->paper, "a4 or letter")->check(CLI::IsMember({"a4", "letter"}));
    sub->add_flag("--no-gait", o->noGait, "Leave out the gait analysis and its pages");
    sub->add_flag("--no-figures", o->noFigures, "Leave out the 3D figures");
    commands.actions.emplace_back(sub, [o](std::ostream& out, std::ostream& err) {
        checkOutputFolder(o->output);  // before the work
        const RenderSession session;
        LoadedMotion loaded = loadMotion(o->file, o->norms, !o->noGait);
        if (!o->cset.empty()) applyCurveSet(loaded, o->cset);
        ui::ReportFields fields;
        fields.patient = QString::fromStdString(o->patient);
        fields.birth = QString::fromStdString(o->birth);
        fields.sessionDate = QString::fromStdString(o->sessionDate);
        fields.clinician = QString::fromStdString(o->clinician);
        fields.notes = QString::fromStdString(o->notesFile.empty() ? o->notes : io::readWholeFile(o->notesFile));
        ui::ReportOptions options;
        options.paper = o->paper == "letter" ? ui::Paper::Letter : ui::Paper::A4;
        options.snapshots = !o->noFigures;
        const ui::Report report(loaded.document.get(), loaded.gait.get(), fields, options);
        for (const QString& note : report.notes())
            err << translate("kinema::cli", "note: ") << note.toStdString() << "\n";
        report.write(QString::fromStdString(o->output));
        const std::string pages = std::to_string(report.pageCount());
        if (report.fileSha256().isEmpty())
            out << format(translate("kinema::cli", "wrote %1: %2 pages"), {o->output, pages});
        else
            out << format(
                translate("kinema::cli", "wrote %1: %2 pages, %3 sha256 %4"),
                {o->output, pages, QFileInfo(QString::fromStdString(o->file)).fileName().toStdString(),
                 report.fileSha256().toStdString()});
        out << "\n";
        return kExitOk;
    });
}

}  // namespace kinema::cli
