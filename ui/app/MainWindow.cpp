#include "ui/app/MainWindow.h"

#include <algorithm>

#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QScreen>
#include <QScrollArea>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QHeaderView>
#include <QTableView>
#include <QToolBar>
#include <QVBoxLayout>

#include "core/ClinicalAnalysis.h"
#include "io/Bvh.h"
#include "ui/acquisition/AcquisitionModel.h"
#include "ui/acquisition/AcquisitionPanel.h"
#include "ui/app/AcquisitionReactions.h"
#include "ui/app/AnalysisReactions.h"
#include "ui/document/AnalysisUpdater.h"
#include "ui/panels/DeviationPanel.h"
#include "ui/document/Document.h"
#include "ui/panels/FileInfoPanel.h"
#include "ui/document/FileLoader.h"
#include "ui/document/GaitModel.h"
#include "ui/gait/CycleView.h"
#include "ui/gait/GaitEventStrip.h"
#include "ui/gait/GaitPanel.h"
#include "ui/panels/JointEditor.h"
#include "ui/document/NormLibrary.h"
#include "ui/document/Playback.h"
#include "ui/app/Reactions.h"
#include "ui/app/ChartReactions.h"
#include "ui/app/ExportReactions.h"
#include "ui/app/GaitReactions.h"
#include "ui/app/HelpReactions.h"
#include "ui/app/RecentFiles.h"
#include "ui/app/ReportReactions.h"
#include "ui/app/SettingsDialog.h"
#include "ui/app/StartPage.h"
#include "ui/chart/ChartView.h"
#include "ui/scene/SceneView.h"
#include "ui/panels/TimelineWidget.h"
#include "ui/app/ViewReactions.h"
#include "ui/app/WindowReactions.h"
#include "ui/document/ViewState.h"

static void initKinemaResources() { Q_INIT_RESOURCE(kinema_ui); }

namespace kinema::ui {

namespace {
constexpr int kDefaultWidth = 1560;       ///< the first start's window size (logical pixels), then fitted to the screen
constexpr int kDefaultHeight = 940;
constexpr int kDefaultTableHeight = 330;  ///< the bottom docks' first height
constexpr int kDefaultEditorWidth = 340;  ///< the right docks' first width
}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      m_document(new Document(this)),
      m_viewState(new ViewState(m_document, this)),
      m_playback(new Playback(m_viewState, this)),
      m_loader(new FileLoader(this)),
      m_analysis(new AnalysisUpdater(m_document, this)),
      m_gait(new GaitModel(m_document, this)),
      m_view(new SceneView(m_document, m_viewState, this)),
      m_timeline(new TimelineWidget(m_viewState, this)),
      m_deviations(new DeviationPanel(m_viewState, this)),
      m_editor(new JointEditor(m_document, m_viewState, this)),
      m_chart(new ChartView(m_document, m_viewState, this)),
      m_gaitPanel(new GaitPanel(m_gait, this)),
      m_cycles(new CycleView(m_gait, m_viewState, this)),
      m_events(new GaitEventStrip(m_gait, m_viewState, this)),
      m_info(new FileInfoPanel(this)),
      m_acquisition(new AcquisitionModel(m_document, this)),
      m_acquisitionPanel(new AcquisitionPanel(m_acquisition, m_viewState, this)),
      m_progress(new QProgressBar(this)),
      m_cancel(new QPushButton(tr("Cancel"), this)),
      m_statusLabel(new QLabel(this)) {
    initKinemaResources();
    setObjectName(QStringLiteral("kinemaMainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/kinema/icons/kinema.svg")));
    setAcceptDrops(true);
    auto* centre = new QWidget(this);
    auto* layout = new QVBoxLayout(centre);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(m_view, 1);
    layout->addWidget(m_timeline);
    layout->addWidget(m_events);
    setCentralWidget(centre);

    m_progress->setRange(0, 100);
    m_progress->setMaximumWidth(220);
    m_cancel->setObjectName(QStringLiteral("cancelLoad"));
    statusBar()->addWidget(m_statusLabel, 1);
    statusBar()->addPermanentWidget(m_progress);
    statusBar()->addPermanentWidget(m_cancel);
    showLoadProgress(false);

