// The report's pages (ReportPages.h): the frame of every page, the summary, a page per joint; the drawing
// helpers of ReportDrawing.h. The gait pages are in ReportGaitPages.cpp.
#include "ui/report/ReportPages.h"

#include "ui/report/ReportDrawing.h"

#include <algorithm>
#include <cmath>

#include <QFontMetricsF>
#include <QLocale>
#include <QPainter>
#include <QPalette>

#include "core/DeviationAnalysis.h"
#include "core/GaitAnalysis.h"
#include "core/Rounding.h"
#include "core/Version.h"
#include "ui/chart/ChartView.h"
#include "ui/document/Document.h"
#include "ui/document/GaitModel.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/RangeStateStyle.h"
#include "ui/document/ViewState.h"
#include "ui/document/ViewStyle.h"
#include "ui/gait/CycleView.h"
#include "ui/gait/GaitPanel.h"
#include "ui/panels/DeviationTableModel.h"
#include "ui/document/Vocabulary.h"

namespace kinema::ui::report {
namespace {

constexpr double kMargin = 40.0;  ///< left and right, points
constexpr double kTop = 26.0;
constexpr double kBottom = 26.0;
/// A joint page's chart shows the whole clip up to this length, else kWindowSeconds around the worst frame.
constexpr double kWholeClipSeconds = 30.0;
constexpr double kWindowSeconds = 10.0;

}  // namespace

QFont font(double points, bool bold, bool mono) {
    const QString family = mono ? QStringLiteral("DejaVu Sans Mono") : QStringLiteral("DejaVu Sans");
    QFont f(family);
    // A report in Chinese (Japanese, Korean: the scripts DejaVu lacks): the fonts with its glyphs named after DejaVu, so the
    // PDF embeds one of Debian's (fonts-wqy-microhei in tools/packages.txt) rather than whatever the
    // system's fallback happens to be. Latin reports keep DejaVu alone (the page baselines).
    const QLocale::Script script = QLocale().script();
    if (script == QLocale::SimplifiedHanScript || script == QLocale::TraditionalHanScript ||
        script == QLocale::HanScript || script == QLocale::JapaneseScript || script == QLocale::KoreanScript ||
        script == QLocale::HangulScript)
        f.setFamilies({family, QStringLiteral("WenQuanYi Micro Hei"), QStringLiteral("Noto Sans CJK SC"),
                       QStringLiteral("Droid Sans Fallback")});
    f.setPointSizeF(points);
    f.setBold(bold);
    return f;
}

double paragraph(QPainter& p, double left, double top, double width, const QString& text, const QFont& f,
                 const QColor& colour) {
    p.setFont(f);
    p.setPen(colour);
    const QRectF r(left, top, width, 10000.0);
    const QRectF used = p.boundingRect(r, Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, text);
    p.drawText(r, Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, text);
    return used.height();
}

double heading(QPainter& p, double left, double top, double width, const QString& text, double points) {
    return paragraph(p, left, top, width, text, font(points, true)) + 4.0;
}

double table(QPainter& p, double left, double top, const std::vector<double>& widths, const QStringList& header,
             const std::vector<QStringList>& rows, const std::function<CellStyle(int, int)>& style, double points) {
    const double pad = 3.0;
    auto rowHeight = [&](const QStringList& cells, const QFont& f) {
        p.setFont(f);
        double h = 0.0;
        for (int c = 0; c < cells.size() && c < static_cast<int>(widths.size()); ++c)
            h = std::max(h, p.boundingRect(QRectF(0, 0, widths[static_cast<std::size_t>(c)] - 2 * pad, 10000.0),
                                           Qt::TextWordWrap, cells[c]).height());
        return h + 2 * pad;
    };
    auto drawRow = [&](double y, const QStringList& cells, const QFont& f, double h, int row) {
        double x = left;
        for (int c = 0; c < cells.size() && c < static_cast<int>(widths.size()); ++c) {
            const double w = widths[static_cast<std::size_t>(c)];
            const CellStyle s = row < 0 ? CellStyle{QColor(0xe8, 0xe8, 0xe8), kInk, true}
                                        : (style ? style(row, c) : CellStyle{});
            if (s.background.alpha() > 0) p.fillRect(QRectF(x, y, w, h), s.background);
            QFont cf = f;
            cf.setBold(s.bold);
            p.setFont(cf);
            p.setPen(s.text);
            p.drawText(QRectF(x + pad, y + pad, w - 2 * pad, h - 2 * pad), Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignVCenter,
                       cells[c]);
            x += w;
        }
        p.setPen(QPen(kRule, 0.4));
        p.drawLine(QPointF(left, y + h), QPointF(x, y + h));
    };
    double y = top;
    const QFont f = font(points);
    QFont hf = f;
    hf.setBold(true);
    const double hh = rowHeight(header, hf);
    drawRow(y, header, f, hh, -1);
    y += hh;
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const double h = rowHeight(rows[r], f);
        drawRow(y, rows[r], f, h, static_cast<int>(r));
        y += h;
    }
    return y - top;
}

