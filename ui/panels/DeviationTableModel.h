#pragma once
// The deviation table model: one row per clinical joint and side, columns Joint, Side and one per DOF
// (sagittal, frontal, transverse) showing the observed min/max, the normal range and the worst
// exceedance. Cells are coloured by severity and also carry a text mark; the tooltip lists the episodes.

#include <memory>
#include <optional>

#include <QAbstractTableModel>

#include "core/DeviationAnalysis.h"
#include "ui/document/RangeStateStyle.h"

namespace kinema::ui {

class MotionAnalysis;

class DeviationTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    static constexpr int kJointColumn = 0;
    static constexpr int kSideColumn = 1;
    static constexpr int kFirstDofColumn = 2;  ///< then slots 0, 1, 2
    /// Sort role: worst exceedance (degrees) for DOF cells, text otherwise.
    static constexpr int kSortRole = Qt::UserRole + 1;

    explicit DeviationTableModel(QObject* parent = nullptr);

    /// Shows `analysis` (null: empty table).
    void setAnalysis(std::shared_ptr<const MotionAnalysis> analysis);
    /// The analysis shown (null when none).
    std::shared_ptr<const MotionAnalysis> analysis() const { return m_analysis; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

    /// The DOF of a cell (DOF columns only; for the Joint and Side columns: the worst DOF of the row).
    std::optional<core::DofId> dofAt(const QModelIndex& index) const;
    /// The frame of the worst exceedance (or of the maximum when always within) of that DOF.
    std::optional<int> worstFrameAt(const QModelIndex& index) const;
    /// The report row a cell shows (DOF columns; for Joint and Side: the row's worst DOF); null for an
    /// empty or "no norm" cell.
    const core::DeviationRow* deviationAt(const QModelIndex& index) const { return rowOf(index); }
    /// Severity of a cell.
    RangeState stateAt(const QModelIndex& index) const;
    /// The row of a joint-side, -1 when the table has none.
    int rowOf(core::ClinicalJoint joint, core::Side side) const;
    /// The whole table as tab-separated text with a header line.
    QString toText() const;

private:
    struct Row {
        core::ClinicalJoint joint;
        core::Side side;
        std::array<int, 3> reportRow{-1, -1, -1};  ///< index into report().rows, -1 when no norm
    };
    const core::DeviationRow* rowOf(const QModelIndex& index) const;
    QString cellText(const core::DeviationRow& r) const;

    std::shared_ptr<const MotionAnalysis> m_analysis;
    std::vector<Row> m_rows;
};

}  // namespace kinema::ui