    m_view->setGaitModel(m_gait);
    // The suit's live view replaces the open document: unsaved edits are asked about first. A finished
    // recording opens for review.
    m_acquisition->setConfirmReplace([this] { return confirmDiscardEdits(*this); });
    connect(m_acquisition, &AcquisitionModel::connectionChanged, this, [this](bool connected) {
        m_statusLabel->setText(connected ? tr("Live from %1.").arg(m_acquisition->deviceLabel())
                                         : m_acquisition->message());
    });
    connect(m_acquisition, &AcquisitionModel::recordingFinished, this, [this](const QString& path) {
        openFile(path);
        if (auto* d = findChild<QDockWidget*>(QStringLiteral("dockDeviations"))) d->raise();
    });
    m_chart->setGaitModel(m_gait);
    createDocks();
    createMenus();
    m_start = new StartPage(*m_recent, centre);
    layout->insertWidget(1, m_start, 1);
    connect(m_start, &StartPage::openFileRequested, this, [this] {
        if (auto* open = findChild<QAction*>(QStringLiteral("openFile"))) open->trigger();
    });
    connect(m_start, &StartPage::openRecentRequested, this, &MainWindow::openFile);
    connect(m_start, &StartPage::openDemoRequested, this, [this](const QString& name) { openDemo(name); });

    // The norm set is view state; the analysis compares with it, and the user's choice is remembered.
    connect(m_viewState, &ViewState::normSetChanged, this, [this] { m_analysis->setNormSet(m_viewState->normSet()); });
    m_viewState->setNormSet(findNormSet(
        QSettings().value(QStringLiteral("normSet"), QString::fromLatin1(core::kDefaultNormSetId)).toString()));
    connect(m_viewState, &ViewState::normSetChanged, this, [this] {
        if (const auto n = m_viewState->normSet()) QSettings().setValue(QStringLiteral("normSet"), QString::fromStdString(n->id));
    });

    connect(m_loader, &FileLoader::progressChanged, this, [this](double f) { m_progress->setValue(static_cast<int>(f * 100.0)); });
    connect(m_loader, &FileLoader::loaded, this, &MainWindow::onLoaded);
    connect(m_loader, &FileLoader::failed, this, &MainWindow::onLoadFailed);
    connect(m_loader, &FileLoader::cancelled, this, [this] {
        onLoadEnded();
        resumeAfterFailedLoad();
        const QString text = m_document->hasContent()
                                 ? tr("Loading %1 cancelled; %2 stays open.").arg(loadingName(), m_document->displayName())
                                 : tr("Loading %1 cancelled; no motion is open.").arg(loadingName());
        m_statusLabel->setText(text);
        m_start->setMessage(text);
    });
    connect(m_cancel, &QPushButton::clicked, m_loader, &FileLoader::cancel);
    // The views observe the document and the view state themselves; the table's analysis and the file
    // info are given here.
    connect(m_document, &Document::contentReset, this, [this] {
        m_info->showDocument(*m_document);
        showAnalysis();
        updateTitle();
        updateCentre();
    });
    connect(m_document, &Document::framesChanged, this, [this] { m_info->showDocument(*m_document); });
    connect(m_document, &Document::analysisChanged, this, &MainWindow::showAnalysis);
    connect(m_analysis, &AnalysisUpdater::busyChanged, this, [this](bool busy) {
        if (m_document->analysis()) return;
        if (busy)
            m_deviations->showAnalysing();
        else
            m_deviations->setAnalysis(nullptr, m_document->analysisError());
    });
    connect(m_document, &Document::modifiedChanged, this, [this] { updateTitle(); });
    connect(m_chart, &ChartView::messageChanged, this, [this](const QString& m) { m_statusLabel->setText(m); });

    QSettings settings;
    resize(kDefaultWidth, kDefaultHeight);
    m_defaultState = saveState();
    applyMinimumPanelSizes();
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    fitOnScreen();
    updateTitle();
    updateCentre();
}

