#include "ui/MainWindow.h"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QSignalBlocker>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QVBoxLayout>

#include "core/ClinicalAnalysis.h"
#include "io/Bvh.h"
#include "ui/AnalysisReactions.h"
#include "ui/AnalysisUpdater.h"
#include "ui/DeviationPanel.h"
#include "ui/Document.h"
#include "ui/FileInfoPanel.h"
#include "ui/FileLoader.h"
#include "ui/JointEditor.h"
#include "ui/MotionAnalysis.h"
#include "ui/NormLibrary.h"
#include "ui/Reactions.h"
#include "ui/RecentFiles.h"
#include "ui/SceneView.h"
#include "ui/TimelineWidget.h"

static void initKinemaResources() { Q_INIT_RESOURCE(kinema_ui); }

namespace kinema::ui {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      m_document(new Document(this)),
      m_loader(new FileLoader(this)),
      m_analysis(new AnalysisUpdater(m_document, this)),
      m_view(new SceneView(this)),
      m_timeline(new TimelineWidget(this)),
      m_deviations(new DeviationPanel(this)),
      m_editor(new JointEditor(m_document, this)),
      m_info(new FileInfoPanel(this)),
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
    setCentralWidget(centre);

    m_progress->setRange(0, 100);
    m_progress->setMaximumWidth(220);
    m_cancel->setObjectName(QStringLiteral("cancelLoad"));
    statusBar()->addWidget(m_statusLabel, 1);
    statusBar()->addPermanentWidget(m_progress);
    statusBar()->addPermanentWidget(m_cancel);
    showLoadProgress(false);

    createDocks();
    createMenus();

    const QString normId =
        QSettings().value(QStringLiteral("normSet"), QString::fromLatin1(core::kDefaultNormSetId)).toString();
    auto norms = findNormSet(normId);
    m_analysis->setNormSet(norms);
    if (norms) m_deviations->setCurrentNormSet(QString::fromStdString(norms->id));

    connect(m_loader, &FileLoader::progressChanged, this, [this](double f) { m_progress->setValue(static_cast<int>(f * 100.0)); });
    connect(m_loader, &FileLoader::loaded, this, &MainWindow::onLoaded);
    connect(m_loader, &FileLoader::failed, this, &MainWindow::onLoadFailed);
    connect(m_loader, &FileLoader::cancelled, this, [this] {
        onLoadEnded();
        resumeAfterFailedLoad();
        m_statusLabel->setText(tr("Loading cancelled; %1 stays open.").arg(m_document->displayName()));
    });
    connect(m_cancel, &QPushButton::clicked, m_loader, &FileLoader::cancel);
    connect(m_document, &Document::contentReset, this, &MainWindow::onContentReset);
    connect(m_document, &Document::framesChanged, this, [this](int first, int last) {
        if (m_timeline->frame() >= first && m_timeline->frame() <= last) onFrameChanged(m_timeline->frame());
        m_info->showDocument(*m_document);
    });
    connect(m_document, &Document::analysisChanged, this, &MainWindow::onAnalysisChanged);
    connect(m_analysis, &AnalysisUpdater::busyChanged, this, [this](bool busy) {
        if (m_document->analysis()) return;
        if (busy)
            m_deviations->showAnalysing();
        else
            m_deviations->setAnalysis(nullptr, m_document->analysisError());
    });
    connect(m_document, &Document::modifiedChanged, this, [this] { updateTitle(); });
    connect(m_timeline, &TimelineWidget::frameChanged, this, &MainWindow::onFrameChanged);
    connect(m_view, &SceneView::jointPicked, this, [this](int joint) { selectJoint(joint); });
    connect(m_deviations, &DeviationPanel::dofActivated, this, [this](const core::DofId& dof, int frame) {
        if (auto a = m_document->analysis()) selectJoint(a->jointOf(dof.joint, dof.side));
        m_timeline->pause();
        m_timeline->setFrame(frame);
    });
    connect(m_deviations, &DeviationPanel::normSetChosen, this, [this](const QString& id) {
        auto n = findNormSet(id);
        QSettings().setValue(QStringLiteral("normSet"), id);
        m_analysis->setNormSet(n);
    });

