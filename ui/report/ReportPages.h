#pragma once
// Inside the report (ReportWriter.h): what it is made of and how each kind of page is drawn. Coordinates
// are points (1/72 inch) of the page, origin top-left.

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <QImage>
#include <QRectF>
#include <QString>
#include <QStringList>

#include "core/FrameRanges.h"
#include "core/SegmentFrames.h"
#include "ui/document/ReportFields.h"
#include "ui/report/ReportWriter.h"

class QPainter;

namespace kinema::ui {

class MotionAnalysis;

namespace report {

enum class PageKind { Summary, Joint, GaitParameters, GaitCycles };

struct Page {
    PageKind kind = PageKind::Summary;
    core::ClinicalJoint joint = core::ClinicalJoint::Hip;  ///< PageKind::Joint
    QString title;
    /// The edits this page shows, one line each ("left knee: frames 120-240 (1.00-2.00 s)"); empty: none.
    QStringList edits;
};

/// The 3D figure at one frame, from the front and the side.
struct Snapshot {
    int frame = 0;
    QImage front, side;
};

/// Everything the pages are drawn from, gathered once.
struct Context {
    Document* document = nullptr;
    GaitModel* gait = nullptr;  ///< null, or a gait analysis with cycles
    ReportFields fields;
    ReportOptions options;
    QSizeF pageSize;  ///< points
    QString fileName;  ///< the capture's file name, or the demo's name
    QString sha256;    ///< empty without a file
    QString generated; ///< when the report was made, local time
    std::vector<Page> pages;
    std::map<int, Snapshot> snapshots;  ///< by clinical joint (its page's worst frame)
    QStringList notes;

    const MotionAnalysis& analysis() const;
};

/// The pages of `ctx`'s document: the summary, one per clinical joint the analysis has, the gait pages.
std::vector<Page> planPages(const Context& ctx);
/// The frame a joint page marks: the worst exceedance of the joint's DOFs on either side (else the largest
/// value of its sagittal angle); nullopt when the joint has no analysed DOF.
std::optional<int> worstFrameOf(const MotionAnalysis& analysis, core::ClinicalJoint joint);

/// The header (patient and session, the file and its SHA-256, page x of y) and the footer; returns the
/// rectangle left for the page's body.
QRectF paintFrame(QPainter& p, const Context& ctx, int page);
void paintSummary(QPainter& p, const Context& ctx, const QRectF& body);
void paintJoint(QPainter& p, const Context& ctx, const Page& page, const QRectF& body);
void paintGaitParameters(QPainter& p, const Context& ctx, const Page& page, const QRectF& body);
void paintGaitCycles(QPainter& p, const Context& ctx, const Page& page, const QRectF& body);

}  // namespace report
}  // namespace kinema::ui