MainWindow::~MainWindow() {
    m_loader->cancel();
    m_loader->waitForFinished();
}

void MainWindow::createDocks() {
    auto dock = [this](QWidget* w, const QString& title, const QString& name, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);  // needed by saveState/restoreState
        d->setWidget(w);
        addDockWidget(area, d);
        return d;
    };
    auto* table = dock(m_deviations, tr("Deviations"), QStringLiteral("dockDeviations"), Qt::BottomDockWidgetArea);
    // The editor scrolls rather than squash its spin boxes when the right column is short (a laptop, a
    // large scale factor).
    auto* editorScroll = new QScrollArea(this);
    editorScroll->setObjectName(QStringLiteral("editorScroll"));
    editorScroll->setWidgetResizable(true);
    editorScroll->setFrameShape(QFrame::NoFrame);
    editorScroll->setWidget(m_editor);
    auto* editor = dock(editorScroll, tr("Joint editor"), QStringLiteral("dockEditor"), Qt::RightDockWidgetArea);
    auto* chartDock = dock(m_chart, tr("Chart"), QStringLiteral("dockChart"), Qt::BottomDockWidgetArea);
    auto* info = dock(m_info, tr("File info"), QStringLiteral("dockInfo"), Qt::RightDockWidgetArea);
    auto* gait = dock(m_gaitPanel, tr("Gait"), QStringLiteral("dockGait"), Qt::BottomDockWidgetArea);
    auto* cycles = dock(m_cycles, tr("Gait cycles"), QStringLiteral("dockCycles"), Qt::BottomDockWidgetArea);
    auto* suit = dock(m_acquisitionPanel, tr("Acquisition"), QStringLiteral("dockAcquisition"), Qt::BottomDockWidgetArea);
    tabifyDockWidget(table, chartDock);
    tabifyDockWidget(chartDock, cycles);
    tabifyDockWidget(cycles, gait);
    tabifyDockWidget(gait, suit);
    table->raise();
    splitDockWidget(editor, info, Qt::Vertical);
    applyDefaultDockSizes();
}

void MainWindow::applyDefaultDockSizes() {
    auto* table = findChild<QDockWidget*>(QStringLiteral("dockDeviations"));
    auto* editor = findChild<QDockWidget*>(QStringLiteral("dockEditor"));
    if (table) resizeDocks({table}, {kDefaultTableHeight}, Qt::Vertical);
    if (editor) resizeDocks({editor}, {kDefaultEditorWidth}, Qt::Horizontal);
}

void MainWindow::applyMinimumPanelSizes() {
    // The main window's layout never makes a dock smaller than its widget's minimum size, so a remembered
    // state with a table two rows tall (a session at another scale) comes back with kMinTableRows rows.
    QTableView& table = m_deviations->view();
    const int rows = table.verticalHeader()->defaultSectionSize() * kMinTableRows;
    table.setMinimumHeight(table.horizontalHeader()->sizeHint().height() + rows + 2 * table.frameWidth());
}

void MainWindow::resetLayout() {
    if (auto* p = findChild<QAction*>(QStringLiteral("presentation")); p && p->isChecked()) p->trigger();
    for (QDockWidget* d : findChildren<QDockWidget*>()) d->setFloating(false);
    restoreState(m_defaultState);
    applyDefaultDockSizes();
}

