// ChartView: drawing the lanes, the cursor, the edited curve and the axes (see ChartView.h).
#include "ui/chart/ChartView.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QHelpEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPaintEngine>
#include <QPainter>
#include <QPainterPath>
#include <QSettings>
#include <QToolTip>
#include <QUndoStack>
#include <QWheelEvent>

#include "core/ColumnRanges.h"
#include "core/CurveEdit.h"
#include "core/CurveFit.h"
#include "core/Error.h"
#include "core/Rounding.h"
#include "ui/document/Document.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/RangeStateStyle.h"
#include "ui/document/SetDofCurveCommand.h"
#include "ui/document/SetGaitSetCommand.h"
#include "ui/document/ViewState.h"
#include "ui/document/Vocabulary.h"
#include "ui/chart/ChartDenseCurve.h"
#include "ui/chart/ChartSupport.h"

namespace kinema::ui {
using namespace chart;

void ChartView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * scale());
    p.setFont(f);
    p.setRenderHint(QPainter::Antialiasing, true);
    if (!m_document->hasContent()) return;
    const auto analysis = m_document->analysis();
    if (!analysis) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        const QString why = m_document->analysisError().isEmpty() ? tr("Analysing…") : m_document->analysisError();
        p.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap, why);
        return;
    }
    // What changes only with the analysis, the edits, the view, the size or the selection (the legend,
    // the lanes with their bands, curves and marks, the time axis) is drawn once into a layer; a repaint for
    // the moving frame (playback: 60 a second) draws the layer, the cursor line and the edited curve.
    const std::vector<Lane> ls = lanes();
    const Selection& sel = m_viewState->selection();
    // Not keyed on the edits: every edit brings a new analysis, and a drag's steps would draw it twice.
    LayerKey key{m_analysisGeneration, m_viewStart, m_viewEnd, size(), devicePixelRatioF(),
                 m_large, sel.clinical ? static_cast<int>(sel.clinical->joint) * 2 + static_cast<int>(sel.clinical->side) : -1,
                 sel.dofSlot, m_edit ? m_edit->ghostRange : std::pair<double, double>{}, m_edit ? m_edit->curve.size() : 0};
    // Drawn into a PDF (the report) or a picture, everything is drawn as vectors, never through the layer.
    const QPaintEngine::Type engine = p.paintEngine() ? p.paintEngine()->type() : QPaintEngine::Raster;
    const bool vector = engine == QPaintEngine::Pdf || engine == QPaintEngine::Picture || engine == QPaintEngine::SVG;
    if (vector) {
        paintLegend(p);
        for (std::size_t i = 0; i < ls.size(); ++i) paintLane(p, static_cast<int>(i), ls[i]);
        paintTimeAxis(p);
    } else if (!(key == m_layerKey) || m_layer.isNull()) {
        if (m_layer.isNull() || m_layer.size() != size() * devicePixelRatioF()) {
            // The format of a raster backing store: drawn over it without a conversion.
            m_layer = QImage(size() * devicePixelRatioF(), QImage::Format_ARGB32_Premultiplied);
            m_layer.setDevicePixelRatio(devicePixelRatioF());
        }
        m_layer.fill(palette().color(QPalette::Base));
        QPainter lp(&m_layer);
        lp.setFont(f);
        lp.setRenderHint(QPainter::Antialiasing, true);
        paintLegend(lp);
        for (std::size_t i = 0; i < ls.size(); ++i) paintLane(lp, static_cast<int>(i), ls[i]);
        paintTimeAxis(lp);
        m_layerKey = key;
    }
    if (!vector) p.drawImage(0, 0, m_layer);
    paintGaitEvents(p);
    // The current frame's line; on a gait made from a curve set, the two cycle cursor lines instead.
    const bool cycleCursors = showsCycleCursors();
    for (std::size_t i = 0; i < ls.size(); ++i)
        cycleCursors ? paintCycleCursors(p, static_cast<int>(i), ls[i]) : paintCursor(p, static_cast<int>(i), ls[i]);
    paintEditedCurve(p);
    if (m_drag == Drag::Box) {
        p.setPen(QPen(palette().color(QPalette::Highlight), 1.0, Qt::DashLine));
        p.setBrush(QColor(palette().color(QPalette::Highlight).red(), palette().color(QPalette::Highlight).green(),
                          palette().color(QPalette::Highlight).blue(), 40));
        p.drawRect(QRectF(m_pressPos, m_lastPos).normalized());
    }
}