    QSettings settings;
    resize(1560, 940);
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    updateTitle();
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
    auto* editor = dock(m_editor, tr("Joint editor"), QStringLiteral("dockEditor"), Qt::RightDockWidgetArea);
    auto* chart = new QLabel(tr("Joint-angle chart: coming with its own issue."), this);
    chart->setAlignment(Qt::AlignCenter);
    auto* chartDock = dock(chart, tr("Chart"), QStringLiteral("dockChart"), Qt::BottomDockWidgetArea);
    auto* info = dock(m_info, tr("File info"), QStringLiteral("dockInfo"), Qt::RightDockWidgetArea);
    tabifyDockWidget(table, chartDock);
    table->raise();
    splitDockWidget(editor, info, Qt::Vertical);
    resizeDocks({table}, {330}, Qt::Vertical);
    resizeDocks({editor}, {340}, Qt::Horizontal);
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QToolBar* tools = addToolBar(tr("Main"));
    tools->setObjectName(QStringLiteral("mainToolBar"));
    QAction* open = file->addAction(style()->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open…"), this, [this] { openFileReaction(*this); });
    open->setShortcut(QKeySequence::Open);
    QMenu* recent = file->addMenu(tr("Open &recent"));
    m_recent = new RecentFiles(recent, this);
    connect(m_recent, &RecentFiles::openRequested, this, [this](const QString& p) {
        if (confirmDiscardEditsReaction(*this)) openFile(p);
    });
    file->addAction(tr("Open &demo gait"), this, [this] {
        if (confirmDiscardEditsReaction(*this)) openDemo();
    });
    QAction* save = file->addAction(style()->standardIcon(QStyle::SP_DialogSaveButton), tr("&Save edited motion as…"), this,
                                    [this] { saveEditedMotionAsReaction(*this); });
    save->setShortcuts({QKeySequence::Save, QKeySequence::SaveAs});
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);
    tools->addAction(open);
    tools->addAction(save);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_document->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setIcon(QIcon(QStringLiteral(":/kinema/icons/undo.svg")));
    QAction* redo = m_document->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    redo->setIcon(QIcon(QStringLiteral(":/kinema/icons/redo.svg")));
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    edit->addAction(tr("&Copy deviation table"), m_deviations, &DeviationPanel::copyAsText);
    tools->addAction(undo);
    tools->addAction(redo);
    tools->addSeparator();

