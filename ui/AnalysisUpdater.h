#pragma once
// Computes the document's analysis off the UI thread: the whole analysis when a new content arrives
// (the loader leaves it out so that the first frame shows sooner) or the user's analysis choices change,
// then keeps it current after edits and norm set changes. Jobs run one at a time in a worker; edits made
// while one runs are gathered into the next job.

#include <memory>
#include <set>

#include <QFutureWatcher>
#include <QObject>

#include "core/NormSet.h"
#include "ui/MotionAnalysis.h"

namespace kinema::ui {

class Document;

class AnalysisUpdater : public QObject {
    Q_OBJECT
public:
    AnalysisUpdater(Document* document, QObject* parent = nullptr);
    ~AnalysisUpdater() override;

    /// Compares with `norms` from now on (recomputes the report).
    void setNormSet(std::shared_ptr<const core::NormSet> norms);
    std::shared_ptr<const core::NormSet> normSet() const { return m_norms; }
    /// True from the start of a job until its result is installed (the table shows "Analysing" while
    /// the document has no analysis yet). QFutureWatcher::isRunning() turns false before that.
    bool isBusy() const { return m_jobRunning || m_startQueued; }
    /// Blocks until no job runs and none is pending (tests).
    void waitForIdle();

signals:
    void busyChanged(bool busy);

private:
    void onFramesChanged(int first, int last);
    void onAboutToEdit();
    void startNext();
    void onFinished();

    Document* m_document;
    std::shared_ptr<const core::NormSet> m_norms;
    std::set<int> m_pendingFrames;
    bool m_normsPending = false;
    bool m_fullPending = false;  ///< a new content (or a first norm set) needs an analysis from scratch
    int m_generation = 0;
    int m_jobGeneration = 0;
    bool m_jobRunning = false;
    bool m_startQueued = false;  ///< a new content's analysis starts once the event loop turns
    bool m_jobReadsDocument = false;  ///< the running job reads the document's motion and poses
    QFutureWatcher<AnalysisResult> m_watcher;
};

}  // namespace kinema::ui
