#include "ui/report/ReportDialog.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDate>
#include <QDesktopServices>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QProgressDialog>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QTimer>
#include <QUrl>
#include <QVBoxLayout>

#include "core/Error.h"
#include "ui/document/Document.h"
#include "ui/document/GaitModel.h"

namespace kinema::ui {

namespace {
constexpr const char* kClinicianKey = "report/clinician";
constexpr const char* kFolderKey = "report/folder";
constexpr const char* kPaperKey = "report/paper";
constexpr const char* kOpenKey = "report/open";
}  // namespace

ReportDialog::ReportDialog(Document* document, GaitModel* gait, QWidget* parent)
    : QDialog(parent), m_document(document), m_gait(gait) {
    setWindowTitle(tr("Export report"));
    QSettings settings;
    const ReportFields kept = document->reportFields();
    auto line = [this](const QString& text, const QString& placeholder) {
        auto* e = new QLineEdit(text, this);
        e->setPlaceholderText(placeholder);
        connect(e, &QLineEdit::textChanged, this, &ReportDialog::scheduleRefresh);
        return e;
    };
    m_patient = line(kept.patient, tr("name or ID"));
    m_birth = line(kept.birth, tr("date of birth or age"));
    m_session = line(kept.sessionDate.isEmpty() ? QDate::currentDate().toString(Qt::ISODate) : kept.sessionDate, tr("YYYY-MM-DD"));
    m_clinician = line(kept.clinician.isEmpty() ? settings.value(kClinicianKey).toString() : kept.clinician, tr("your name"));
    m_notes = new QPlainTextEdit(kept.notes, this);
    m_notes->setPlaceholderText(tr("Findings, plan, anything the report should say"));
    m_notes->setTabChangesFocus(true);
    connect(m_notes, &QPlainTextEdit::textChanged, this, &ReportDialog::scheduleRefresh);
    m_paper = new QComboBox(this);
    m_paper->addItem(tr("A4"), QStringLiteral("a4"));
    m_paper->addItem(tr("Letter"), QStringLiteral("letter"));
    m_paper->setCurrentIndex(settings.value(kPaperKey).toString() == QStringLiteral("letter") ? 1 : 0);
    connect(m_paper, qOverload<int>(&QComboBox::currentIndexChanged), this, &ReportDialog::scheduleRefresh);
    m_gaitPages = new QCheckBox(tr("Gait pages (parameters, scores, cycles)"), this);
    m_gaitPages->setChecked(gait != nullptr);
    m_gaitPages->setEnabled(gait != nullptr);
    connect(m_gaitPages, &QCheckBox::toggled, this, &ReportDialog::scheduleRefresh);
    m_figures = new QCheckBox(tr("3D figures at the worst frames"), this);
    m_figures->setChecked(true);
    m_open = new QCheckBox(tr("Open the PDF when it is saved"), this);
    m_open->setChecked(settings.value(kOpenKey, true).toBool());

    auto* form = new QFormLayout;
    form->addRow(tr("&Patient:"), m_patient);
    form->addRow(tr("&Born / age:"), m_birth);
    form->addRow(tr("&Session date:"), m_session);
    form->addRow(tr("&Clinician:"), m_clinician);
    form->addRow(tr("&Notes:"), m_notes);
    form->addRow(tr("P&aper:"), m_paper);
    form->addRow(QString(), m_gaitPages);
    form->addRow(QString(), m_figures);
    form->addRow(QString(), m_open);

    m_preview = new QLabel(this);
    m_preview->setAlignment(Qt::AlignCenter);
    m_preview->setFrameShape(QFrame::StyledPanel);
    m_preview->setToolTip(tr("Page 1 as it will be saved"));
    m_pages = new QLabel(this);
    auto* previewBox = new QVBoxLayout;
    previewBox->addWidget(m_preview, 1);
    previewBox->addWidget(m_pages);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Save)->setText(tr("&Save PDF…"));
    connect(buttons, &QDialogButtonBox::accepted, this, &ReportDialog::save);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* top = new QHBoxLayout;
    top->addLayout(form, 1);
    top->addLayout(previewBox, 1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top, 1);
    layout->addWidget(buttons);

    m_refresh = new QTimer(this);
    m_refresh->setSingleShot(true);
    m_refresh->setInterval(250);
    connect(m_refresh, &QTimer::timeout, this, &ReportDialog::refresh);
    // Fits small screens: at most 90 % of the available height.
    if (const QScreen* screen = parent ? parent->screen() : QApplication::primaryScreen()) {
        const QRect avail = screen->availableGeometry();
        resize(std::min(1000, avail.width() * 9 / 10), std::min(760, avail.height() * 9 / 10));
    }
    // The fields stay with the document however the dialog closes.
    connect(this, &QDialog::finished, this, [this] { m_document->setReportFields(fields()); });
    refresh();
}

