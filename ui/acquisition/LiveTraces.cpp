#include "ui/acquisition/LiveTraces.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QPainter>
#include <QPainterPath>

#include "ui/document/RangeStateStyle.h"
#include "ui/document/ViewStyle.h"
#include "ui/document/Vocabulary.h"

namespace kinema::ui {
namespace {

constexpr double kBorderlineMarginDeg = 5.0;  // as the table's default (core::ClinicalAnalysisOptions)
constexpr int kLaneGap = 6;
constexpr double kDataMarginDeg = 10.0;  // above and below the traces
constexpr double kNearLimitDeg = 30.0;   // a norm limit this close beyond the margin is shown
constexpr int kLeftMargin = 44;
constexpr int kRightMargin = 96;

core::Severity judge(const core::NormLimit& limit, double v) {
    const double below = limit.minDeg ? *limit.minDeg - v : -1.0;
    const double above = limit.maxDeg ? v - *limit.maxDeg : -1.0;
    const double beyond = std::max(below, above);
    if (beyond <= 0.0) return core::Severity::Within;
    return beyond <= kBorderlineMarginDeg ? core::Severity::Borderline : core::Severity::Outside;
}

QString laneTitle(core::ClinicalJoint joint, int slot) {
    return LiveTraces::tr("%1 %2", "a live lane's title: joint, degree of freedom")
        .arg(shownJointName(joint), shownDofName(joint, slot));
}

}  // namespace

LiveTraces::LiveTraces(QWidget* parent) : QWidget(parent) {
    m_lanes = {{core::ClinicalJoint::Hip, 0}, {core::ClinicalJoint::Knee, 0}, {core::ClinicalJoint::Ankle, 0}};
    setAttribute(Qt::WA_OpaquePaintEvent);
    setToolTip(tr("Live joint angles of the last seconds, left red and solid, right blue and dashed, "
                  "against the norm set's range (shaded). Outside the range the trace takes the table's colours."));
}

void LiveTraces::setLanes(std::vector<std::pair<core::ClinicalJoint, int>> lanes) {
    if (lanes.empty() || lanes == m_lanes) return;
    m_lanes = std::move(lanes);
    update();
}

void LiveTraces::setNormSet(std::shared_ptr<const core::NormSet> norms) {
    m_norms = std::move(norms);
    update();
}

void LiveTraces::setWindowSeconds(double seconds) {
    m_window = std::clamp(seconds, 1.0, 120.0);
    update();
}

void LiveTraces::push(double timeSeconds, const double* angles) {
    if (!m_samples.empty() && timeSeconds < m_samples.back().time) m_samples.clear();
    Sample s;
    s.time = timeSeconds;
    for (int c = 0; c < core::kAngleColumnCount; ++c) s.angles[static_cast<std::size_t>(c)] = static_cast<float>(angles[c]);
    m_samples.push_back(s);
    while (!m_samples.empty() && m_samples.front().time < timeSeconds - m_window) m_samples.pop_front();
    update();
}

void LiveTraces::clear() {
    m_samples.clear();
    update();
}

double LiveTraces::latest(int column) const {
    if (m_samples.empty() || column < 0 || column >= core::kAngleColumnCount)
        return std::numeric_limits<double>::quiet_NaN();
    return m_samples.back().angles[static_cast<std::size_t>(column)];
}

void LiveTraces::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    p.setRenderHint(QPainter::Antialiasing);
    const int lanes = static_cast<int>(m_lanes.size());
    const QFontMetrics fm(font());
    const int laneHeight = (height() - fm.height() - kLaneGap * (lanes + 1)) / std::max(1, lanes);
    if (laneHeight < fm.height() * 2 || width() < kLeftMargin + kRightMargin + 40) {
        p.setPen(palette().text().color());
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, tr("Too small for the live traces"));
        return;
    }
    const double tEnd = m_samples.empty() ? m_window : m_samples.back().time;
    const double tStart = tEnd - m_window;

    for (int lane = 0; lane < lanes; ++lane) {
        const auto [joint, slot] = m_lanes[static_cast<std::size_t>(lane)];
        const QRect box(kLeftMargin, kLaneGap + lane * (laneHeight + kLaneGap),
                        width() - kLeftMargin - kRightMargin, laneHeight);
        const core::NormLimit limit = m_norms ? m_norms->effectiveLimit(joint, slot) : core::NormLimit{};

        // The angle range: the data with a margin, widened to a norm limit that is near (so the band's
        // edge shows where the patient is close to it), never to a far one (it would flatten the trace).
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const Sample& s : m_samples)
            for (core::Side side : {core::Side::Left, core::Side::Right}) {
                const double v = s.angles[static_cast<std::size_t>(core::angleColumn(joint, side, slot))];
                if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
            }
        if (!std::isfinite(lo) || !std::isfinite(hi)) lo = -10.0, hi = 60.0;
        lo -= kDataMarginDeg, hi += kDataMarginDeg;
        if (limit.minDeg && *limit.minDeg < lo && *limit.minDeg > lo - kNearLimitDeg) lo = *limit.minDeg;
        if (limit.maxDeg && *limit.maxDeg > hi && *limit.maxDeg < hi + kNearLimitDeg) hi = *limit.maxDeg;
        const double pad = 0.08 * (hi - lo);
        lo -= pad, hi += pad;
        const auto yOf = [&](double v) { return box.bottom() - (v - lo) / (hi - lo) * box.height(); };
        const auto xOf = [&](double t) { return box.left() + (t - tStart) / m_window * box.width(); };

        p.setPen(palette().mid().color());
        p.setBrush(Qt::NoBrush);
        p.drawRect(box);
        // The normal range, shaded.
        if (!limit.empty()) {
            const double top = yOf(std::min(hi, limit.maxDeg.value_or(hi))), bottom = yOf(std::max(lo, limit.minDeg.value_or(lo)));
            QColor band = rangeStateColor(RangeState::Within);
            band.setAlpha(50);
            p.fillRect(QRectF(box.left(), top, box.width(), bottom - top), band);
        }
        // Ticks.
        p.setPen(palette().text().color());
        const double step = niceStep(hi - lo, 3.0);
        for (double v = std::ceil(lo / step) * step; v <= hi; v += step) {
            const double y = yOf(v);
            p.setPen(QPen(palette().midlight().color(), 0));
            p.drawLine(QPointF(box.left(), y), QPointF(box.right(), y));
            p.setPen(palette().text().color());
            p.drawText(QRectF(0, y - fm.height() / 2.0, kLeftMargin - 4, fm.height()), Qt::AlignRight | Qt::AlignVCenter,
                       QString::number(v, 'f', 0) + QChar(0x00B0));
        }
        p.drawText(box.adjusted(6, 2, -6, 0), Qt::AlignLeft | Qt::AlignTop, laneTitle(joint, slot));

        // The traces: each side solid or dashed in its colour, the parts outside the range over a halo in
        // the severity colour.
        for (core::Side side : {core::Side::Left, core::Side::Right}) {
            const int column = core::angleColumn(joint, side, slot);
            QPainterPath path;
            bool open = false;
            for (const Sample& s : m_samples) {
                const double v = s.angles[static_cast<std::size_t>(column)];
                if (!std::isfinite(v)) {
                    open = false;
                    continue;
                }
                const QPointF pt(xOf(s.time), yOf(v));
                if (open) path.lineTo(pt); else path.moveTo(pt);
                open = true;
                if (!limit.empty()) {
                    const core::Severity sev = judge(limit, v);
                    if (sev != core::Severity::Within) {
                        p.setPen(Qt::NoPen);
                        p.setBrush(rangeStateColor(core::toRangeState(sev)));
                        p.drawEllipse(pt, 3.0, 3.0);
                    }
                }
            }
            p.setBrush(Qt::NoBrush);
            p.setPen(QPen(sideColour(side), 1.6, side == core::Side::Left ? Qt::SolidLine : Qt::DashLine));
            p.drawPath(path);

            // The current value with its mark, at the right.
            const double now = latest(column);
            const QRectF label(box.right() + 6, box.top() + (side == core::Side::Left ? 0 : fm.height() + 2),
                               kRightMargin - 8, fm.height());
            QString text = (side == core::Side::Left ? tr("L") : tr("R")) + QLatin1Char(' ') +
                           (std::isfinite(now) ? degreesText(now) : QStringLiteral("–"));
            if (std::isfinite(now) && !limit.empty()) {
                const QString mark = rangeStateMark(core::toRangeState(judge(limit, now)));
                if (!mark.isEmpty()) text += QLatin1Char(' ') + mark;
            }
            p.setPen(sideColour(side));
            p.drawText(label, Qt::AlignLeft | Qt::AlignVCenter, text);
        }
    }
    // The time axis: seconds before now.
    p.setPen(palette().text().color());
    p.drawText(QRect(kLeftMargin, height() - fm.height() - 1, width() - kLeftMargin - kRightMargin, fm.height()),
               Qt::AlignRight, tr("last %1 s").arg(m_window, 0, 'f', 0));
}

}  // namespace kinema::ui
