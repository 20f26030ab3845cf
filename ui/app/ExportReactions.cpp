#include "ui/app/ExportReactions.h"

#include <algorithm>
#include <cmath>

#include <QApplication>
#include <QCheckBox>
#include <QCoreApplication>
#include <QComboBox>
#include <QDesktopServices>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QStatusBar>
#include <QUrl>

#include "core/Error.h"
#include "ui/app/MainWindow.h"
#include "ui/document/Document.h"
#include "ui/document/FileLoader.h"
#include "ui/document/GaitModel.h"
#include "ui/document/MotionAnalysis.h"
#include "ui/document/ViewState.h"
#include "ui/report/ImageExport.h"
#include "ui/scene/SceneView.h"
#include "ui/document/Vocabulary.h"

namespace kinema::ui {
namespace {

const QString kFolderKey = QStringLiteral("export/lastFolder");
const QString kImageSizeKey = QStringLiteral("export/imageSize");
const QString kAnimationSizeKey = QStringLiteral("export/animationSize");
const QString kOpenKey = QStringLiteral("export/openWhenDone");

/// A file-name stem from the document: "walk" for walk.bvh, "demo-normal-walking" for a demo.
QString baseName(const Document& document) {
    if (!document.filePath().isEmpty()) return QFileInfo(document.filePath()).completeBaseName();
    QString name = document.displayName().toLower();
    name.replace(QRegularExpression(QStringLiteral("[^a-z0-9]+")), QStringLiteral("-"));
    return name.isEmpty() ? QStringLiteral("kinema") : name;
}

QString sizeText(QSize s) {
    return QStringLiteral("%1x%2").arg(s.width()).arg(s.height());
}

QSize parseSizeText(const QString& text) {
    const QStringList parts = text.split(QLatin1Char('x'));
    if (parts.size() != 2) return {};
    return {parts[0].toInt(), parts[1].toInt()};
}

/// A size chooser: presets, plus width and height fields for any other size.
class SizeChooser : public QWidget {
    Q_DECLARE_TR_FUNCTIONS(kinema::ui::SizeChooser)  // no Q_OBJECT here (no signals): tr() in its own context

public:
    SizeChooser(const std::vector<std::pair<QString, QSize>>& presets, QSize initial, QWidget* parent)
        : QWidget(parent), m_presets(presets) {
        auto* row = new QHBoxLayout(this);
        row->setContentsMargins(0, 0, 0, 0);
        m_combo = new QComboBox(this);
        m_combo->setObjectName(QStringLiteral("exportSize"));
        for (const auto& [label, size] : presets) m_combo->addItem(label);
        m_combo->addItem(tr("Other size"));
        m_width = new QSpinBox(this);
        m_width->setObjectName(QStringLiteral("exportWidth"));
        m_height = new QSpinBox(this);
        m_height->setObjectName(QStringLiteral("exportHeight"));
        for (QSpinBox* s : {m_width, m_height}) {
            s->setRange(16, kMaxExportSide);
            s->setSuffix(tr(" px"));
        }
        row->addWidget(m_combo, 1);
        row->addWidget(m_width);
        row->addWidget(new QLabel(QStringLiteral("×"), this));
        row->addWidget(m_height);
        int index = static_cast<int>(presets.size());
        for (std::size_t i = 0; i < presets.size(); ++i)
            if (presets[i].second == initial) index = static_cast<int>(i);
        m_width->setValue(initial.width());
        m_height->setValue(initial.height());
        m_combo->setCurrentIndex(index);
        sync();
        connect(m_combo, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] { sync(); });
    }
    QSize size() const { return {m_width->value(), m_height->value()}; }

private:
    void sync() {
        const auto i = static_cast<std::size_t>(m_combo->currentIndex());
        const bool custom = i >= m_presets.size();
        if (!custom) {
            m_width->setValue(m_presets[i].second.width());
            m_height->setValue(m_presets[i].second.height());
        }
        m_width->setEnabled(custom);
        m_height->setEnabled(custom);
    }
    std::vector<std::pair<QString, QSize>> m_presets;
    QComboBox* m_combo;
    QSpinBox* m_width;
    QSpinBox* m_height;
};

/// A file field with a Browse button (a save dialog with `filters`).
class FileField : public QWidget {
    Q_DECLARE_TR_FUNCTIONS(kinema::ui::FileField)

public:
    FileField(const QString& path, const QString& filters, QWidget* parent)
        : QWidget(parent), m_filters(filters) {
        auto* row = new QHBoxLayout(this);
        row->setContentsMargins(0, 0, 0, 0);
        m_edit = new QLineEdit(path, this);
        m_edit->setObjectName(QStringLiteral("exportPath"));
        m_edit->setMinimumWidth(360);
        auto* browse = new QPushButton(tr("Browse…"), this);
        row->addWidget(m_edit, 1);
        row->addWidget(browse);
        connect(browse, &QPushButton::clicked, this, [this] {
            const QString chosen =
                QFileDialog::getSaveFileName(this, tr("Export to"), m_edit->text(), m_filters);
            if (!chosen.isEmpty()) m_edit->setText(chosen);
        });
    }
    QString path() const { return m_edit->text().trimmed(); }
    QLineEdit& edit() { return *m_edit; }

private:
    QString m_filters;
    QLineEdit* m_edit;
};

/// Whether `path` is worth trying: not empty; an existing file only after the user agrees to replace it.
bool confirmTarget(QWidget* parent, const QString& path, const QString& existing) {
    if (path.isEmpty()) return false;
    if (existing.isEmpty() || !QFileInfo::exists(existing)) return true;
    return QMessageBox::question(
               parent, QObject::tr("Replace the file?"),
               QObject::tr("%1 exists. Replace it?").arg(QDir::toNativeSeparators(existing)),
               QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel) == QMessageBox::Yes;
}

void finishExport(MainWindow& window, const QString& file, bool open) {
    ExportSettings::setLastFolder(QFileInfo(file).absolutePath());
    window.statusBar()->showMessage(QObject::tr("Exported %1.").arg(QDir::toNativeSeparators(file)), 8000);
    if (open) QDesktopServices::openUrl(QUrl::fromLocalFile(QFileInfo(file).absoluteFilePath()));
}

FigureOptions viewFigure(MainWindow& window) {
    FigureOptions options;
    options.model = window.sceneView().bodyModel();
    options.camera = window.sceneView().scene().cameraPreset();
    options.shadow = window.sceneView().shadowVisible();
    return options;
}

bool enabledFor(MainWindow& window) {
    return window.document().hasContent() && !window.isLoading();
}

}  // namespace

