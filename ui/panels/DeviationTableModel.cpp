#include "ui/panels/DeviationTableModel.h"

#include <cmath>

#include <QBrush>
#include <QFont>

#include "core/Rounding.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/Vocabulary.h"

namespace kinema::ui {
namespace {

/// A normal bound as the file has it (C locale), for the copied text.
QString bound(const std::optional<double>& v) { return v ? QString::number(*v, 'f', 0) : QStringLiteral("–"); }
/// A normal bound on screen (the user's locale).
QString shownBound(const std::optional<double>& v) { return v ? localNumber(*v, 0) : QStringLiteral("–"); }

const char* kPlaneNames[3] = {QT_TRANSLATE_NOOP("kinema::ui::DeviationTableModel", "Sagittal"),
                              QT_TRANSLATE_NOOP("kinema::ui::DeviationTableModel", "Frontal"),
                              QT_TRANSLATE_NOOP("kinema::ui::DeviationTableModel", "Transverse")};

}  // namespace

DeviationTableModel::DeviationTableModel(QObject* parent) : QAbstractTableModel(parent) {}

int DeviationTableModel::rowOf(core::ClinicalJoint joint, core::Side side) const {
    for (std::size_t r = 0; r < m_rows.size(); ++r)
        if (m_rows[r].joint == joint && m_rows[r].side == side) return static_cast<int>(r);
    return -1;
}

void DeviationTableModel::setAnalysis(std::shared_ptr<const MotionAnalysis> analysis) {
    beginResetModel();
    m_analysis = std::move(analysis);
    m_rows.clear();
    if (m_analysis) {
        const auto& rows = m_analysis->report().rows;
        for (core::ClinicalJoint cj : core::kAllClinicalJoints)
            for (core::Side side : core::kBothSides) {
                Row row{cj, side, {-1, -1, -1}};
                bool any = false;
                for (std::size_t i = 0; i < rows.size(); ++i)
                    if (rows[i].dof.joint == cj && rows[i].dof.side == side) {
                        row.reportRow[static_cast<std::size_t>(rows[i].dof.slot)] = static_cast<int>(i);
                        any = true;
                    }
                if (any) m_rows.push_back(row);
            }
    }
    endResetModel();
}

int DeviationTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}

int DeviationTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : 5; }

const core::DeviationRow* DeviationTableModel::rowOf(const QModelIndex& index) const {
    if (!m_analysis || !index.isValid() || index.row() >= static_cast<int>(m_rows.size())) return nullptr;
    const Row& row = m_rows[static_cast<std::size_t>(index.row())];
    int slot = index.column() - kFirstDofColumn;
    if (slot < 0) {  // Joint / Side column: the worst DOF of the row
        double worst = -1.0;
        for (int s = 0; s < 3; ++s) {
            const int r = row.reportRow[static_cast<std::size_t>(s)];
            if (r >= 0 && m_analysis->report().rows[static_cast<std::size_t>(r)].worstExceedanceDeg > worst) {
                worst = m_analysis->report().rows[static_cast<std::size_t>(r)].worstExceedanceDeg;
                slot = s;
            }
        }
        if (slot < 0) return nullptr;
    }
    const int r = row.reportRow[static_cast<std::size_t>(slot)];
    return r < 0 ? nullptr : &m_analysis->report().rows[static_cast<std::size_t>(r)];
}

std::optional<core::DofId> DeviationTableModel::dofAt(const QModelIndex& index) const {
    const core::DeviationRow* r = rowOf(index);
    if (!r) return std::nullopt;
    return r->dof;
}

std::optional<int> DeviationTableModel::worstFrameAt(const QModelIndex& index) const {
    const core::DeviationRow* r = rowOf(index);
    if (!r) return std::nullopt;
    return static_cast<int>(r->worstExceedanceDeg > 0.0 ? r->worstFrame : r->maxFrame);
}

RangeState DeviationTableModel::stateAt(const QModelIndex& index) const {
    const core::DeviationRow* r = rowOf(index);
    return r ? core::toRangeState(r->severity) : RangeState::NotAnalysed;
}

QString DeviationTableModel::cellText(const core::DeviationRow& r) const {
    QString text = QStringLiteral("%1 … %2   [%3 … %4]")
                       .arg(localNumber(r.minDeg, 1), localNumber(r.maxDeg, 1), shownBound(r.effective.minDeg),
                            shownBound(r.effective.maxDeg));
    const RangeState s = core::toRangeState(r.severity);
    if (r.worstExceedanceDeg > 0.0) text += QStringLiteral("   %1 +%2°").arg(rangeStateMark(s), localNumber(r.worstExceedanceDeg, 1));
    else text += QStringLiteral("   ") + rangeStateMark(RangeState::Within);
    return text;
}