namespace {

/// A light palette for the views drawn on paper, whatever the desktop's theme.
QPalette paperPalette() {
    QPalette pal;
    for (auto role : {QPalette::Base, QPalette::Window}) pal.setColor(role, Qt::white);
    for (auto role : {QPalette::Text, QPalette::WindowText}) pal.setColor(role, kInk);
    pal.setColor(QPalette::PlaceholderText, kMuted);
    pal.setColor(QPalette::Mid, kRule);
    return pal;
}

}  // namespace

void drawView(QPainter& p, QWidget& widget, const QRectF& area) {
    widget.setPalette(paperPalette());
    widget.setFont(font(7.0));
    widget.setAttribute(Qt::WA_DontShowOnScreen);
    const double pixelsPerPoint = widget.logicalDpiX() / 72.0;
    widget.resize(static_cast<int>(area.width() * pixelsPerPoint), static_cast<int>(area.height() * pixelsPerPoint));
    widget.ensurePolished();
    p.save();
    p.translate(area.topLeft());
    p.scale(1.0 / pixelsPerPoint, 1.0 / pixelsPerPoint);
    widget.render(&p, QPoint(), QRegion(), QWidget::DrawChildren);
    p.restore();
}

double paintEdits(QPainter& p, const Page& page, double left, double top, double width) {
    double h = 0.0;
    for (const QString& e : page.edits) h += paragraph(p, left, top + h, width, e, font(8.0, true), kEditedColour);
    return h;
}

QString seconds(double s) { return QObject::tr("%1 s").arg(QLocale().toString(s, 'f', 2)); }

QString sideName(core::Side side) { return side == core::Side::Left ? QObject::tr("left") : QObject::tr("right"); }

QString number(double v, int decimals) {
    return std::isfinite(v) ? localNumber(v, decimals) : QStringLiteral("–");
}

const MotionAnalysis& Context::analysis() const { return *document->analysis(); }

std::optional<int> worstFrameOf(const MotionAnalysis& analysis, core::ClinicalJoint joint) {
    const core::DeviationRow* worst = nullptr;
    for (const core::DeviationRow& r : analysis.report().rows)
        if (r.dof.joint == joint && (!worst || r.worstExceedanceDeg > worst->worstExceedanceDeg)) worst = &r;
    if (!worst) return std::nullopt;
    if (worst->worstExceedanceDeg > 0.0) return static_cast<int>(worst->worstFrame);
    for (const core::DeviationRow& r : analysis.report().rows)
        if (r.dof.joint == joint && r.dof.slot == 0) return static_cast<int>(r.maxFrame);
    return static_cast<int>(worst->maxFrame);
}