QString ExportSettings::lastFolder() {
    return QSettings().value(kFolderKey, QDir::homePath()).toString();
}

void ExportSettings::setLastFolder(const QString& folder) {
    QSettings().setValue(kFolderKey, folder);
}

namespace {

/// The end of both export dialogs: "Open when done" (remembered) and Export / Cancel. Returns the check box.
QCheckBox* addOpenAndButtons(QFormLayout& form, QDialog& dialog, const QSettings& settings) {
    auto* open = new QCheckBox(QObject::tr("Open when done"), &dialog);
    open->setObjectName(QStringLiteral("exportOpen"));
    open->setChecked(settings.value(kOpenKey, false).toBool());
    form.addRow(open);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    buttons->button(QDialogButtonBox::Ok)->setText(QObject::tr("Export"));
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    form.addRow(buttons);
    return open;
}

}  // namespace

ExportReaction::ExportReaction(QAction* action, MainWindow& window) : Reaction(action), m_window(window) {
    updateOn(&window.document(), &Document::contentReset);
    updateOn(&window.loader(), &FileLoader::loaded);
    updateOn(&window.loader(), &FileLoader::failed);
    updateOn(&window.loader(), &FileLoader::cancelled);
    updateOn(&window.loader(), &FileLoader::progressChanged);
    updateEnabledState();
}

void ExportReaction::updateEnabledState() { action()->setEnabled(enabledFor(m_window)); }