ReportDialog::~ReportDialog() = default;

ReportFields ReportDialog::fields() const {
    ReportFields f;
    f.patient = m_patient->text();
    f.birth = m_birth->text();
    f.sessionDate = m_session->text();
    f.clinician = m_clinician->text();
    f.notes = m_notes->toPlainText();
    return f;
}

ReportOptions ReportDialog::options() const {
    ReportOptions o;
    o.paper = m_paper->currentData().toString() == QStringLiteral("letter") ? Paper::Letter : Paper::A4;
    o.snapshots = m_figures->isChecked();
    return o;
}

void ReportDialog::scheduleRefresh() {
    m_report.reset();
    m_refresh->start();
}

const Report* ReportDialog::report() {
    if (!m_report) {
        ReportOptions preview = options();
        preview.snapshots = false;  // page 1 has none; the saved report draws them
        m_report = std::make_unique<Report>(m_document, m_gaitPages->isChecked() ? m_gait : nullptr, fields(), preview);
    }
    return m_report.get();
}

void ReportDialog::refresh() {
    try {
        const Report* r = report();
        const int width = std::max(240, m_preview->width() - 8);
        m_previewImage = r->pageImage(0, width * devicePixelRatio());
        QPixmap pixmap = QPixmap::fromImage(m_previewImage);
        pixmap.setDevicePixelRatio(devicePixelRatioF());
        m_preview->setPixmap(pixmap.scaled(m_preview->size() * devicePixelRatioF(), Qt::KeepAspectRatio, Qt::SmoothTransformation));
        QStringList titles;
        for (int i = 0; i < r->pageCount(); ++i) titles << r->pageTitle(i);
        m_pages->setText((r->pageCount() == 1 ? tr("1 page: %1") : tr("%1 pages: %2").arg(r->pageCount()))
                             .arg(titles.join(QStringLiteral(", "))));
        m_pages->setWordWrap(true);
    } catch (const std::exception& e) {
        m_preview->setText(QString::fromStdString(e.what()));
    }
}

QImage ReportDialog::previewImage() const { return m_previewImage; }

bool ReportDialog::saveTo(const QString& path) {
    QProgressDialog progress(tr("Writing the report…"), tr("Cancel"), 0, 1, this);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(300);
    try {
        QApplication::setOverrideCursor(Qt::WaitCursor);
        const Report full(m_document, m_gaitPages->isChecked() ? m_gait : nullptr, fields(), options());
        QApplication::restoreOverrideCursor();
        full.write(path, [&progress](int done, int total) {
            progress.setMaximum(total);
            progress.setValue(done);
            QApplication::processEvents();
            return !progress.wasCanceled();
        });
    } catch (const CancelledError&) {
        if (QApplication::overrideCursor()) QApplication::restoreOverrideCursor();
        return false;
    } catch (const std::exception& e) {
        if (QApplication::overrideCursor()) QApplication::restoreOverrideCursor();
        QMessageBox::critical(this, tr("Could not write the report"), QString::fromStdString(e.what()));
        return false;
    }
    return true;
}

void ReportDialog::save() {
    QSettings settings;
    const QString base = QFileInfo(m_document->filePath().isEmpty() ? m_document->displayName() : m_document->filePath())
                             .completeBaseName()
                             .replace(QLatin1Char(':'), QLatin1Char('-'));
    const QString folder = settings.value(kFolderKey, QDir::homePath()).toString();
    QString path = QFileDialog::getSaveFileName(this, tr("Save the report"), QDir(folder).filePath(base + QStringLiteral("-report.pdf")),
                                                tr("PDF report (*.pdf)"));
    if (path.isEmpty()) return;
    if (!path.endsWith(QStringLiteral(".pdf"), Qt::CaseInsensitive)) path += QStringLiteral(".pdf");
    m_document->setReportFields(fields());
    settings.setValue(kClinicianKey, m_clinician->text());
    settings.setValue(kFolderKey, QFileInfo(path).absolutePath());
    settings.setValue(kPaperKey, m_paper->currentData());
    settings.setValue(kOpenKey, m_open->isChecked());
    if (!saveTo(path)) return;
    if (m_open->isChecked()) QDesktopServices::openUrl(QUrl::fromLocalFile(path));
    accept();
}

}  // namespace kinema::ui