    QMenu* view = menuBar()->addMenu(tr("&View"));
    auto* models = new QActionGroup(this);
    const struct { BodyModel model; QString text, icon; } modelItems[] = {
        {BodyModel::Lines, tr("&Lines (stick figure)"), QStringLiteral("lines")},
        {BodyModel::Surfaces, tr("&Surfaces (capsules)"), QStringLiteral("surfaces")},
        {BodyModel::Mesh, tr("&Mesh body"), QStringLiteral("mesh")}};
    const int savedModel = QSettings().value(QStringLiteral("bodyModel"), 1).toInt();
    int key = 1;
    for (const auto& item : modelItems) {
        QAction* a = view->addAction(QIcon(QStringLiteral(":/kinema/icons/%1.svg").arg(item.icon)), item.text, this,
                                     [this, m = item.model] { setBodyModel(m); });
        a->setCheckable(true);
        a->setShortcut(QKeySequence(QStringLiteral("Ctrl+%1").arg(key++)));
        a->setChecked(static_cast<int>(item.model) == savedModel);
        models->addAction(a);
        tools->addAction(a);
    }
    m_view->scene().setBodyModel(static_cast<BodyModel>(std::clamp(savedModel, 0, 2)));
    view->addAction(tr("Load body &part for the selected joint…"), this, [this] { loadBodyPartReaction(*this); });
    view->addSeparator();
    tools->addSeparator();
    const struct { CameraPreset preset; QString text, icon; } cams[] = {
        {CameraPreset::Front, tr("&Front view"), QStringLiteral("front")},
        {CameraPreset::Side, tr("Si&de view"), QStringLiteral("side")},
        {CameraPreset::Top, tr("&Top view"), QStringLiteral("top")}};
    for (const auto& c : cams) {
        QAction* a = view->addAction(QIcon(QStringLiteral(":/kinema/icons/%1.svg").arg(c.icon)), c.text, this,
                                     [this, p = c.preset] { setCameraPreset(p); });
        tools->addAction(a);
    }
    QAction* follow = view->addAction(QIcon(QStringLiteral(":/kinema/icons/follow.svg")), tr("F&ollow the pelvis"));
    follow->setCheckable(true);
    m_followAction = follow;
    connect(follow, &QAction::toggled, this, [this](bool on) {
        if (on == m_view->scene().followRoot()) return;
        m_view->scene().setFollowRoot(on);
        m_view->render();
    });
    tools->addAction(follow);
    QAction* reset = view->addAction(tr("&Reset camera"), this, [this] {
        m_view->scene().resetCamera();
        m_view->render();
    });
    reset->setShortcut(QKeySequence(Qt::Key_R));
    view->addSeparator();
    QAction* shadow = view->addAction(tr("Floor &shadow"));
    shadow->setCheckable(true);
    shadow->setChecked(true);
    connect(shadow, &QAction::toggled, this, [this](bool on) {
        m_view->scene().setShadowVisible(on);
        m_view->render();
    });
    QAction* trails = view->addAction(tr("&Trail of the selected joint"));
    trails->setCheckable(true);
    connect(trails, &QAction::toggled, this, &MainWindow::setTrailsVisible);
    view->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());

    QMenu* analysis = menuBar()->addMenu(tr("&Analysis"));
    populateAnalysisMenu(*analysis, *m_document, this, [this] { return m_timeline->frame(); });

    QMenu* play = menuBar()->addMenu(tr("&Playback"));
    play->addAction(tr("&Play / pause"), m_timeline, &TimelineWidget::togglePlay)->setShortcut(QKeySequence(Qt::Key_Space));
    play->addAction(tr("Step &forward"), m_timeline, &TimelineWidget::stepForward)->setShortcut(QKeySequence(Qt::Key_Period));
    play->addAction(tr("Step &back"), m_timeline, &TimelineWidget::stepBackward)->setShortcut(QKeySequence(Qt::Key_Comma));

    menuBar()->addMenu(tr("&Help"))->addAction(tr("&About Kinema"), this, [this] { aboutReaction(this); });
}

void MainWindow::pauseForLoad() {
    // Playback pauses while a file loads: on two cores with software OpenGL, rendering 60 frames a
    // second beside the loader made both crawl (each frame waited 50-80 ms for a core). It resumes if the
    // load fails or is cancelled.
    if (!m_loader->isRunning()) m_resumeAfterLoad = m_timeline->isPlaying();
    m_timeline->pause();
}

void MainWindow::resumeAfterFailedLoad() {
    if (m_resumeAfterLoad) m_timeline->play();
    m_resumeAfterLoad = false;
}

void MainWindow::openFile(const QString& path) {
    pauseForLoad();
    m_loadingPath = path;
    m_statusLabel->setText(tr("Loading %1…").arg(QFileInfo(path).fileName()));
    showLoadProgress(true);
    m_loader->loadFile(path);
}

void MainWindow::openDemo(const QString& name) {
    pauseForLoad();
    m_loadingPath.clear();
    m_statusLabel->setText(tr("Preparing the demo…"));
    showLoadProgress(true);
    m_loader->loadDemo(name);
}

bool MainWindow::isLoading() const { return m_loader->isRunning(); }

bool MainWindow::isBusy() const { return m_loader->isRunning() || m_analysis->isBusy(); }

void MainWindow::showLoadProgress(bool on) {
    m_progress->setValue(0);
    m_progress->setVisible(on);
    m_cancel->setVisible(on);
}

void MainWindow::onLoadEnded() { showLoadProgress(false); }

void MainWindow::onLoaded() {
    onLoadEnded();
    m_lastError.clear();
    if (!m_loadingPath.isEmpty()) m_recent->add(m_loadingPath);
    m_document->setContent(m_loader->takeContent());
    m_statusLabel->setText(tr("%1 open.").arg(m_document->displayName()));
    // A demo walks at once (the classroom's first sight); a patient's file waits at its first frame.
    m_resumeAfterLoad = false;
    if (m_document->isDemo())
        m_timeline->play();
    else
        m_timeline->pause();
}