QVariant DeviationTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || !m_analysis) return {};
    const Row& row = m_rows[static_cast<std::size_t>(index.row())];
    const core::DeviationRow* r = rowOf(index);
    const bool dofColumn = index.column() >= kFirstDofColumn;
    switch (role) {
        case Qt::DisplayRole:
            if (index.column() == kJointColumn) return vocabulary(core::toString(row.joint));
            if (index.column() == kSideColumn) return shownSideName(row.side);
            return r ? cellText(*r) : tr("no norm");
        case kSortRole:
            if (!dofColumn) return data(index, Qt::DisplayRole);
            return r ? r->worstExceedanceDeg : -1.0;
        case Qt::BackgroundRole:
            if (!dofColumn || !r) return {};
            // Within: pale; borderline: the palette's orange, lightened; outside: full vermilion, white bold text.
            if (r->severity == core::Severity::Outside) return QBrush(rangeStateColor(RangeState::Outside));
            return QBrush(rangeStateColor(core::toRangeState(r->severity)).lighter(r->severity == core::Severity::Within ? 150 : 130));
        case Qt::ForegroundRole:
            if (dofColumn && r && r->severity == core::Severity::Outside) return QBrush(Qt::white);
            return {};
        case Qt::FontRole:
            if (dofColumn && r && r->severity == core::Severity::Outside) {
                QFont bold;
                bold.setBold(true);
                return bold;
            }
            return {};
        case Qt::ToolTipRole: {
            if (!r) return {};
            const double ft = m_analysis->report().frameTimeSeconds;
            QString tip = tr("<b>%1 %2</b> — %3<br>observed %4° (frame %5) … %6° (frame %7)<br>normal %8 … %9° (%10)")
                              .arg(shownJointSide(row.joint, row.side), shownDofName(row.joint, r->dof.slot),
                                   rangeStateName(core::toRangeState(r->severity)), localNumber(r->minDeg, 1))
                              .arg(r->minFrame + 1)
                              .arg(localNumber(r->maxDeg, 1))
                              .arg(r->maxFrame + 1)
                              .arg(shownBound(r->effective.minDeg), shownBound(r->effective.maxDeg),
                                   vocabulary(m_analysis->norms().name).toHtmlEscaped());
            if (r->episodes.empty()) {
                tip += tr("<br>no episode outside the normal range");
            } else {
                tip += tr("<br>%n frame(s) outside (%1 %), ", "", static_cast<int>(r->framesOutside))
                           .arg(localNumber(r->framesOutsidePct, 1)) +
                       tr("%n episode(s):", "", static_cast<int>(r->episodes.size()));
                int shown = 0;
                for (const auto& e : r->episodes) {
                    if (++shown > 12) {
                        tip += QStringLiteral("<br>…");
                        break;
                    }
                    tip += tr("<br>&nbsp;%1–%2 s: peak %3° (+%4°) at frame %5")
                               .arg(localNumber(static_cast<double>(e.startFrame) * ft, 2),
                                    localNumber(static_cast<double>(e.endFrame + 1) * ft, 2),
                                    localNumber(e.peakValueDeg, 1), localNumber(e.peakExceedanceDeg, 1))
                               .arg(e.peakFrame + 1);
                }
            }
            tip += tr("<br><i>Click to go to the worst frame.</i>");
            return tip;
        }
        case Qt::AccessibleTextRole:
            return r ? rangeStateName(core::toRangeState(r->severity)) : QVariant();
        default: return {};
    }
}

QVariant DeviationTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return QAbstractTableModel::headerData(section, orientation, role);
    if (section == kJointColumn) return tr("Joint");
    if (section == kSideColumn) return tr("Side");
    const int slot = section - kFirstDofColumn;
    return tr("%1  (min … max  [normal]  worst)").arg(tr(kPlaneNames[slot]));
}

QString DeviationTableModel::toText() const {
    QString out = QStringLiteral("joint\tside\tdof\tmin_deg\tmax_deg\tnormal_min_deg\tnormal_max_deg\tworst_exceedance_deg\tworst_frame\tseverity\n");
    if (!m_analysis) return out;
    for (const auto& r : m_analysis->report().rows)
        out += QStringLiteral("%1\t%2\t%3\t%4\t%5\t%6\t%7\t%8\t%9\t%10\n")
                   .arg(QString::fromStdString(std::string(core::toString(r.dof.joint))))
                   .arg(QString::fromStdString(std::string(core::toString(r.dof.side))))
                   .arg(QString::fromStdString(std::string(core::dofName(r.dof.joint, r.dof.slot))))
                   .arg(r.minDeg, 0, 'f', 2).arg(r.maxDeg, 0, 'f', 2)
                   .arg(bound(r.effective.minDeg), bound(r.effective.maxDeg))
                   .arg(r.worstExceedanceDeg, 0, 'f', 2).arg(r.worstFrame + 1)
                   .arg(QString::fromStdString(std::string(core::toString(r.severity))));
    return out;
}

}  // namespace kinema::ui