void ExportImageReaction::onTriggered() {
    Document& doc = m_window.document();
    if (!doc.hasContent()) return;
    QSettings settings;
    QDialog dialog(&m_window);
    dialog.setObjectName(QStringLiteral("exportImageDialog"));
    dialog.setWindowTitle(tr("Export image"));
    auto* form = new QFormLayout(&dialog);
    auto* what = new QComboBox(&dialog);
    what->setObjectName(QStringLiteral("exportWhat"));
    what->addItem(tr("3D view (%1, %2 camera)")
                      .arg(bodyModelName(m_window.sceneView().bodyModel()),
                           cameraPresetName(m_window.sceneView().scene().cameraPreset())));
    what->addItem(tr("Chart"));
    what->addItem(tr("Deviation table"));
    if (!doc.analysis()) {
        // The chart and the table show the analysis: without one there is only the figure.
        if (auto* items = qobject_cast<QStandardItemModel*>(what->model()))
            for (int i : {1, 2}) items->item(i)->setEnabled(false);
    }
    form->addRow(tr("Export:"), what);
    const QSize view = m_window.sceneView().size() * 2;
    const QSize remembered = parseSizeText(settings.value(kImageSizeKey).toString());
    auto* size = new SizeChooser({{tr("Twice the view (%1 × %2)").arg(view.width()).arg(view.height()), view},
                                  {tr("Full HD (1920 × 1080)"), {1920, 1080}},
                                  {tr("4K UHD (3840 × 2160)"), {3840, 2160}}},
                                 remembered.isValid() && !remembered.isEmpty() ? remembered : view, &dialog);
    form->addRow(tr("Size:"), size);
    const QString suggested =
        QDir(ExportSettings::lastFolder())
            .filePath(QStringLiteral("%1-frame%2.png").arg(baseName(doc)).arg(m_window.viewState().frame()));
    auto* file = new FileField(
        suggested, tr("PNG image (*.png);;JPEG image (*.jpg *.jpeg);;TIFF image (*.tif *.tiff)"), &dialog);
    form->addRow(tr("File:"), file);
    form->addRow(new QLabel(tr("The format follows the extension: .png, .jpg, .tif."), &dialog));
    QCheckBox* open = addOpenAndButtons(*form, dialog, settings);
    if (dialog.exec() != QDialog::Accepted) return;

    const QString path = file->path();
    if (!confirmTarget(&m_window, path, path)) return;
    settings.setValue(kImageSizeKey, sizeText(size->size()));
    settings.setValue(kOpenKey, open->isChecked());
    QApplication::setOverrideCursor(Qt::WaitCursor);
    try {
        const int frame = m_window.viewState().frame();
        QImage image;
        QString description;
        if (what->currentIndex() == 0) {
            const FigureOptions options = viewFigure(m_window);
            FigureRenderer renderer(doc, &m_window.gaitModel(), options);
            image = renderer.render(frame, size->size());
            description = figureDescription(doc, frame, options);
        } else if (what->currentIndex() == 1) {
            image = renderChart(doc, m_window.viewState(), &m_window.gaitModel(), size->size());
            description = tr("%1, joint angles over time, %2").arg(captureName(doc), frameText(doc, frame));
        } else {
            image = renderTable(doc, size->size());
            description = tr("%1, deviation table against %2")
                              .arg(captureName(doc), vocabulary(doc.analysis()->norms().name));
        }
        writeImage(path, image, description);
        QApplication::restoreOverrideCursor();
        finishExport(m_window, path, open->isChecked());
    } catch (const std::exception& e) {
        QApplication::restoreOverrideCursor();
        QMessageBox::critical(&m_window, tr("Could not export the image"), QString::fromStdString(e.what()));
    }
}