void MainWindow::createMenus() {
    QToolBar* tools = addToolBar(tr("Main"));
    tools->setObjectName(QStringLiteral("mainToolBar"));
    QMenu* file = menuBar()->addMenu(tr("&File"));
    m_recent = populateFileMenu(*file, *tools, *this);
    addExportActions(*file, *this);  // Export image, Export frames / animation (ExportReactions.h)
    addReportAction(*file, *this);   // Export report, before them (ReportReactions.h)
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    populateEditMenu(*edit, *tools, *this);
    addSettingsAction(*edit, *this);  // Settings… (SettingsDialog.h)
    tools->addSeparator();
    QMenu* view = menuBar()->addMenu(tr("&View"));
    populateViewMenu(*view, *tools, *m_view, *m_viewState);
    view->addSeparator();
    populateWindowMenu(*view, *this);  // Reset layout, Presentation, Full screen (WindowReactions.h)
    view->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
    populateChartMenu(*menuBar()->addMenu(tr("&Chart")), *m_chart, *m_document, *m_viewState);
    populateAnalysisMenu(*menuBar()->addMenu(tr("&Analysis")), *m_viewState, this);
    populateGaitMenu(*menuBar()->addMenu(tr("&Gait")), *m_gait, *m_document, *m_cycles, this);
    populatePlaybackMenu(*menuBar()->addMenu(tr("&Playback")), *m_viewState);
    populateSuitMenu(*menuBar()->addMenu(tr("&Suit")), *this);
    populateHelpMenu(*menuBar()->addMenu(tr("&Help")), *this);  // User guide, About (HelpReactions.h)
    // Every toolbar button's tooltip names its shortcut (the reactions' actions do it themselves).
    for (QToolBar* t : findChildren<QToolBar*>())
        for (QAction* a : t->actions()) showShortcutInToolTip(*a);
}

void MainWindow::fitOnScreen() {
    // A size remembered on a larger screen (or the default one, on a laptop) would put the panels and the
    // status bar beyond the screen's edge: the window is kept within the screen it opens on.
    // The screen the window lands on: the one under its centre, else the nearest (its own), else the primary.
    const QScreen* s = QGuiApplication::screenAt(geometry().center());
    if (!s) s = screen() ? screen() : QGuiApplication::primaryScreen();
    if (!s || isMaximized() || isFullScreen()) return;
    const QRect frame = frameGeometry();
    const QRect fitted = fittedGeometry(frame, s->availableGeometry());
    if (fitted == frame) return;
    // The frame (title bar, borders; none before the first show) is outside geometry().
    const QSize margins = frame.size() - size();
    resize(fitted.size() - margins);
    move(fitted.topLeft());
}

bool MainWindow::event(QEvent* event) {
    const bool handled = QMainWindow::event(event);
    // Before the first show the frame is unknown (geometry() == frameGeometry()): a window exactly the
    // screen's size would put its status bar below the edge once the title bar is added.
    // The type first: the members' own construction sends ChildAdded here before m_fittedWithFrame is set.
    const auto type = event->type();
    const bool placed = type == QEvent::Move || type == QEvent::Resize || type == QEvent::Show || type == QEvent::WindowActivate;
    if (placed && !m_fittedWithFrame && isVisible() && frameGeometry() != geometry()) {
        m_fittedWithFrame = true;
        fitOnScreen();
    }
    return handled;
}

void MainWindow::pauseForLoad() {
    // Playback pauses while a file loads: on two cores with software OpenGL, rendering 60 frames a
    // second beside the loader made both crawl (each frame waited 50-80 ms for a core). It resumes if the
    // load fails or is cancelled.
    if (!m_loader->isRunning()) m_resumeAfterLoad = m_viewState->isPlaying();
    m_viewState->setPlaying(false);
}

void MainWindow::resumeAfterFailedLoad() {
    if (m_resumeAfterLoad) m_viewState->setPlaying(true);
    m_resumeAfterLoad = false;
}

void MainWindow::openFile(const QString& path) {
    pauseForLoad();
    m_loadingPath = path;
    m_loadingDemo.clear();
    m_statusLabel->setText(tr("Loading %1…").arg(QFileInfo(path).fileName()));
    showLoadProgress(true);
    m_loader->loadFile(path);
}

void MainWindow::openDemo(const QString& name) {
    pauseForLoad();
    m_loadingPath.clear();
    m_loadingDemo = name;
    m_statusLabel->setText(tr("Preparing the demo…"));
    showLoadProgress(true);
    m_loader->loadDemo(name);
}

bool MainWindow::closeDocument() {
    if (!confirmDiscardEdits(*this)) return false;
    m_viewState->setPlaying(false);
    m_start->setMessage(QString());
    m_document->setContent(nullptr);
    m_statusLabel->setText(tr("No motion is open."));
    return true;
}

QString MainWindow::statusText() const { return m_statusLabel->text(); }

