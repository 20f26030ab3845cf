#pragma once
// File ▸ Export report… (Ctrl+Shift+R): the report dialog (ui/report/ReportDialog.h) on the open motion,
// enabled while it has an analysis.

class QMenu;

namespace kinema::ui {

class MainWindow;

/// Adds the action to the File menu, before Export image… when that is there.
void addReportAction(QMenu& menu, MainWindow& window);

}  // namespace kinema::ui