void ChartView::paintLegend(QPainter& p) const {
    const QFontMetricsF fm(p.font());
    double x = 8.0;
    const double y = fm.height() * 0.8;
    auto item = [&](const QString& text, auto drawSwatch) {
        drawSwatch(QRectF(x, y - fm.ascent() * 0.5 - 4.0, 22.0 * scale(), 8.0));
        x += 26.0 * scale();
        p.setPen(palette().color(QPalette::Text));
        p.drawText(QPointF(x, y + fm.ascent() * 0.35), text);
        x += fm.horizontalAdvance(text) + 16.0;
    };
    auto line = [&](const QColor& c, Qt::PenStyle style) {
        return [&, c, style](QRectF r) {
            p.setPen(QPen(c, 2.0 * scale(), style));
            p.drawLine(QPointF(r.left(), r.center().y()), QPointF(r.right(), r.center().y()));
        };
    };
    auto box = [&](const QColor& c) {
        return [&, c](QRectF r) {
            p.setPen(Qt::NoPen);
            p.setBrush(c);
            p.drawRect(r);
        };
    };
    item(tr("Left"), line(kLeftColour, Qt::SolidLine));
    item(tr("Right"), line(kRightColour, Qt::DashLine));
    const auto analysis = m_document->analysis();
    item(tr("Normal range (%1)").arg(vocabulary(analysis->norms().name)), box(QColor(0x00, 0x9E, 0x73, 50)));
    QColor border = rangeStateColor(RangeState::Borderline);
    border.setAlpha(150);
    item(tr("%1 borderline").arg(rangeStateMark(RangeState::Borderline)), box(border));
    QColor outside = rangeStateColor(RangeState::Outside);
    outside.setAlpha(150);
    item(tr("%1 outside").arg(rangeStateMark(RangeState::Outside)), box(outside));
}

const std::vector<core::ColumnRange>& ChartView::denseColumns(const core::DofId& dof, int columns) const {
    // Every curve of the lanes in one pass over the frames (core::columnRanges), kept until the analysis, the
    // view, the width or the lanes change: a repaint for the moving cursor reads no frame.
    const auto analysis = m_document->analysis();
    const core::ClinicalAngleSeries& angles = analysis->angles();
    std::vector<std::size_t> offsets;
    for (const Lane& l : lanes())
        for (core::Side side : {core::Side::Left, core::Side::Right})
            offsets.push_back(static_cast<std::size_t>(core::DofId{l.joint, side, l.slot}.column()));
    CurveCache& c = *m_curveCache;
    if (c.analysis != m_analysisGeneration || c.viewStart != m_viewStart || c.viewEnd != m_viewEnd || c.columns != columns ||
        c.offsets != offsets) {
        const double dt = frameTime();
        c.ranges = core::columnRanges(angles.frame(0), core::kAngleColumnCount, angles.frameCount(), offsets, 0.0, dt,
                                      m_viewStart, m_viewEnd + 0.5 * dt, columns);
        c.analysis = m_analysisGeneration;
        c.viewStart = m_viewStart;
        c.viewEnd = m_viewEnd;
        c.columns = columns;
        c.offsets = offsets;
    }
    const auto it = std::find(c.offsets.begin(), c.offsets.end(), static_cast<std::size_t>(dof.column()));
    return c.ranges[static_cast<std::size_t>(it - c.offsets.begin())];
}

