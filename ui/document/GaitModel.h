#pragma once
// The document's gait analysis (core/GaitAnalysis.h, the same as `kinema gait`): computed off the UI thread
// whenever the clinical analysis changes, from the events the motion shows, or those the user saved beside
// the capture ("<capture>.events.json", read when the file opens) or edited (undoable; saved beside the
// capture at once, never into the BVH). The Gait panel, the chart's cycle view, the timeline and the 3D
// view's contact marks read it; a second session can be set to compare with. While edits come in (a key
// dragged in the chart, a joint editor's field scrubbed) the analysis waits until they pause for
// kEditPauseMs, so that it neither competes with each step of the gesture nor makes the next step wait for
// a job reading the poses (docs/performance.md, BM_DragStepInWindow).

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QTimer>

class QMenu;

#include "core/GaitAnalysis.h"

namespace kinema::ui {

class Document;

class GaitModel : public QObject {
    Q_OBJECT
public:
    /// How long edits must pause before the gait is analysed again.
    static constexpr int kEditPauseMs = 250;
    /// Another pause (tests on slow sanitizer builds, where one step can take longer than kEditPauseMs).
    void setEditPause(int milliseconds) { m_editPauseMs = milliseconds; }

    GaitModel(Document* document, QObject* parent = nullptr);
    ~GaitModel() override;

    /// The latest analysis, null before the first one (or without content).
    std::shared_ptr<const core::GaitAnalysis> analysis() const { return m_analysis; }
    /// True from a job's start (or its scheduling) until its result is installed (the panel says "Finding
    /// the gait cycles"). QFutureWatcher::isRunning() turns false before the result is delivered.
    bool isBusy() const { return m_jobRunning || m_pending; }
    /// Blocks until no job runs or waits to start (tests).
    void waitForIdle();

    /// The events in use: the user's (loaded or edited) when userEvents(), else the detected ones.
    const std::vector<core::GaitEvent>& events() const { return m_events; }
    bool userEvents() const { return m_userEvents; }
    /// Where the events come from, for the panel: "detected from the motion", "from walk.bvh.events.json".
    QString eventsSource() const { return m_eventsSource; }
    /// Replaces the events (the undo commands call this) and recomputes; with a capture file, writes them
    /// beside it. `user` false goes back to the detected events (and removes the file an edit wrote).
    void setEvents(std::vector<core::GaitEvent> events, bool user);
    /// Edits as the views make them (the event strip, the chart): each one undo step on the document's
    /// stack (SetGaitEventsCommand); the moved or added event is the user's (manual, confidence 1).
    void moveEvent(std::size_t index, double frame);
    void addEvent(core::Side side, core::GaitEventKind kind, double frame);
    void deleteEvent(std::size_t index);
    /// "left foot strike", "right foot off" (menus, undo texts).
    static QString eventName(core::Side side, core::GaitEventKind kind);
    /// Adds to `menu` the editing actions at `frame` of a view of the events: add a foot strike and a foot
    /// off for `side` (both sides when nullopt) and, when `hit` is an event, delete it.
    void addEditActions(QMenu& menu, double frame, std::optional<core::Side> side, std::optional<std::size_t> hit);
    /// An error writing the sidecar, for the status bar (empty when the last write succeeded).
    QString lastSaveError() const { return m_saveError; }

    /// The normative bands compared with (the shipped Schwartz 2008 set unless the user loaded another).
    std::shared_ptr<const core::GaitBandSet> bands() const { return m_bands; }
    void setBands(std::shared_ptr<const core::GaitBandSet> bands);
    /// A band chosen by id instead of the one nearest to the walking speed; nullopt: by speed.
    std::optional<std::string> bandChoice() const { return m_bandId; }
    void setBandChoice(std::optional<std::string> bandId);

    /// A second session of the same patient (before/after), compared in the panel and drawn in the cycle
    /// view; null to clear.
    void setComparison(std::shared_ptr<const core::GaitAnalysis> other, QString name);
    std::shared_ptr<const core::GaitAnalysis> comparison() const { return m_comparison; }
    QString comparisonName() const { return m_comparisonName; }

    /// Whether `side`'s foot is on the floor at `frame` (between its foot strike and its foot off), from the
    /// events in use; nullopt when the events do not say (outside the analysed cycles).
    std::optional<bool> footInContact(core::Side side, double frame) const;

signals:
    void analysisChanged();
    void eventsChanged();
    void comparisonChanged();
    void busyChanged(bool busy);

private:
    void schedule();
    void startJob();
    void onFinished();
    void loadSidecar();

    Document* m_document;
    std::shared_ptr<const core::GaitAnalysis> m_analysis;
    std::shared_ptr<const core::GaitAnalysis> m_comparison;
    QString m_comparisonName;
    std::shared_ptr<const core::GaitBandSet> m_bands;
    std::optional<std::string> m_bandId;
    std::vector<core::GaitEvent> m_events;
    bool m_userEvents = false;
    QString m_eventsSource;
    QString m_saveError;
    bool m_pending = false;
    bool m_rerun = false;
    std::uint64_t m_generation = 0, m_jobGeneration = 0;
    bool m_jobReadsDocument = false;
    bool m_jobRunning = false;  ///< a job started and its result is not installed yet
    QTimer m_start;             ///< starts the scheduled job: at once, or once edits pause
    QElapsedTimer m_sinceEdit;  ///< since the last edit of the motion (invalid: none since the content came)
    int m_editPauseMs = kEditPauseMs;
    QFutureWatcher<std::shared_ptr<const core::GaitAnalysis>> m_watcher;
};

}  // namespace kinema::ui
