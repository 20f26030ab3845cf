#pragma once
// The deviation panel: norm set chooser, the sortable deviation table, "Copy as text", and a caption
// saying what the numbers rest on: the neutral, the user's analysis choices, the analysis's notes (roles
// found from the shape, the cross-checks), the norm set and the frames analysed.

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
class ViewState;

/// The caption of `analysis` (rich text): "Neutral: ...", the choices, at most `shownNotes` notes (then
/// "… N more"), the norm set, the frames analysed and the margins.
QString deviationCaption(const MotionAnalysis& analysis, int shownNotes = 3);
/// Every note of `analysis` and the norm set's caveat, one per line (rich text, for the tooltip).
QString deviationCaptionDetails(const MotionAnalysis& analysis);

/// With a view state, a view of it: the chooser shows and sets its norm set, the selected joint-side's row
/// is selected, and a click on a cell selects that DOF, stops playback and goes to its worst frame.
class DeviationPanel : public QWidget {
    Q_OBJECT
public:
    /// `viewState` (not owned; must outlive this) may be null: the panel then only shows and signals.
    explicit DeviationPanel(ViewState* viewState = nullptr, QWidget* parent = nullptr);

    /// Shows `analysis`; when null, `failure` says why (the analysis's own message), else a default.
    void setAnalysis(std::shared_ptr<const MotionAnalysis> analysis, const QString& failure = {});
    /// The document has no analysis yet because it is being computed: says so instead of "none".
    void showAnalysing();
    DeviationTableModel& model() { return *m_model; }
    QTableView& view() { return *m_view; }
    QComboBox& normChooser() { return *m_norms; }
    /// The caption below the table (rich text; its tooltip holds every note in full).
    QLabel& caption() { return *m_status; }
    /// Above the table while roles the table needs were not found: which ones, and a "Map joints…" button
    /// (hidden otherwise).
    QWidget& missingRoles() { return *m_missingRow; }
    /// Selects the norm set `id` in the chooser (emits normSetChosen when it changed).
    void setCurrentNormSet(const QString& id);
    /// Selects the row of a joint-side (the view state does, for a joint picked in the 3D view); clears
    /// the selection when the table has no such row. Emits nothing.
    void selectJointRow(core::ClinicalJoint joint, core::Side side);
    void clearJointRow();
    /// The joint-side of the selected row, if one is selected.
    std::optional<std::pair<core::ClinicalJoint, core::Side>> selectedJointRow() const;
    /// Copies the table as tab-separated text to the clipboard.
    void copyAsText();

signals:
    /// The user chose norm set `id` in the chooser (the view state's norm set is set already).
    void normSetChosen(const QString& id);
    /// A cell was clicked: the DOF and its worst frame (the view state shows them already).
    void dofActivated(const core::DofId& dof, int frame);
    /// "Map joints…" was clicked (with a view state, the panel opens Analysis ▸ Map joints… itself).
    void mapJointsRequested();

private:
    /// Selects the row of the view state's selection.
    void showSelection();
    /// Shows or hides the missing-roles row for `analysis` (null: the analysis failed with `failure`).
    void showMissingRoles(const MotionAnalysis* analysis, const QString& failure);

    ViewState* m_viewState;
    DeviationTableModel* m_model;
    QSortFilterProxyModel* m_proxy;
    QTableView* m_view;
    QComboBox* m_norms;
    QLabel* m_status;
    QWidget* m_missingRow;
    QLabel* m_missingText;
};

}  // namespace kinema::ui