std::vector<Page> planPages(const Context& ctx) {
    const Document& doc = *ctx.document;
    const MotionAnalysis& a = ctx.analysis();
    const double ft = doc.motion().frameTimeSeconds();
    std::vector<Page> pages;
    std::vector<QString> allEdits;
    std::vector<Page> joints;
    for (core::ClinicalJoint joint : core::kAllClinicalJoints) {
        if (a.jointOf(joint, core::Side::Left) < 0 && a.jointOf(joint, core::Side::Right) < 0) continue;
        if (!worstFrameOf(a, joint)) continue;  // no DOF of it judged: nothing to draw
        Page page{PageKind::Joint, joint, shownJointName(joint), {}};
        for (core::Side side : {core::Side::Left, core::Side::Right}) {
            const core::FrameRanges frames = doc.editedFramesOf(joint, side);
            for (const core::FrameRange& r : frames.ranges())
                page.edits << QObject::tr("%1 %2 edited: frames %3–%4 (%5–%6)")
                                  .arg(sideName(side), page.title.toLower())
                                  .arg(r.first + 1)  // 1-based, as every frame a person reads
                                  .arg(r.last + 1)
                                  .arg(seconds(static_cast<double>(r.first) * ft), seconds(static_cast<double>(r.last) * ft));
        }
        for (const QString& e : page.edits) allEdits.push_back(e);
        joints.push_back(std::move(page));
    }
    Page summary{PageKind::Summary, core::ClinicalJoint::Hip, QObject::tr("Summary"), {}};
    for (const QString& e : allEdits) summary.edits << e;
    if (summary.edits.isEmpty() && !doc.edits().empty()) summary.edits << QObject::tr("the motion was edited (channels without clinical angles)");
    pages.push_back(summary);
    for (Page& p : joints) pages.push_back(std::move(p));
    if (ctx.gait && ctx.gait->analysis() && ctx.gait->analysis()->hasCycles()) {
        // The cycles are cut from the edited motion: every edit shows in them.
        pages.push_back({PageKind::GaitParameters, core::ClinicalJoint::Hip, QObject::tr("Gait: parameters and scores"), summary.edits});
        pages.push_back({PageKind::GaitCycles, core::ClinicalJoint::Hip, QObject::tr("Gait: kinematics over the cycle"), summary.edits});
    }
    return pages;
}

QRectF paintFrame(QPainter& p, const Context& ctx, int pageIndex) {
    const Page& page = ctx.pages[static_cast<std::size_t>(pageIndex)];
    const double w = ctx.pageSize.width(), h = ctx.pageSize.height();
    const double right = w - kMargin;
    double y = kTop;
    p.setFont(font(12.5, true));
    p.setPen(kInk);
    QFontMetricsF fm(p.font());
    p.drawText(QPointF(kMargin, y + fm.ascent()), QObject::tr("Joint-angle and gait report"));
    double tagX = kMargin + fm.horizontalAdvance(QObject::tr("Joint-angle and gait report")) + 10.0;
    const double titleHeight = fm.height();
    if (!page.edits.isEmpty()) {
        p.setFont(font(8.0, true));
        const QFontMetricsF tm(p.font());
        const QString tag = QObject::tr("EDITED DATA ON THIS PAGE");
        const QRectF box(tagX, y + 2.0, tm.horizontalAdvance(tag) + 8.0, tm.height() + 2.0);
        p.fillRect(box, kEditedColour);
        p.setPen(Qt::white);
        p.drawText(box, Qt::AlignCenter, tag);
    }
    p.setFont(font(9.0));
    p.setPen(kInk);
    const QString pageText = QObject::tr("Page %1 of %2").arg(pageIndex + 1).arg(ctx.pages.size());
    p.drawText(QRectF(kMargin, y, right - kMargin, titleHeight), Qt::AlignRight | Qt::AlignVCenter, pageText);
    y += titleHeight + 3.0;

    auto orNot = [](const QString& s) { return s.trimmed().isEmpty() ? QObject::tr("not given") : s.trimmed(); };
    const QString who = QObject::tr("Patient: %1     Born / age: %2     Session: %3     Clinician: %4")
                            .arg(orNot(ctx.fields.patient), orNot(ctx.fields.birth), orNot(ctx.fields.sessionDate),
                                 orNot(ctx.fields.clinician));
    y += paragraph(p, kMargin, y, right - kMargin, who, font(8.5)) + 1.0;
    const QString file = ctx.sha256.isEmpty() ? QObject::tr("Motion: %1 (built into Kinema, no file)").arg(ctx.fileName)
                                              : QObject::tr("File: %1     SHA-256: %2").arg(ctx.fileName, ctx.sha256);
    y += paragraph(p, kMargin, y, right - kMargin, file, font(6.8, false, true), kMuted) + 3.0;
    p.setPen(QPen(kInk, 0.8));
    p.drawLine(QPointF(kMargin, y), QPointF(right, y));
    y += 10.0;

    // Footer.
    p.setFont(font(6.8));
    const QFontMetricsF ff(p.font());
    const double fy = h - kBottom - ff.height();
    p.setPen(QPen(kRule, 0.5));
    p.drawLine(QPointF(kMargin, fy - 3.0), QPointF(right, fy - 3.0));
    p.setPen(kMuted);
    const MotionAnalysis& a = ctx.analysis();
    const double titleWidth = ff.horizontalAdvance(page.title);
    const QString made = QObject::tr("Kinema %1 · made %2 · norm set: %3 [%4]")
                             .arg(QString::fromLatin1(core::kVersion), ctx.generated, vocabulary(a.norms().name),
                                  QString::fromStdString(a.norms().id));
    p.drawText(QRectF(kMargin, fy, right - kMargin, ff.height()), Qt::AlignLeft | Qt::AlignVCenter,
               ff.elidedText(made, Qt::ElideMiddle, right - kMargin - titleWidth - 16.0));
    p.drawText(QRectF(kMargin, fy, right - kMargin, ff.height()), Qt::AlignRight | Qt::AlignVCenter, page.title);
    return QRectF(kMargin, y, right - kMargin, fy - 10.0 - y);
}

