#pragma once
// The main window: the 3D view in the centre with the timeline below it; dockable panels for the
// deviation table, the numeric joint editor, the chart and the file info; menus and a toolbar. Thin: it
// owns the document and its view state (ui/document/ViewState.h: frame, playback, selection, range, norm set) and
// wires the views to them; the menu actions are reactions (Reactions.h, ViewReactions.h,
// AnalysisReactions.h); loading and saving are here.

#include <QMainWindow>

class QLabel;
class QMessageBox;
class QProgressBar;
class QPushButton;

namespace kinema::ui {

class AcquisitionModel;
class AcquisitionPanel;
class AnalysisUpdater;
class ChartView;
class CycleView;
class DeviationPanel;
class Document;
class FileInfoPanel;
class FileLoader;
class GaitEventStrip;
class GaitModel;
class GaitPanel;
class JointEditor;
class Playback;
class RecentFiles;
class SceneView;
class StartPage;
class TimelineWidget;
class ViewState;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// The deviation table's least height, in rows, whatever layout was remembered.
    static constexpr int kMinTableRows = 4;
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Starts loading a BVH file in the background; the current document stays until it succeeds.
    void openFile(const QString& path);
    /// Starts baking a built-in demo ("normal").
    void openDemo(const QString& name = QStringLiteral("normal"));
    /// View ▸ Reset layout: the docks and toolbars where the first start puts them, at their first sizes.
    void resetLayout();
    /// File ▸ Close: asks about unsaved edits, then shows the start page (no document). False when the
    /// user cancelled.
    bool closeDocument();
    bool isLoading() const;
    /// Loading, or computing the analysis of the open document.
    bool isBusy() const;
    /// Writes the effective motion (captured + edits) to `path` atomically; false (and a message
    /// dialog) on failure.
    bool saveEditedMotion(const QString& path);

    Document& document() { return *m_document; }
    /// What the views show: frame, playback, selection, range, norm set.
    ViewState& viewState() { return *m_viewState; }
    FileLoader& loader() { return *m_loader; }
    AnalysisUpdater& analysisUpdater() { return *m_analysis; }
    SceneView& sceneView() { return *m_view; }
    TimelineWidget& timeline() { return *m_timeline; }
    DeviationPanel& deviationPanel() { return *m_deviations; }
    JointEditor& jointEditor() { return *m_editor; }
    ChartView& chartView() { return *m_chart; }
    GaitModel& gaitModel() { return *m_gait; }
    GaitPanel& gaitPanel() { return *m_gaitPanel; }
    CycleView& cycleView() { return *m_cycles; }
    GaitEventStrip& eventStrip() { return *m_events; }
    FileInfoPanel& fileInfo() { return *m_info; }
    /// What the centre shows while no document is open and none is loading (ui/app/StartPage.h).
    StartPage& startPage() { return *m_start; }
    /// The status bar's message (what the last load, save or close said).
    QString statusText() const;
    /// The suit session and its panel (ui/acquisition).
    AcquisitionModel& acquisition() { return *m_acquisition; }
    AcquisitionPanel& acquisitionPanel() { return *m_acquisitionPanel; }
    /// The last load or save error shown to the user (empty when none).
    QString lastError() const { return m_lastError; }
    /// The error dialog of the last failed load (null when none is shown).
    QMessageBox* errorDialog() const { return m_errorDialog; }

protected:
    void closeEvent(QCloseEvent* event) override;
    /// Fits the window on its screen again once the window manager has framed it (title bar, borders).
    bool event(QEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createMenus();
    void createDocks();
    /// The docks' first sizes (the table 330 px tall, the editor 340 px wide).
    void applyDefaultDockSizes();
    /// Each panel at least its minimum size hint, the deviation table at least kMinTableRows rows: a size
    /// remembered from another screen or scale cannot squash a panel.
    void applyMinimumPanelSizes();
    void onLoaded();
    void onLoadFailed(const QString& message);
    void onLoadEnded();
    void pauseForLoad();
    /// Keeps the window within the available area of the screen it lands on (after restoring a remembered
    /// size and place): moved and shrunk there (WindowReactions.h, fittedGeometry).
    void fitOnScreen();
    void resumeAfterFailedLoad();
    void showAnalysis();
    void updateTitle();
    void showLoadProgress(bool on);
    /// The start page while there is no document and none is loading; the 3D view and the timeline otherwise.
    void updateCentre();
    /// "walk.bvh" or "the demo “normal”": what is loading, for the messages.
    QString loadingName() const;

    // In this order: the view state observes the document before any view does.
    Document* m_document;
    ViewState* m_viewState;
    Playback* m_playback;
    FileLoader* m_loader;
    AnalysisUpdater* m_analysis;
    GaitModel* m_gait;
    SceneView* m_view;
    TimelineWidget* m_timeline;
    DeviationPanel* m_deviations;
    JointEditor* m_editor;
    ChartView* m_chart;
    GaitPanel* m_gaitPanel;
    CycleView* m_cycles;
    GaitEventStrip* m_events;
    FileInfoPanel* m_info;
    AcquisitionModel* m_acquisition;
    AcquisitionPanel* m_acquisitionPanel;
    RecentFiles* m_recent = nullptr;
    StartPage* m_start = nullptr;
    QProgressBar* m_progress;
    QPushButton* m_cancel;
    QLabel* m_statusLabel;
    QMessageBox* m_errorDialog = nullptr;
    QString m_lastError;
    QString m_loadingPath;
    QString m_loadingDemo;
    QByteArray m_defaultState;  ///< saveState() of the first start's layout, for View ▸ Reset layout
    bool m_fittedWithFrame = false;  ///< fitOnScreen() ran with the frame's size known
    bool m_resumeAfterLoad = false;  ///< playback was on when the running load started
};

}  // namespace kinema::ui