void ChartView::paintLane(QPainter& p, int index, const Lane& lane) const {
    const auto analysis = m_document->analysis();
    const core::ClinicalAngleSeries& angles = analysis->angles();
    const QRectF r = plotRect(index);
    const auto [lo, hi] = angleRange(index);
    const QFontMetricsF fm(p.font());
    const double margin = analysis->report().borderlineMarginDeg;
    auto yOf = [&](double v) { return r.bottom() - (v - lo) / (hi - lo) * r.height(); };

    // Title: the DOF and, per side, "edited" when the edit layer changed its joint.
    auto edited = [&](core::Side side) { return !m_document->editedFramesOf(lane.joint, side).empty(); };
    QString title = tr("%1 %2 (°)", "a lane's title: joint, degree of freedom").arg(shownJointName(lane.joint), shownDofName(lane.joint, lane.slot));
    const core::NormLimit band = analysis->norms().effectiveLimit(lane.joint, lane.slot);
    if (!band.empty())
        title += QStringLiteral("   ") + tr("normal %1 … %2")
                                           .arg(band.minDeg ? degreesText(*band.minDeg) : QStringLiteral("–"),
                                                band.maxDeg ? degreesText(*band.maxDeg) : QStringLiteral("–"));
    QStringList tags;
    if (edited(core::Side::Left)) tags << tr("left edited");
    if (edited(core::Side::Right)) tags << tr("right edited");
    const QFont normalFont = p.font();
    QFont bold = normalFont;
    bold.setBold(true);
    const bool inside = compactTitles();
    const auto drawTitle = [&] {
        p.setFont(bold);
        const double titleWidth = QFontMetricsF(bold).horizontalAdvance(title);
        const double titleY = inside ? r.top() + fm.ascent() + 1.0 : r.top() - fm.descent() - 2.0;
        if (inside) {  // over the plot, on a pale ground so the curves do not cross the words
            QColor ground = palette().color(QPalette::Base);
            ground.setAlpha(210);
            const double tagsWidth = tags.isEmpty() ? 0.0 : fm.horizontalAdvance(tags.join(QStringLiteral(", "))) + 24.0;
            p.fillRect(QRectF(r.left() + 1.0, r.top() + 1.0, titleWidth + tagsWidth + 8.0, fm.height()), ground);
        }
        p.setPen(palette().color(QPalette::Text));
        p.drawText(QPointF(r.left() + (inside ? 4.0 : 0.0), titleY), title);
        p.setFont(normalFont);
        if (!tags.isEmpty()) {
            p.setPen(rangeStateColor(RangeState::Borderline).darker(140));
            p.drawText(QPointF(r.left() + titleWidth + (inside ? 14.0 : 10.0), titleY),
                       QStringLiteral("[%1]").arg(tags.join(QStringLiteral(", "))));
        }
    };
    if (!inside) drawTitle();

    // Frame, grid and angle ticks.
    p.setPen(QPen(palette().color(QPalette::Mid), 1.0));
    p.setBrush(Qt::NoBrush);
    p.drawRect(r);
    const double step = niceStep(hi - lo, std::max(2.0, r.height() / (fm.height() * 1.3)));
    for (double v = std::ceil(lo / step) * step; v <= hi; v += step) {
        const double y = yOf(v);
        p.setPen(QPen(palette().color(QPalette::Midlight), 1.0, v == 0.0 ? Qt::SolidLine : Qt::DotLine));
        p.drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
        p.setPen(palette().color(QPalette::Text));
        p.drawText(QRectF(0.0, y - fm.height(), r.left() - 4.0, 2.0 * fm.height()), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(core::withoutNegativeZero(v), 'g', 4));
    }

    p.save();
    p.setClipRect(r);
    // The normal range, shaded.
    const core::NormLimit lim = analysis->norms().effectiveLimit(lane.joint, lane.slot);
    if (!lim.empty()) {
        const double top = lim.maxDeg ? yOf(*lim.maxDeg) : r.top();
        const double bottom = lim.minDeg ? yOf(*lim.minDeg) : r.bottom();
        p.fillRect(QRectF(QPointF(r.left(), top), QPointF(r.right(), bottom)).normalized(), QColor(0x00, 0x9E, 0x73, 40));
    }

    // The curves: exact per pixel column when there are more samples than columns.
    const double dpr = devicePixelRatioF();
    const int columns = std::max(1, static_cast<int>(std::lround(r.width() * dpr)));
    const std::size_t n = angles.frameCount();
    const double dt = frameTime();
    std::vector<std::pair<QPointF, RangeState>> marks;
    for (core::Side side : {core::Side::Left, core::Side::Right}) {
        if (!angles.available(lane.joint, side) || n == 0) continue;
        const core::DofId dof{lane.joint, side, lane.slot};
        const double* values = angles.frame(0) + dof.column();
        // The curve as polylines (a NaN breaks it). Dense (more samples than pixel columns): each column's
        // first, extreme and last samples, so no peak is skipped.
        std::vector<QPolygonF> lines(1);
        std::vector<std::pair<double, std::pair<double, double>>> spans;  // dense: x and [min, max] per column
        const double inView = (m_viewEnd - m_viewStart) / dt;
        const bool dense = inView > columns;
        const std::vector<core::ColumnRange>* denseCols = nullptr;
        if (dense) {
            const std::vector<core::ColumnRange>& cols = denseColumns(dof, columns);
            denseCols = &cols;
            spans.reserve(cols.size());
            for (int c = 0; c < columns; ++c) {
                const core::ColumnRange& cr = cols[static_cast<std::size_t>(c)];
                if (cr.count == 0) {
                    if (!lines.back().isEmpty()) lines.emplace_back();
                    continue;
                }
                const double x = r.left() + (c + 0.5) / dpr;
                const bool rising = cr.last >= cr.first;
                QPolygonF& line = lines.back();
                line << QPointF(x, yOf(cr.first)) << QPointF(x, yOf(rising ? cr.min : cr.max))
                     << QPointF(x, yOf(rising ? cr.max : cr.min)) << QPointF(x, yOf(cr.last));
                spans.push_back({x, {cr.min, cr.max}});
            }
        } else {
            const auto f0 = static_cast<std::size_t>(std::clamp(std::floor(m_viewStart / dt) - 1.0, 0.0, double(n - 1)));
            const auto f1 = static_cast<std::size_t>(std::clamp(std::ceil(m_viewEnd / dt) + 1.0, 0.0, double(n - 1)));
            for (std::size_t f = f0; f <= f1; ++f) {
                const double v = values[f * core::kAngleColumnCount];
                if (std::isnan(v)) {
                    if (!lines.back().isEmpty()) lines.emplace_back();
                    continue;
                }
                lines.back() << QPointF(r.left() + (static_cast<double>(f) * dt - m_viewStart) / (m_viewEnd - m_viewStart) * r.width(),
                                        yOf(v));
            }
        }
        // Outside the range: a halo in the severity colours under the curve. Dense: per column, the part of
        // its [min, max] in each zone (filled rectangles: stroking a wide pen along thousands of vertical
        // zig-zags cost seconds); sparse: the polyline stroked wide, clipped to each zone.
        if (!lim.empty()) {
            QColor border = rangeStateColor(RangeState::Borderline), outside = rangeStateColor(RangeState::Outside);
            border.setAlpha(150);
            outside.setAlpha(170);
            const double halfWidth = 3.5 * scale();
            auto halo = [&](double vA, double vB, const QColor& c) {  // the zone of values [vA, vB]
                const double lo = std::min(vA, vB), hi = std::max(vA, vB);
                if (dense) {
                    // Runs of neighbouring columns that reach into the zone, each one polygon (its upper
                    // edge left to right, its lower edge back), not aliased: pixel columns.
                    p.save();
                    p.setRenderHint(QPainter::Antialiasing, false);
                    p.setPen(Qt::NoPen);
                    p.setBrush(c);
                    QPolygonF upper, lower;
                    double lastX = -1e9;
                    auto flush = [&] {
                        if (upper.isEmpty()) return;
                        upper.prepend(QPointF(upper.front().x() - halfWidth, upper.front().y()));
                        upper.append(QPointF(upper.back().x() + halfWidth, upper.back().y()));
                        lower.prepend(QPointF(lower.front().x() - halfWidth, lower.front().y()));
                        lower.append(QPointF(lower.back().x() + halfWidth, lower.back().y()));
                        std::reverse(lower.begin(), lower.end());
                        p.drawPolygon(upper + lower);
                        upper.clear();
                        lower.clear();
                    };
                    for (const auto& [x, mm] : spans) {
                        const double a = std::max(mm.first, lo), b = std::min(mm.second, hi);
                        if (a > b || x - lastX > 1.5 / dpr) flush();
                        if (a > b) continue;
                        upper << QPointF(x, yOf(b) - halfWidth);
                        lower << QPointF(x, yOf(a) + halfWidth);
                        lastX = x;
                    }
                    flush();
                    p.restore();
                    return;
                }
                const QRectF zone = QRectF(QPointF(r.left(), yOf(hi)), QPointF(r.right(), yOf(lo))).normalized().intersected(r);
                if (zone.isEmpty()) return;
                p.save();
                p.setClipRect(zone, Qt::IntersectClip);
                p.setPen(QPen(c, 2.0 * halfWidth, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
                for (const QPolygonF& line : lines) p.drawPolyline(line);
                p.restore();
            };
            const double far = 1e9;
            if (lim.maxDeg) {
                halo(*lim.maxDeg, *lim.maxDeg + margin, border);
                halo(*lim.maxDeg + margin, far, outside);
            }
            if (lim.minDeg) {
                halo(*lim.minDeg, *lim.minDeg - margin, border);
                halo(*lim.minDeg - margin, -far, outside);
            }
        }
        const bool selected = m_viewState->selection().clinical && m_viewState->selection().clinical->joint == lane.joint &&
                              m_viewState->selection().clinical->side == side;
        const QColor colour = sideColour(side);
        const Qt::PenStyle style = side == core::Side::Left ? Qt::SolidLine : Qt::DashLine;
        p.setBrush(Qt::NoBrush);
        const int passes = (selected ? 2 : 1) * static_cast<int>(std::ceil(scale()));
        if (dense && p.paintEngine()->type() == QPaintEngine::Raster) {
            // On the screen (the layer): one run of device pixels per column (ChartDenseCurve.h), 10 ms
            // less than the polylines below for ten 100 000-frame curves; the selected side (and large
            // mode) a pixel taller for weight.
            DenseCurveStyle style;
            style.colour = colour;
            style.dashed = side == core::Side::Right;
            style.dashOn = static_cast<int>(std::lround(4.0 * dpr));
            style.dashOff = static_cast<int>(std::lround(2.0 * dpr));
            style.extraPixels = passes - 1;
            drawDenseCurve(p, *denseCols, r, dpr, yOf, style);
        } else if (dense) {
            // In a PDF: one device pixel wide, not aliased (the points are pixel columns' centres): Qt's
            // fast cosmetic stroker; the selected side (and large mode) again one pixel lower for weight.
            // Antialiased, the ten curves of a 100 000-frame capture took 40 ms a repaint, 10 ms so.
            p.save();
            p.setRenderHint(QPainter::Antialiasing, false);
            QPen pen(colour, 0.0, style);
            pen.setCosmetic(true);
            p.setPen(pen);
            for (int pass = 0; pass < passes; ++pass) {
                if (pass > 0) p.translate(0.0, 1.0 / dpr);
                for (const QPolygonF& line : lines) p.drawPolyline(line);
            }
            p.restore();
        } else {
            p.setPen(QPen(colour, (selected ? 2.4 : 1.5) * scale(), style, Qt::FlatCap, Qt::RoundJoin));
            for (const QPolygonF& line : lines) p.drawPolyline(line);
        }

        // Each episode's text mark at its peak (drawn after the clip, so a peak at the edge keeps its mark).
        for (const core::DeviationRow& row : analysis->report().rows) {
            if (!(row.dof == dof)) continue;
            for (const core::DeviationEpisode& e : row.episodes) {
                const double t = static_cast<double>(e.peakFrame) * dt;
                if (t < m_viewStart || t > m_viewEnd) continue;
                const RangeState s = e.peakExceedanceDeg <= margin ? RangeState::Borderline : RangeState::Outside;
                const QPointF q = toPixel(index, t, e.peakValueDeg);
                const bool above = lim.maxDeg && e.peakValueDeg > *lim.maxDeg;
                const double y = above ? std::max(q.y() - 6.0, r.top() + fm.ascent())
                                       : std::min(q.y() + fm.ascent() + 4.0, r.bottom() - fm.descent());
                marks.push_back({QPointF(q.x() - fm.horizontalAdvance(rangeStateMark(s)) / 2.0, y), s});
            }
        }
    }
    p.restore();
    for (const auto& [at, state] : marks) {
        p.setPen(rangeStateColor(state).darker(140));
        p.drawText(at, rangeStateMark(state));
    }
    if (inside) drawTitle();

}

void ChartView::paintCursor(QPainter& p, int index, const Lane& lane) const {
    // The current frame: a line and the angle where it crosses each curve.
    const core::ClinicalAngleSeries& angles = m_document->analysis()->angles();
    const QRectF r = plotRect(index);
    const auto [lo, hi] = angleRange(index);
    const QFontMetricsF fm(p.font());
    auto yOf = [&, lo = lo, hi = hi](double v) { return r.bottom() - (v - lo) / (hi - lo) * r.height(); };
    const double dt = frameTime();
    const std::size_t n = angles.frameCount();
    const int frame = m_viewState->frame();
    const double t = frame * dt;
    if (t >= m_viewStart && t <= m_viewEnd && static_cast<std::size_t>(frame) < n) {
        const double x = r.left() + (t - m_viewStart) / (m_viewEnd - m_viewStart) * r.width();
        p.setPen(QPen(palette().color(QPalette::Text), 1.0 * scale()));
        p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
        double labelY = r.top() + fm.ascent() + 2.0;
        for (core::Side side : {core::Side::Left, core::Side::Right}) {
            if (!angles.available(lane.joint, side)) continue;
            const double v = angles.value(static_cast<std::size_t>(frame), core::DofId{lane.joint, side, lane.slot});
            if (std::isnan(v)) continue;
            const QPointF q(x, yOf(v));
            p.setPen(QPen(sideColour(side), 1.5));
            p.setBrush(palette().base());
            if (r.contains(q)) p.drawEllipse(q, 3.5 * scale(), 3.5 * scale());
            p.setPen(sideColour(side).darker(110));
            p.drawText(QPointF(r.right() + 6.0, labelY),
                       (side == core::Side::Left ? tr("L %1") : tr("R %1")).arg(degreesText(v)));
            labelY += fm.height();
        }
    }
}

void ChartView::paintEditedCurve(QPainter& p) const {
    const int lane = editedLane();
    if (lane < 0) return;
    const QRectF r = plotRect(lane);
    const core::Curve& curve = m_edit->curve;
    const bool setMode = m_edit->setMode;
    p.save();
    p.setClipRect(r.adjusted(-8, -8, 8, 8));
    const auto [lo, hi] = angleRange(lane);
    const auto px = [&, lo = lo, hi = hi](double t, double v) {
        return QPointF(r.left() + (t - m_viewStart) / (m_viewEnd - m_viewStart) * r.width(),
                       r.bottom() - (v - lo) / (hi - lo) * r.height());
    };
    // Key time (s of the clip, or % of the cycle) in cycle k to seconds; a curve set's keys show in every
    // cycle in view.
    const double cs = m_edit->cycleSeconds;
    const auto seconds = [&](double keyTime, int k) {
        return setMode ? (k * core::kCyclePercent + keyTime + m_edit->phasePercent) / core::kCyclePercent * cs : keyTime;
    };
    std::vector<int> cycles{0};
    if (setMode) {
        cycles.clear();
        for (int k = static_cast<int>(std::floor(m_viewStart / cs)) - 1; k <= static_cast<int>(std::ceil(m_viewEnd / cs)); ++k)
            cycles.push_back(k);
    }
    // A curve's Bézier segments, each drawn exactly: a Bézier maps to a Bézier under the view's affine map.
    const auto pathOf = [&](const core::Curve& c) {
        QPainterPath path;
        for (int k : cycles) {
            for (std::size_t i = 0; i < c.segmentCount(); ++i) {
                const core::BezierSegment sg = c.segment(i);
                QPointF q[4];
                for (int j = 0; j < 4; ++j) q[j] = px(seconds(sg.x[static_cast<std::size_t>(j)], k), sg.y[static_cast<std::size_t>(j)]);
                if (i == 0) path.moveTo(q[0]);
                if (sg.interpolation == core::Interpolation::Cubic) path.cubicTo(q[1], q[2], q[3]);
                else if (sg.interpolation == core::Interpolation::Linear) path.lineTo(q[3]);
                else path.lineTo(QPointF(q[3].x(), q[0].y())), path.lineTo(q[3]);
            }
        }
        return path;
    };

    // The ghost: the curve as it was when editing began, and the RMS of the change.
    const double dt = frameTime();
    const double dpr = devicePixelRatioF();
    const int columns = std::max(1, static_cast<int>(std::lround(r.width() * dpr)));
    QColor ghostColour = palette().color(QPalette::Text);
    ghostColour.setAlpha(140);
    QPen ghostPen(ghostColour, 0.0, Qt::DotLine);
    ghostPen.setCosmetic(true);  // Qt's fast stroker: a dotted wide pen along 10 000 points cost 0.7 s
    p.setPen(ghostPen);
    p.setBrush(Qt::NoBrush);
    double sumSquares = 0.0;
    std::size_t count = 0;
    if (setMode) {
        p.drawPath(pathOf(m_edit->startCurve));
        for (int i = 0; i < 1000; ++i) {
            const double x = i * core::kCyclePercent / 1000.0;
            const double d = curve.evaluate(x) - m_edit->startCurve.evaluate(x);
            sumSquares += d * d;
            ++count;
        }
    } else {
        QPolygonF ghost;
        const double t0 = m_edit->first * dt;
        if ((m_viewEnd - m_viewStart) / dt > columns) {
            const auto cols = core::columnRanges(m_edit->ghost.data(), 1, m_edit->ghost.size(), t0, dt, m_viewStart,
                                                 m_viewEnd + 0.5 * dt, columns);
            for (int c = 0; c < columns; ++c) {
                const core::ColumnRange& cr = cols[static_cast<std::size_t>(c)];
                if (cr.count == 0) continue;
                const double x = r.left() + (c + 0.5) / dpr;
                const bool rising = cr.last >= cr.first;
                ghost << QPointF(x, px(0.0, cr.first).y()) << QPointF(x, px(0.0, rising ? cr.min : cr.max).y())
                      << QPointF(x, px(0.0, rising ? cr.max : cr.min).y()) << QPointF(x, px(0.0, cr.last).y());
            }
        } else {
            for (std::size_t i = 0; i < m_edit->ghost.size(); ++i)
                if (!std::isnan(m_edit->ghost[i])) ghost << px(t0 + static_cast<double>(i) * dt, m_edit->ghost[i]);
        }
        p.drawPolyline(ghost);
        for (std::size_t i = 0; i < m_edit->fitted.size(); ++i) {
            if (std::isnan(m_edit->ghost[i])) continue;
            const double d = curve.evaluate(t0 + static_cast<double>(i) * dt) - m_edit->fitted[i];
            sumSquares += d * d;
            ++count;
        }
    }
    const double rms = count ? std::sqrt(sumSquares / static_cast<double>(count)) : 0.0;
    const QFontMetricsF fm(p.font());
    const QString rmsText = setMode ? tr("dotted: the set's curve when editing began; RMS change %1").arg(degreesText(rms))
                            : m_edit->ghostIsCaptured ? tr("dotted: as captured; RMS change %1").arg(degreesText(rms))
                                                      : tr("dotted: before this editing; RMS change %1").arg(degreesText(rms));
    const QRectF rmsBox(r.right() - fm.horizontalAdvance(rmsText) - 8.0, r.top() + 1.0, fm.horizontalAdvance(rmsText) + 7.0,
                        fm.height());
    QColor ground = palette().color(QPalette::Base);
    ground.setAlpha(210);
    p.fillRect(rmsBox, ground);
    p.setPen(palette().color(QPalette::Text));
    p.drawText(QPointF(rmsBox.left() + 4.0, r.top() + fm.ascent() + 1.0), rmsText);

    // The keys' curve, thin over the angles it makes (a capture's differ by the fit's residual, at most its
    // tolerance). A cosmetic pen: Qt's fast stroker flattens the cubics itself; a 1.2 px pen sent the
    // path of 600 keys through the general stroker and took 200 ms a repaint.
    const QColor colour = sideColour(m_edit->dof.side);
    QPen keysPen(colour.darker(160), 0.0, Qt::SolidLine);
    keysPen.setCosmetic(true);
    p.setPen(keysPen);
    p.setBrush(Qt::NoBrush);
    p.drawPath(pathOf(curve));
    // Keys (diamonds; selected filled) and the handles of the selected ones.
    const auto& keys = curve.keys();
    const std::size_t n = keys.size();
    const double size = 5.0 * scale();
    const double span = setMode ? core::kCyclePercent : 0.0;  // a periodic curve's neighbours wrap
    for (std::size_t i = 0; i < n; ++i) {
        const bool sel = m_selectedKeys.count(i) > 0;
        const double prevGap = i > 0 ? keys[i].time - keys[i - 1].time
                                     : (setMode && n > 1 ? keys[0].time + span - keys[n - 1].time : 0.0);
        const double nextGap = i + 1 < n ? keys[i + 1].time - keys[i].time
                                         : (setMode && n > 1 ? keys[0].time + span - keys[i].time : 0.0);
        for (int k : cycles) {
            const double t = seconds(keys[i].time, k);
            if (t < m_viewStart - 1.0 || t > m_viewEnd + 1.0) continue;
            const QPointF at = px(t, keys[i].value);
            if (sel) {
                const auto [inSlope, outSlope] = curve.keySlopes(i);
                const double lenIn = (prevGap > 0 ? prevGap : nextGap) / 3.0, lenOut = (nextGap > 0 ? nextGap : prevGap) / 3.0;
                const QPointF hin = px(seconds(keys[i].time - lenIn, k), keys[i].value - inSlope * lenIn);
                const QPointF hout = px(seconds(keys[i].time + lenOut, k), keys[i].value + outSlope * lenOut);
                p.setPen(QPen(palette().color(QPalette::Text), 1.0));
                p.drawLine(hin, at);
                p.drawLine(at, hout);
                p.setBrush(palette().base());
                p.drawEllipse(hin, 3.0 * scale(), 3.0 * scale());
                p.drawEllipse(hout, 3.0 * scale(), 3.0 * scale());
            }
            QPolygonF diamond({QPointF(at.x(), at.y() - size), QPointF(at.x() + size, at.y()), QPointF(at.x(), at.y() + size),
                               QPointF(at.x() - size, at.y())});
            p.setPen(QPen(colour.darker(150), 1.2));
            p.setBrush(sel ? palette().color(QPalette::Highlight) : palette().color(QPalette::Base));
            p.drawPolygon(diamond);
        }
    }
    p.restore();
}

void ChartView::paintTimeAxis(QPainter& p) const {
    const QRectF r = plotRect(0);
    if (r.isEmpty()) return;
    const QFontMetricsF fm(p.font());
    const double y = height() - layoutFor(fm).axis + 4.0;
    p.setPen(palette().color(QPalette::Text));
    if (m_cyclePercent) return paintCycleAxis(p, y);
    const double span = m_viewEnd - m_viewStart;
    const double step = niceStep(span, std::max(2.0, r.width() / (fm.horizontalAdvance(QStringLiteral("000.00 s")) * 1.5)));
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    for (double t = std::ceil(m_viewStart / step) * step; t <= m_viewEnd + 1e-12; t += step) {
        const double x = r.left() + (t - m_viewStart) / span * r.width();
        p.drawLine(QPointF(x, y - 4.0), QPointF(x, y));
        const QString label = QString::number(t, 'f', decimals);
        p.drawText(QPointF(x - fm.horizontalAdvance(label) / 2.0, y + fm.ascent() + 1.0), label);
    }
    const QString unit = tr("time (s)");
    p.drawText(QPointF(r.right() + 6.0, y + fm.ascent() + 1.0), unit);
}

}  // namespace kinema::ui