QString MainWindow::loadingName() const {
    if (!m_loadingPath.isEmpty()) return QFileInfo(m_loadingPath).fileName();
    return tr("the demo “%1”").arg(m_loadingDemo);
}

void MainWindow::updateCentre() {
    const bool empty = !m_document->hasContent() && !m_loader->isRunning();
    m_start->setVisible(empty);
    m_view->setVisible(!empty);
    m_timeline->setVisible(!empty);
    m_events->setVisible(!empty);
}

bool MainWindow::isLoading() const { return m_loader->isRunning(); }

bool MainWindow::isBusy() const { return m_loader->isRunning() || m_analysis->isBusy() || m_gait->isBusy(); }

void MainWindow::showLoadProgress(bool on) {
    m_progress->setValue(0);
    m_progress->setVisible(on);
    m_cancel->setVisible(on);
    if (m_start) updateCentre();
}

void MainWindow::onLoadEnded() { showLoadProgress(false); }

void MainWindow::onLoaded() {
    onLoadEnded();
    m_lastError.clear();
    if (!m_loadingPath.isEmpty()) m_recent->add(m_loadingPath);
    m_start->setMessage(QString());
    m_document->setContent(m_loader->takeContent());
    m_statusLabel->setText(tr("%1 open.").arg(m_document->displayName()));
    // A demo walks at once (the classroom's first sight); a patient's file waits at its first frame.
    m_resumeAfterLoad = false;
    m_viewState->setPlaying(m_document->isDemo());
}

void MainWindow::onLoadFailed(const QString& message) {
    onLoadEnded();
    resumeAfterFailedLoad();
    m_lastError = message;
    // True with or without a document open, and naming the file that failed.
    const QString name = loadingName();
    const bool open = m_document->hasContent();
    m_statusLabel->setText(open ? tr("Could not open %1; %2 stays open.").arg(name, m_document->displayName())
                                : tr("Could not open %1; no motion is open.").arg(name));
    m_start->setMessage(tr("Could not open %1: %2").arg(name, message));
    delete m_errorDialog;
    m_errorDialog = new QMessageBox(QMessageBox::Critical, tr("Could not open %1").arg(name), message, QMessageBox::Ok, this);
    m_errorDialog->setObjectName(QStringLiteral("loadErrorDialog"));
    m_errorDialog->setInformativeText(open ? tr("%1 stays open.").arg(m_document->displayName())
                                           : tr("No motion is open: open another file, a recent one or a demo gait."));
    m_errorDialog->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_errorDialog->open();
}

void MainWindow::showAnalysis() {
    m_deviations->setAnalysis(m_document->analysis(), m_document->analysisError());
    if (!m_document->analysis() && m_analysis->isBusy()) m_deviations->showAnalysing();
}

bool MainWindow::saveEditedMotion(const QString& path) {
    try {
        io::writeBvhFile(path.toStdString(), m_document->skeleton(), m_document->motion());
    } catch (const std::exception& e) {
        m_lastError = QString::fromStdString(e.what());
        QMessageBox::critical(this, tr("Could not save"), m_lastError);
        return false;
    }
    m_document->markSaved(path);
    m_info->showDocument(*m_document);
    m_statusLabel->setText(tr("Edited motion saved to %1.").arg(path));
    updateTitle();
    return true;
}

void MainWindow::updateTitle() {
    const QString name = m_document->hasContent() ? m_document->displayName() : tr("no motion");
    setWindowTitle(QStringLiteral("%1[*] — Kinema").arg(name));
    setWindowModified(m_document->isModified());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!confirmDiscardEdits(*this)) {
        event->ignore();
        return;
    }
    // The layout remembered is the working one, not presentation mode's.
    if (auto* p = findChild<QAction*>(QStringLiteral("presentation")); p && p->isChecked()) p->trigger();
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    const auto urls = event->mimeData()->urls();
    if (urls.isEmpty() || !urls.first().isLocalFile()) return;
    event->acceptProposedAction();
    if (confirmDiscardEdits(*this)) openFile(urls.first().toLocalFile());
}

}  // namespace kinema::ui
