#pragma once
// Loads a BVH file (or bakes the demo) off the UI thread: read and forward kinematics of all frames,
// with progress and cancel. Results arrive on the UI thread through signals. The analysis is not part
// of loading: AnalysisUpdater computes it after the document is shown (first frame sooner).

#include <atomic>
#include <functional>
#include <memory>

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QTimer>

#include "ui/document/Document.h"

namespace kinema::ui {

/// The outcome of one load job.
struct LoadOutcome {
    std::unique_ptr<DocumentContent> content;  ///< set on success
    QString error;                             ///< the reader's message ("file:line:column: ...")
    bool cancelled = false;
};

/// One load at a time; starting a new one cancels the running one. The loader owns what its jobs make:
/// a job replaced or still running when the loader is destroyed is cancelled, waited for and freed.
class FileLoader : public QObject {
    Q_OBJECT
public:
    /// The work of one job (loadNow's signature): `source` is a path or "demo:NAME".
    using Work = std::function<LoadOutcome(const QString& source, const std::atomic<bool>& cancelFlag,
                                           const std::function<void(double)>& progress)>;

    /// `work` runs each job: loadNow, or a stand-in in tests.
    explicit FileLoader(QObject* parent = nullptr, Work work = &FileLoader::loadNow);
    /// Cancels the running job, waits for it and frees its content.
    ~FileLoader() override;

    /// Starts reading `path` in a worker thread (after cancelling, waiting for and freeing a running job).
    void loadFile(const QString& path);
    /// Starts baking the built-in demo `name` ("normal", ...) in a worker thread.
    void loadDemo(const QString& name);
    /// Asks the running job to stop; it ends with cancelled().
    void cancel();
    /// True from the start of a job until its loaded/failed/cancelled signal was emitted.
    bool isRunning() const;
    /// Blocks until the running job ended (tests and shutdown).
    void waitForFinished();

    /// The work itself, runnable on any thread; a failure (any std::exception) is reported in the outcome, not thrown. `cancelFlag` stops it when set.
    /// `path` "demo:NAME" bakes a demo. The content has no analysis.
    static LoadOutcome loadNow(const QString& path, const std::atomic<bool>& cancelFlag,
                               const std::function<void(double)>& progress = {});

signals:
    /// Fraction in [0, 1]; emitted at most ten times a second (the UI thread polls the job's progress).
    void progressChanged(double fraction);
    /// Success: take the content with takeContent().
    void loaded();
    void failed(const QString& message);
    void cancelled();

public:
    /// The content of the last successful load (once, after loaded()).
    std::unique_ptr<DocumentContent> takeContent() { return std::move(m_content); }

private:
    /// What the UI thread and one job share. The job writes its outcome, then sets `done` (release); the
    /// UI thread reads the outcome only after it saw `done` (acquire), so the hand-off does not rely on
    /// Qt's locks (which ThreadSanitizer cannot see). Whoever holds the last pointer frees the outcome.
    struct JobState {
        std::atomic<bool> cancel{false};
        std::atomic<double> progress{-1.0};  ///< none yet
        LoadOutcome outcome;
        std::atomic<bool> done{false};
    };

    void start(const QString& source);
    /// Cancels the running job, waits for it and frees what it made (nothing to deliver).
    void discardJob();
    /// Moves the ended job's outcome out and forgets the job.
    LoadOutcome takeOutcome();
    void onFinished();
    void pollProgress();

    Work m_work;
    QFutureWatcher<void>* m_watcher = nullptr;  ///< the running job; null once its outcome is taken
    std::shared_ptr<JobState> m_job;
    QTimer m_progressTimer;
    double m_shownProgress = -1.0;
    std::unique_ptr<DocumentContent> m_content;
};

}  // namespace kinema::ui