void ExportAnimationReaction::onTriggered() {
    Document& doc = m_window.document();
    if (!doc.hasContent()) return;
    ViewState& viewState = m_window.viewState();
    QSettings settings;
    QDialog dialog(&m_window);
    dialog.setObjectName(QStringLiteral("exportAnimationDialog"));
    dialog.setWindowTitle(tr("Export frames / animation"));
    auto* form = new QFormLayout(&dialog);

    // What to draw: all frames, the chosen range, or one gait cycle.
    struct Choice {
        FrameRange range;
        std::optional<core::GaitCycle> cycle;
    };
    std::vector<Choice> choices;
    auto* frames = new QComboBox(&dialog);
    frames->setObjectName(QStringLiteral("exportFrames"));
    const int n = doc.frameCount();
    const double ft = doc.frameTimeSeconds();
    frames->addItem(tr("All frames (1–%1, %2 s)").arg(n).arg((n - 1) * ft, 0, 'f', 2));
    choices.push_back({FrameRange{0, n - 1}, std::nullopt});
    const FrameRange chosen = viewState.range();
    if (!chosen.isEmpty()) {
        frames->addItem(tr("The chosen range (frames %1–%2)").arg(chosen.first + 1).arg(chosen.last + 1));
        choices.push_back({chosen, std::nullopt});
        frames->setCurrentIndex(1);
    }
    if (const auto gait = m_window.gaitModel().analysis()) {
        int counts[2] = {0, 0};
        for (const core::GaitCycle& c : gait->cycles) {
            const int number = ++counts[static_cast<int>(c.side)];
            frames->addItem(tr("Gait cycle: %1 %2 (%3–%4 s)")
                                .arg(c.side == core::Side::Left ? tr("left") : tr("right"))
                                .arg(number)
                                .arg(c.start * ft, 0, 'f', 2)
                                .arg(c.end * ft, 0, 'f', 2));
            choices.push_back({FrameRange{}, c});
        }
    }
    form->addRow(tr("Frames:"), frames);
    auto* format = new QComboBox(&dialog);
    format->setObjectName(QStringLiteral("exportFormat"));
    format->addItem(tr("Animated GIF (loops, for slides)"));
    format->addItem(tr("PNG sequence (name-0001.png, …)"));
    form->addRow(tr("Format:"), format);
    auto* fps = new QDoubleSpinBox(&dialog);
    fps->setObjectName(QStringLiteral("exportFps"));
    const double captureFps = 1.0 / ft;
    fps->setRange(1.0, std::min(50.0, captureFps));
    fps->setDecimals(1);
    fps->setValue(std::min(kDefaultAnimationFps, captureFps));
    fps->setSuffix(tr(" frames/s"));
    auto* everyFrame = new QCheckBox(tr("Every frame (%1 frames/s)").arg(captureFps, 0, 'g', 4), &dialog);
    everyFrame->setEnabled(false);
    auto* rateRow = new QWidget(&dialog);
    auto* rate = new QHBoxLayout(rateRow);
    rate->setContentsMargins(0, 0, 0, 0);
    rate->addWidget(fps);
    rate->addWidget(everyFrame);
    form->addRow(tr("Rate:"), rateRow);
    const QSize view = m_window.sceneView().size();
    const QSize remembered = parseSizeText(settings.value(kAnimationSizeKey).toString());
    auto* size = new SizeChooser(
        {{tr("480 × 270"), {480, 270}},
         {tr("640 × 360"), {640, 360}},
         {tr("960 × 540"), {960, 540}},
         {tr("1280 × 720"), {1280, 720}},
         {tr("The view's size (%1 × %2)").arg(view.width()).arg(view.height()), view}},
        remembered.isValid() && !remembered.isEmpty() ? remembered : QSize(480, 270), &dialog);
    form->addRow(tr("Size:"), size);
    const QString folder = ExportSettings::lastFolder();
    auto* file = new FileField(QDir(folder).filePath(baseName(doc) + QStringLiteral(".gif")),
                               tr("Animated GIF (*.gif);;PNG sequence (*.png)"), &dialog);
    form->addRow(tr("File:"), file);
    QCheckBox* open = addOpenAndButtons(*form, dialog, settings);
    // The format and the file's extension follow each other; a PNG sequence may take every frame.
    connect(format, QOverload<int>::of(&QComboBox::currentIndexChanged), &dialog, [=](int index) {
        const QFileInfo info(file->path());
        file->edit().setText(QDir(info.path())
                                 .filePath(info.completeBaseName() +
                                           (index == 0 ? QStringLiteral(".gif") : QStringLiteral(".png"))));
        everyFrame->setEnabled(index == 1);
        if (index == 0) everyFrame->setChecked(false);
        fps->setMaximum(index == 0 ? std::min(50.0, captureFps) : captureFps);
    });
    connect(everyFrame, &QCheckBox::toggled, fps, [fps](bool on) { fps->setEnabled(!on); });
    connect(&file->edit(), &QLineEdit::textChanged, &dialog, [format](const QString& text) {
        if (text.endsWith(QStringLiteral(".png"), Qt::CaseInsensitive)) format->setCurrentIndex(1);
        if (text.endsWith(QStringLiteral(".gif"), Qt::CaseInsensitive)) format->setCurrentIndex(0);
    });
    if (dialog.exec() != QDialog::Accepted) return;

    AnimationRequest request;
    request.path = file->path();
    request.size = size->size();
    request.figure = viewFigure(m_window);
    const Choice& choice = choices[static_cast<std::size_t>(std::max(0, frames->currentIndex()))];
    request.range = choice.range;
    request.cycle = choice.cycle;
    request.fps = everyFrame->isChecked() ? 0.0 : fps->value();
    settings.setValue(kAnimationSizeKey, sizeText(request.size));
    settings.setValue(kOpenKey, open->isChecked());
    const bool gif = request.path.endsWith(QStringLiteral(".gif"), Qt::CaseInsensitive);
    if (!confirmTarget(&m_window, request.path, gif ? request.path : sequencePath(request.path, 1, 1)))
        return;

    // Drawn here on the UI thread (VTK renders there), events processed between frames; the window is
    // blocked by the modal progress dialog, playback pauses, and a new document (a load finishing) cancels.
    const bool wasPlaying = viewState.isPlaying();
    viewState.setPlaying(false);
    QProgressDialog progress(tr("Exporting %1…").arg(QFileInfo(request.path).fileName()), tr("Cancel"), 0, 1,
                             &m_window);
    progress.setObjectName(QStringLiteral("exportProgress"));
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(0);
    bool replaced = false;
    const auto connection =
        connect(&doc, &Document::contentReset, &progress, [&replaced] { replaced = true; });
    QStringList written;
    try {
        written = exportAnimation(doc, &m_window.gaitModel(), request, [&](int done, int total) {
            progress.setMaximum(total);
            progress.setValue(done);
            progress.setLabelText(tr("Exporting %1: frame %2 of %3…")
                                      .arg(QFileInfo(request.path).fileName())
                                      .arg(done)
                                      .arg(total));
            QCoreApplication::processEvents();
            return !progress.wasCanceled() && !replaced;
        });
    } catch (const CancelledError&) {
        written.clear();
        m_window.statusBar()->showMessage(tr("Export cancelled; nothing was written."), 8000);
    } catch (const std::exception& e) {
        progress.close();
        QMessageBox::critical(&m_window, tr("Could not export the animation"),
                              QString::fromStdString(e.what()));
    }
    disconnect(connection);
    progress.close();
    if (wasPlaying && !replaced) viewState.setPlaying(true);
    if (!written.isEmpty()) finishExport(m_window, written.front(), open->isChecked());
}

void addExportActions(QMenu& fileMenu, MainWindow& window) {
    // Before the separator above Quit, after the save entries.
    const QList<QAction*> actions = fileMenu.actions();
    QAction* before = nullptr;
    for (int i = actions.size() - 1; i >= 0; --i)
        if (actions[i]->isSeparator()) {
            before = actions[i];
            break;
        }
    auto* image = new QAction(QObject::tr("Export &image…"), &fileMenu);
    image->setObjectName(QStringLiteral("exportImage"));
    image->setStatusTip(QObject::tr(
        "Save the 3D view (larger than the screen), the chart or the table as PNG, JPEG or TIFF"));
    new ExportImageReaction(image, window);
    auto* animation = new QAction(QObject::tr("Export &frames / animation…"), &fileMenu);
    animation->setObjectName(QStringLiteral("exportAnimation"));
    animation->setStatusTip(
        QObject::tr("Save the 3D figure over a range or a gait cycle as an animated GIF or PNG frames"));
    new ExportAnimationReaction(animation, window);
    fileMenu.insertSeparator(before);
    fileMenu.insertAction(before, image);
    fileMenu.insertAction(before, animation);
}

}  // namespace kinema::ui