void MainWindow::onLoadFailed(const QString& message) {
    onLoadEnded();
    resumeAfterFailedLoad();
    m_lastError = message;
    m_statusLabel->setText(tr("Could not open the file; %1 stays open.").arg(m_document->displayName()));
    delete m_errorDialog;
    m_errorDialog = new QMessageBox(QMessageBox::Critical, tr("Could not open the file"), message, QMessageBox::Ok, this);
    m_errorDialog->setObjectName(QStringLiteral("loadErrorDialog"));
    m_errorDialog->setInformativeText(tr("The previous document stays open."));
    m_errorDialog->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_errorDialog->open();
}

void MainWindow::onContentReset() {
    m_selectedJoint = -1;
    m_view->scene().setSkeleton(m_document->skeleton(), m_document->poses());
    m_followAction->setChecked(m_view->scene().followRoot());
    {
        const QSignalBlocker block(m_timeline);  // frame 0 is drawn once, by onAnalysisChanged below
        m_timeline->setMotion(m_document->frameCount(), m_document->frameTimeSeconds());
    }
    m_editor->setJoint(-1);
    m_info->showDocument(*m_document);
    onAnalysisChanged();
    updateTitle();
}

void MainWindow::onAnalysisChanged() {
    m_deviations->setAnalysis(m_document->analysis(), m_document->analysisError());
    if (!m_document->analysis() && m_analysis->isBusy()) m_deviations->showAnalysing();
    m_editor->refresh();
    onFrameChanged(m_timeline->frame());
}

void MainWindow::onFrameChanged(int frame) {
    if (!m_document->hasContent()) return;
    Scene& scene = m_view->scene();
    scene.showFrame(frame);
    auto analysis = m_document->analysis();
    scene.setJointStates(analysis ? analysis->jointStates(frame) : std::vector<JointState>{});
    updateCaption();
    m_editor->setFrame(frame);
    m_view->render();
}

void MainWindow::updateCaption() {
    const int j = m_selectedJoint;
    if (j < 0 || !m_document->hasContent()) {
        m_view->scene().setCaption({});
        return;
    }
    auto analysis = m_document->analysis();
    m_view->scene().setCaption(analysis ? analysis->caption(m_document->skeleton(), j, m_timeline->frame())
                                        : m_document->skeleton().joint(j).name);
}

void MainWindow::selectJoint(int joint) {
    if (!m_document->hasContent() || joint >= m_document->skeleton().jointCount()) joint = -1;
    m_selectedJoint = joint;
    m_view->scene().setSelectedJoint(joint);
    const auto analysis = m_document->analysis();
    const auto target = analysis && joint >= 0 ? analysis->targetOf(joint) : std::nullopt;
    if (target)
        m_deviations->selectJointRow(target->joint, target->side);
    else
        m_deviations->clearJointRow();
    setTrailsVisible(m_trails);
    m_editor->setJoint(joint);
    updateCaption();
    m_view->render();
}

void MainWindow::setTrailsVisible(bool visible) {
    m_trails = visible;
    std::vector<int> joints;
    if (visible && m_selectedJoint >= 0) joints.push_back(m_selectedJoint);
    m_view->scene().setTrailJoints(joints, 1.5, m_document->frameTimeSeconds());
    m_view->render();
}

void MainWindow::setBodyModel(BodyModel model) {
    m_view->scene().setBodyModel(model);
    QSettings().setValue(QStringLiteral("bodyModel"), static_cast<int>(model));
    m_view->render();
}

void MainWindow::setCameraPreset(CameraPreset preset) {
    m_view->scene().setCameraPreset(preset);
    m_view->render();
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
    if (!confirmDiscardEditsReaction(*this)) {
        event->ignore();
        return;
    }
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
    if (confirmDiscardEditsReaction(*this)) openFile(urls.first().toLocalFile());
}

}  // namespace kinema::ui
