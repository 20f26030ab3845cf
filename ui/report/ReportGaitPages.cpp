// The report's gait pages (ReportPages.h): the parameters, the scores and the MAP; the 4x3 cycle page.
#include <QPainter>

#include "core/GaitAnalysis.h"
#include "core/GaitScores.h"
#include "ui/document/GaitModel.h"
#include "ui/document/ViewState.h"
#include "ui/document/ViewStyle.h"
#include "ui/gait/CycleView.h"
#include "ui/gait/GaitPanel.h"
#include "ui/report/ReportDrawing.h"
#include "ui/report/ReportPages.h"
#include "ui/document/Vocabulary.h"

namespace kinema::ui::report {

void paintGaitParameters(QPainter& p, const Context& ctx, const Page& page, const QRectF& body) {
    const core::GaitAnalysis& g = *ctx.gait->analysis();
    double y = body.top();
    y += heading(p, body.left(), y, body.width(), QObject::tr("Gait: spatio-temporal parameters and scores"), 14.0);
    QStringList about;
    about << QObject::tr("%1 left, %2 right; events %3.").arg(QObject::tr("%n cycle(s)", "", static_cast<int>(g.cycleCount(core::Side::Left)))).arg(g.cycleCount(core::Side::Right))
                 .arg(ctx.gait->eventsSource());
    if (!g.scaling.empty()) about << capitalised(g.scaling) + QLatin1Char('.');
    if (g.band) about << QObject::tr("Normative band: %1 (%2).").arg(vocabulary(g.band->name), QString::fromStdString(g.bandChoice));
    y += paragraph(p, body.left(), y, body.width(), about.join(QLatin1Char(' ')), font(8.5)) + 6.0;
    y += paintEdits(p, page, body.left(), y, body.width());

    std::vector<QStringList> rows;
    for (const core::GaitParameter& par : g.parameters)
        rows.push_back({QString::fromStdString(par.label), QString::fromStdString(par.unit), number(par.left, 2),
                        number(par.right, 2), number(par.both, 2), number(par.symmetryIndexPct(), 1)});
    const double w = body.width();
    const double cw = (w - 150.0 - 60.0) / 4.0;
    y += table(p, body.left(), y, {150.0, 60.0, cw, cw, cw, cw},
               {QObject::tr("Parameter"), QObject::tr("Unit"), QObject::tr("Left"), QObject::tr("Right"), QObject::tr("Both"),
                QObject::tr("Symmetry index %")},
               rows, {}, 7.5) + 12.0;

    y += heading(p, body.left(), y, body.width(), QObject::tr("Gait Profile Score and Movement Analysis Profile"), 11.0);
    QString scores;
    if (g.scores.refused) {
        scores = QObject::tr("No scores: %1").arg(QString::fromStdString(*g.scores.refused));
    } else if (g.band) {
        scores = QObject::tr("GPS %1° (left %2°, right %3°): the RMS difference from the band's mean over %4 points of the "
                             "cycle, against %5; a change of more than %6° is clinically meaningful (Baker 2009).")
                     .arg(number(g.scores.overallGps, 1), number(g.scores.sides[0].meanGps, 1), number(g.scores.sides[1].meanGps, 1))
                     .arg(g.scores.points)
                     .arg(vocabulary(g.band->name))
                     .arg(core::kGpsMcidDeg, 0, 'f', 1);
    } else {
        scores = QObject::tr("No scores: no normative band.");
    }
    y += paragraph(p, body.left(), y, w, scores, font(8.5)) + 6.0;
    MapChart map(ctx.gait);
    const double mapHeight = std::min(230.0, body.bottom() - y - 60.0);
    if (mapHeight > 80.0) {
        drawView(p, map, QRectF(body.left(), y, w, mapHeight));
        y += mapHeight + 2.0;
        y += paragraph(p, body.left(), y, w,
                       QObject::tr("Bars: the Gait Variable Score of each variable, left red, right blue hatched; the dashed "
                                   "line is the MCID (%1°).").arg(core::kGpsMcidDeg, 0, 'f', 1),
                       font(7.3), kMuted) + 6.0;
    }
    QStringList messages;
    for (const std::string& m : g.messages) messages << QString::fromStdString(m);
    for (const std::string& m : g.scores.notes) messages << QString::fromStdString(m);
    if (!messages.isEmpty()) paragraph(p, body.left(), y, w, messages.join(QStringLiteral("\n")), font(7.3), kMuted);
}

void paintGaitCycles(QPainter& p, const Context& ctx, const Page& page, const QRectF& body) {
    double y = body.top();
    y += heading(p, body.left(), y, body.width(), QObject::tr("Gait: kinematics over the cycle"), 14.0);
    y += paintEdits(p, page, body.left(), y, body.width());
    const core::GaitAnalysis& g = *ctx.gait->analysis();
    y += paragraph(p, body.left(), y, body.width(),
                   QObject::tr("Degrees in Plug-in Gait signs over 0–100 % of the cycle, from foot strike to the next; band: %1.")
                       .arg(g.band ? vocabulary(g.band->name) : QObject::tr("none")),
                   font(8.0), kMuted) + 4.0;
    ViewState view(ctx.document);
    CycleView cycles(ctx.gait, &view);
    const double h = std::min(body.bottom() - y, body.width() * 1.05);
    drawView(p, cycles, QRectF(body.left(), y, body.width(), h));
}

}  // namespace kinema::ui::report