void paintSummary(QPainter& p, const Context& ctx, const QRectF& body) {
    const Document& doc = *ctx.document;
    const MotionAnalysis& a = ctx.analysis();
    const core::DeviationReport& report = a.report();
    const double ft = doc.motion().frameTimeSeconds();
    const std::size_t frames = doc.motion().frameCount();
    double y = body.top();
    y += heading(p, body.left(), y, body.width(), QObject::tr("Summary"));

    QStringList joints;
    for (core::ClinicalJoint joint : core::kAllClinicalJoints) {
        const bool l = a.jointOf(joint, core::Side::Left) >= 0, r = a.jointOf(joint, core::Side::Right) >= 0;
        if (!l && !r) continue;
        const QString name = vocabulary(core::toString(joint));
        joints << (l && r ? name : QObject::tr("%1 (%2 only)").arg(name, l ? sideName(core::Side::Left) : sideName(core::Side::Right)));
    }
    QString recording = QObject::tr("%1 s, %2 at %3 Hz; frames %4–%5 analysed")
                            .arg(static_cast<double>(frames) * ft, 0, 'f', 2)
                            .arg(QObject::tr("%n frame(s)", "", static_cast<int>(frames)))
                            .arg(ft > 0.0 ? 1.0 / ft : 0.0, 0, 'f', 1)
                            .arg(report.firstFrame + 1)  // 1-based, as the deviation panel's caption
                            .arg(report.lastFrame);
    if (a.clinical().leadingReferenceFrames > 0 && report.firstFrame > 0)
        recording += QObject::tr(" (the first %n frame(s) are a reference pose)", "", static_cast<int>(report.firstFrame));
    const core::NormSet& norms = a.norms();
    QString gaitText;
    if (ctx.gait && ctx.gait->analysis()) {
        const core::GaitAnalysis& g = *ctx.gait->analysis();
        if (g.hasCycles()) {
            gaitText = QObject::tr("%1 left, %2 right; events %3")
                           .arg(QObject::tr("%n cycle(s)", "", static_cast<int>(g.cycleCount(core::Side::Left))))
                           .arg(g.cycleCount(core::Side::Right))
                           .arg(ctx.gait->eventsSource());
            if (const core::GaitParameter* speed = g.parameter("walking_speed"); speed && std::isfinite(speed->both))
                gaitText += QObject::tr("; walking speed %1 m/s").arg(speed->both, 0, 'f', 2);
            if (!g.scores.refused && g.band && std::isfinite(g.scores.overallGps))
                gaitText += QObject::tr("; GPS %1° against %2").arg(g.scores.overallGps, 0, 'f', 1).arg(vocabulary(g.band->name));
        } else {
            gaitText = QObject::tr("no gait cycles: %1")
                           .arg(g.messages.empty() ? QObject::tr("the motion does not walk")
                                                   : QString::fromStdString(g.messages.front()));
        }
    }
    QStringList notes;
    for (const std::string& n : a.notes()) notes << QString::fromStdString(n);
    notes << ctx.notes;

    std::vector<QStringList> rows = {
        {QObject::tr("Recording"), recording},
        {QObject::tr("Joints analysed"), joints.join(QStringLiteral(", ")) + QObject::tr(" (left and right unless said)")},
        {QObject::tr("Norm set"), QStringLiteral("%1 [%2]. %3").arg(vocabulary(norms.name),
                                                                      QString::fromStdString(norms.id),
                                                                      QString::fromStdString(norms.citation))},
        {QObject::tr("Angle convention"),
         QObject::tr("Joint coordinate system (Grood & Suntay 1983), Z-X-Y Cardan angles of the distal segment in the "
                     "proximal one, in degrees: flexion, abduction and internal rotation positive (ankle: "
                     "dorsiflexion, inversion; elbow: pronation); the same signs on both sides")},
        {QObject::tr("Neutral"), QString::fromStdString(a.clinical().neutralText())},
        {QObject::tr("Tolerance"), QObject::tr("a normal value of 0° counts as ±%1°; outside by at most %2° is borderline")
                                       .arg(report.zeroToleranceDeg, 0, 'f', 1)
                                       .arg(report.borderlineMarginDeg, 0, 'f', 1)},
    };
    if (!gaitText.isEmpty()) rows.push_back({QObject::tr("Gait"), gaitText});
    const Page& page = ctx.pages.front();
    rows.push_back({QObject::tr("Edits"), page.edits.isEmpty() ? QObject::tr("none: the motion as captured")
                                                               : page.edits.join(QStringLiteral("\n"))});
    if (!notes.isEmpty()) rows.push_back({QObject::tr("Notes of the analysis"), notes.join(QStringLiteral("\n"))});
    const double w = body.width();
    y += table(p, body.left(), y, {100.0, w - 100.0}, {QObject::tr("Item"), QObject::tr("Value")}, rows,
               [&](int row, int column) {
                   CellStyle s;
                   if (column == 0) s.bold = true;
                   if (rows[static_cast<std::size_t>(row)][0] == QObject::tr("Edits") && !page.edits.isEmpty())
                       s.text = kEditedColour;
                   return s;
               });
    y += 12.0;

    // The deviation table, as in the program, with the severity in words too.
    y += heading(p, body.left(), y, body.width(),
                 QObject::tr("Deviations from the normal range (%1)").arg(vocabulary(norms.name)), 11.0);
    DeviationTableModel model;
    model.setAnalysis(ctx.document->analysis());
    std::vector<QStringList> cells;
    std::vector<std::vector<CellStyle>> styles;
    for (int r = 0; r < model.rowCount(); ++r) {
        QStringList row;
        std::vector<CellStyle> rowStyle;
        for (int c = 0; c < model.columnCount(); ++c) {
            const QModelIndex index = model.index(r, c);
            QString text = model.data(index, Qt::DisplayRole).toString();
            CellStyle s;
            if (const core::DeviationRow* dev = model.deviationAt(index); dev && c >= DeviationTableModel::kFirstDofColumn) {
                text += QStringLiteral("\n") + rangeStateName(core::toRangeState(dev->severity));
                if (dev->framesOutside > 0)
                    text += QObject::tr(", %1 % of frames, worst at %2").arg(dev->framesOutsidePct, 0, 'f', 0).arg(seconds(dev->worstTimeSeconds));
            }
            if (const QVariant bg = model.data(index, Qt::BackgroundRole); bg.canConvert<QBrush>())
                s.background = bg.value<QBrush>().color();
            if (const QVariant fg = model.data(index, Qt::ForegroundRole); fg.canConvert<QBrush>()) s.text = fg.value<QBrush>().color();
            if (const QVariant f = model.data(index, Qt::FontRole); f.canConvert<QFont>()) s.bold = f.value<QFont>().bold();
            row << text;
            rowStyle.push_back(s);
        }
        cells.push_back(row);
        styles.push_back(rowStyle);
    }
    QStringList header;
    for (int c = 0; c < model.columnCount(); ++c) header << model.headerData(c, Qt::Horizontal, Qt::DisplayRole).toString();
    const double dofWidth = (w - 58.0 - 34.0) / 3.0;
    if (cells.empty()) {
        y += paragraph(p, body.left(), y, w, QObject::tr("No joint was judged against this norm set."), font(8.5));
    } else {
        y += table(p, body.left(), y, {58.0, 34.0, dofWidth, dofWidth, dofWidth}, header, cells,
                   [&](int row, int column) { return styles[static_cast<std::size_t>(row)][static_cast<std::size_t>(column)]; },
                   6.8);
    }
    y += 4.0;
    // The legend: each state's colour and mark.
    double x = body.left();
    p.setFont(font(7.0));
    const QFontMetricsF fm(p.font());
    for (RangeState s : {RangeState::Within, RangeState::Borderline, RangeState::Outside}) {
        p.fillRect(QRectF(x, y + 1.0, 14.0, fm.height() - 2.0), rangeStateColor(s));
        x += 18.0;
        p.setPen(kInk);
        const QString t = QStringLiteral("%1 (%2)").arg(rangeStateName(s), rangeStateMark(s));
        p.drawText(QPointF(x, y + fm.ascent()), t);
        x += fm.horizontalAdvance(t) + 14.0;
    }
    y += fm.height() + 12.0;

    y += heading(p, body.left(), y, body.width(), QObject::tr("Clinician's notes"), 11.0);
    const QString notesText = ctx.fields.notes.trimmed().isEmpty() ? QObject::tr("—") : ctx.fields.notes.trimmed();
    const double boxTop = y;
    y += paragraph(p, body.left() + 6.0, y + 6.0, w - 12.0, notesText, font(9.0)) + 12.0;
    p.setPen(QPen(kRule, 0.6));
    p.setBrush(Qt::NoBrush);
    p.drawRect(QRectF(body.left(), boxTop, w, std::max(y - boxTop, 40.0)));
}

