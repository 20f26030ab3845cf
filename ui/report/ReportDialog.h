#pragma once
// File ▸ Export report: the patient and session fields (kept with the document; the clinician's name also in
// QSettings "report/clinician"), the paper, whether to include the gait pages and the 3D figures, and a
// preview of page 1 that follows what is typed. Save writes the PDF (progress and Cancel per page,
// atomically) and opens it in the desktop's viewer when asked.

#include <memory>

#include <QDialog>

#include "ui/report/ReportWriter.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QTimer;

namespace kinema::ui {

class Document;
class GaitModel;

class ReportDialog : public QDialog {
    Q_OBJECT
public:
    /// `gait` may be null. The document must have an analysis.
    ReportDialog(Document* document, GaitModel* gait, QWidget* parent = nullptr);
    ~ReportDialog() override;

    /// The fields as typed.
    ReportFields fields() const;
    ReportOptions options() const;
    /// The report as it would be saved now (made on demand; null while the fields changed and it was not
    /// remade yet).
    const Report* report();
    /// Writes the report to `path` (progress dialog with Cancel). False when cancelled or failed (then a
    /// message box says why; nothing is written).
    bool saveTo(const QString& path);
    /// The preview's page image (tests).
    QImage previewImage() const;

private:
    void scheduleRefresh();
    void refresh();
    void save();

    Document* m_document;
    GaitModel* m_gait;
    std::unique_ptr<Report> m_report;
    QLineEdit* m_patient;
    QLineEdit* m_birth;
    QLineEdit* m_session;
    QLineEdit* m_clinician;
    QPlainTextEdit* m_notes;
    QComboBox* m_paper;
    QCheckBox* m_gaitPages;
    QCheckBox* m_figures;
    QCheckBox* m_open;
    QLabel* m_preview;
    QLabel* m_pages;
    QTimer* m_refresh;
    QImage m_previewImage;
};

}  // namespace kinema::ui
