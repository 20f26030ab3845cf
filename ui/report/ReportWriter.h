#pragma once
// The PDF report of an analysed motion (QPdfWriter + QPainter: vector text and curves): a header on every
// page (patient, birth, session, clinician, the capture's file name and SHA-256, "page x of y"), page 1 the
// summary (recording, norm set with its citation, angle convention, neutral, tolerance, edits), the
// colour-coded deviation table with the severity also in words, and the clinician's notes; then a page per
// clinical joint (its three DOFs over the clip, left red and right blue, the normal range, the excursions,
// the worst frame marked, 3D figures there from the front and the side, left/right asymmetry); then, when
// the gait analysis found cycles, the gait pages (parameters, scores and the Movement Analysis Profile; the
// 4x3 page of kinematics over the cycle). Edited data says "edited" on every page where it appears, with
// what was changed. docs/reports.md.

#include <functional>
#include <memory>

#include <QByteArray>
#include <QImage>
#include <QString>
#include <QStringList>

#include "ui/document/ReportFields.h"

class QPainter;

namespace kinema::ui {

class Document;
class GaitModel;

enum class Paper { A4, Letter };

struct ReportOptions {
    Paper paper = Paper::A4;
    /// The 3D figures at the worst frames; left out (with a note) when nothing can draw them (no display).
    bool snapshots = true;
};

/// Progress of a long job: (done, total) steps; returning false cancels it.
using ReportProgress = std::function<bool(int done, int total)>;

class Report {
public:
    /// A report of `document`'s motion and analysis (it must have one) and, when `gait` is given and found
    /// cycles, its gait analysis. Neither is owned; both must
    /// outlive the report and not change while it exists (a UI thread object: build, write, drop). The
    /// capture's SHA-256 is the document's (read once per opened file, not once per report or preview).
    Report(Document* document, GaitModel* gait, ReportFields fields, ReportOptions options = {});
    ~Report();
    Report(const Report&) = delete;
    Report& operator=(const Report&) = delete;

    int pageCount() const;
    /// "Summary", "Knee", "Gait: parameters and scores", ...
    QString pageTitle(int page) const;
    /// Whether page `page` shows edited data (its header says so).
    bool pageShowsEdits(int page) const;
    /// The page size in points (1/72 inch).
    QSizeF pageSizePoints() const;
    /// Draws page `page` (0-based) with `painter`, whose coordinates are the page's points, origin top-left.
    void paintPage(QPainter& painter, int page) const;
    /// Page `page` as an image `widthPx` wide, white background (the preview before saving, tests).
    QImage pageImage(int page, int widthPx) const;
    /// The whole report as a PDF. Throws kinema::CancelledError when `progress` returns false.
    QByteArray pdf(const ReportProgress& progress = {}) const;
    /// Writes pdf() to `path` atomically (never a partial file). Throws kinema::IoError naming the path.
    void write(const QString& path, const ReportProgress& progress = {}) const;

    /// The capture's SHA-256 (hex), empty for a motion without a file (a built-in demo).
    QString fileSha256() const;
    /// What the reader should know about how the report was made ("3D figures left out: ..."), one sentence each.
    QStringList notes() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m;
};

}  // namespace kinema::ui