void paintJoint(QPainter& p, const Context& ctx, const Page& page, const QRectF& body) {
    const Document& doc = *ctx.document;
    const MotionAnalysis& a = ctx.analysis();
    double y = body.top();
    y += heading(p, body.left(), y, body.width(), page.title, 14.0);
    // One line per side: its worst DOF.
    QStringList verdicts;
    for (const core::JointSummary& s : a.report().summaries) {
        if (s.joint != page.joint) continue;
        QString v = QStringLiteral("%1: %2").arg(sideName(s.side), rangeStateName(core::toRangeState(s.severity)));
        if (s.worstExceedanceDeg > 0.0)
            v += QObject::tr(" (%1 beyond the range by %2°, %3 % of frames)")
                     .arg(shownDofName(page.joint, s.worstSlot))
                     .arg(s.worstExceedanceDeg, 0, 'f', 1)
                     .arg(s.framesOutsidePct, 0, 'f', 0);
        verdicts << v;
    }
    y += paragraph(p, body.left(), y, body.width(), verdicts.join(QStringLiteral("     ")), font(9.0)) + 2.0;
    y += paintEdits(p, page, body.left(), y, body.width()) + 4.0;

    // The chart: the joint's three DOFs, both sides, the worst frame as the cursor.
    const std::optional<int> worst = worstFrameOf(a, page.joint);
    ViewState view(ctx.document);
    Selection sel;
    const core::Side side = a.jointOf(page.joint, core::Side::Left) >= 0 ? core::Side::Left : core::Side::Right;
    sel.joint = a.jointOf(page.joint, side);
    sel.clinical = ClinicalTarget{page.joint, side};
    view.setSelection(sel);
    if (worst) view.setFrame(*worst);
    ChartView chart(ctx.document, &view);
    chart.frameAll();
    // A long capture over the page's width is a solid block: then the 10 s around the worst frame.
    const double ft = doc.motion().frameTimeSeconds();
    const double clip = static_cast<double>(doc.motion().frameCount()) * ft;
    const bool windowed = worst && clip > kWholeClipSeconds;
    if (windowed) chart.setTimeView(*worst * ft - kWindowSeconds / 2.0, *worst * ft + kWindowSeconds / 2.0);
    const double chartHeight = std::min(340.0, body.height() * 0.5);
    drawView(p, chart, QRectF(body.left(), y, body.width(), chartHeight));
    y += chartHeight + 4.0;
    const auto shot = ctx.snapshots.find(static_cast<int>(page.joint));
    const bool figures = shot != ctx.snapshots.end() && !shot->second.front.isNull();
    if (worst)
        y += paragraph(p, body.left(), y, body.width(),
                       QObject::tr("The vertical line marks frame %1 (%2), the worst frame of this joint%3.%4")
                           .arg(*worst)
                           .arg(seconds(*worst * ft), figures ? QObject::tr("; the figures below show it") : QString(),
                                windowed ? QObject::tr(" The chart shows the %1 s around it, of %2 s.")
                                               .arg(kWindowSeconds, 0, 'f', 0).arg(clip, 0, 'f', 0)
                                         : QString()),
                       font(7.5), kMuted) + 6.0;

    // The 3D figure at the worst frame, front and side.
    const double shotsWidth = body.width() * 0.55;           // the two figures
    const double half = body.width() - shotsWidth - 12.0;    // the tables beside them
    const double shotTop = y;
    if (figures) {
        const double boxW = (shotsWidth - 6.0) / 2.0;
        const double boxH = std::min(boxW * 4.0 / 3.0, body.bottom() - y - 20.0);
        const QImage* images[2] = {&shot->second.front, &shot->second.side};
        const QString captions[2] = {QObject::tr("front"), QObject::tr("side")};
        for (int i = 0; i < 2; ++i) {
            const QRectF box(body.left() + i * (boxW + 6.0), y, boxW, boxH);
            const QSizeF sz = images[i]->size().scaled(box.size().toSize(), Qt::KeepAspectRatio);
            p.drawImage(QRectF(box.center().x() - sz.width() / 2, box.top(), sz.width(), sz.height()), *images[i]);
            p.setPen(QPen(kRule, 0.5));
            p.drawRect(box);
            p.setFont(font(7.0));
            p.setPen(kMuted);
            p.drawText(QRectF(box.left(), box.bottom() + 1.0, box.width(), 10.0), Qt::AlignCenter, captions[i]);
        }
    } else {
        paragraph(p, body.left(), y, shotsWidth,
                  ctx.notes.isEmpty() ? QObject::tr("3D figures left out, as asked.") : ctx.notes.front(), font(7.5), kMuted);
    }

    // Beside them: left/right asymmetry and the excursions.
    const double x = body.left() + shotsWidth + 12.0;
    double ry = shotTop;
    const core::DeviationReport& report = a.report();
    auto rowOf = [&](core::Side s, int slot) -> const core::DeviationRow* {
        for (const core::DeviationRow& r : report.rows)
            if (r.dof.joint == page.joint && r.dof.side == s && r.dof.slot == slot) return &r;
        return nullptr;
    };
    std::vector<QStringList> asym;
    for (int slot = 0; slot < 3; ++slot) {
        const core::DeviationRow* l = rowOf(core::Side::Left, slot);
        const core::DeviationRow* r = rowOf(core::Side::Right, slot);
        if (!l || !r) continue;
        const core::Asymmetry s = core::asymmetryOf(*l, *r);
        asym.push_back({shownDofName(page.joint, slot), number(s.rangeLeftDeg, 1),
                        number(s.rangeRightDeg, 1), number(s.rangeDiffDeg, 1), number(s.peakDiffDeg, 1)});
    }
    ry += heading(p, x, ry, half, QObject::tr("Left/right asymmetry (°)"), 9.5);
    if (asym.empty()) {
        ry += paragraph(p, x, ry, half, QObject::tr("Needs both sides."), font(7.5), kMuted) + 6.0;
    } else {
        const double cw = (half - 70.0) / 4.0;
        ry += table(p, x, ry, {70.0, cw, cw, cw, cw},
                    {QObject::tr("DOF"), QObject::tr("range L"), QObject::tr("range R"), QObject::tr("L − R"), QObject::tr("peak L − R")},
                    asym, {}, 7.0) + 8.0;
    }
    ry += heading(p, x, ry, half, QObject::tr("Outside the normal range"), 9.5);
    QStringList lines;
    for (core::Side s : {core::Side::Left, core::Side::Right})
        for (int slot = 0; slot < 3; ++slot) {
            const core::DeviationRow* r = rowOf(s, slot);
            if (!r || r->episodes.empty()) continue;
            QStringList spans;
            const std::size_t shown = std::min<std::size_t>(r->episodes.size(), 4);
            for (std::size_t i = 0; i < shown; ++i) {
                const core::DeviationEpisode& e = r->episodes[i];
                spans << QObject::tr("%1–%2, peak %3° (+%4°)")
                             .arg(static_cast<double>(e.startFrame) * ft, 0, 'f', 2)
                             .arg(static_cast<double>(e.endFrame) * ft, 0, 'f', 2)
                             .arg(e.peakValueDeg, 0, 'f', 1)
                             .arg(e.peakExceedanceDeg, 0, 'f', 1);
            }
            QString line = QObject::tr("%1 %2 (%3): %4 s").arg(sideName(s), shownDofName(page.joint, slot),
                                                               rangeStateName(core::toRangeState(r->severity)), spans.join(QStringLiteral("; ")));
            if (r->episodes.size() > shown) line += QObject::tr("; and %1 more").arg(r->episodes.size() - shown);
            lines << line;
        }
    if (lines.isEmpty()) lines << QObject::tr("Within the normal range on every DOF of both sides.");
    for (const QString& l : lines) ry += paragraph(p, x, ry, half, l, font(7.3)) + 2.0;
}

}  // namespace kinema::ui::report
