#pragma once
// The deviation panel: norm set chooser, the sortable deviation table and "Copy as text".

#include <memory>
#include <optional>
#include <utility>

#include <QWidget>

#include "core/ClinicalAngles.h"

class QComboBox;
class QLabel;
class QSortFilterProxyModel;
class QTableView;

namespace kinema::ui {

class DeviationTableModel;
class MotionAnalysis;

class DeviationPanel : public QWidget {
    Q_OBJECT
public:
    explicit DeviationPanel(QWidget* parent = nullptr);

    void setAnalysis(std::shared_ptr<const MotionAnalysis> analysis);
    /// The document has no analysis yet because it is being computed: says so instead of "none".
    void showAnalysing();
    DeviationTableModel& model() { return *m_model; }
    QTableView& view() { return *m_view; }
    QComboBox& normChooser() { return *m_norms; }
    /// Selects the norm set `id` in the chooser (emits normSetChosen when it changed).
    void setCurrentNormSet(const QString& id);
    /// Selects the row of a joint-side (a joint picked in the 3D view); clears the selection when the
    /// table has no such row. Emits nothing.
    void selectJointRow(core::ClinicalJoint joint, core::Side side);
    void clearJointRow();
    /// The joint-side of the selected row, if one is selected.
    std::optional<std::pair<core::ClinicalJoint, core::Side>> selectedJointRow() const;
    /// Copies the table as tab-separated text to the clipboard.
    void copyAsText();

signals:
    void normSetChosen(const QString& id);
    /// A cell was clicked: the DOF and its worst frame.
    void dofActivated(const core::DofId& dof, int frame);

private:
    DeviationTableModel* m_model;
    QSortFilterProxyModel* m_proxy;
    QTableView* m_view;
    QComboBox* m_norms;
    QLabel* m_status;
};

}  // namespace kinema::ui
