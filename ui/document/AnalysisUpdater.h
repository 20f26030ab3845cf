#pragma once
// Computes the document's analysis off the UI thread: the whole analysis when a new content arrives
// (the loader leaves it out so that the first frame shows sooner) or the user's analysis choices change,
// then keeps it current after edits and norm set changes. Jobs run one at a time in a worker; the frames
// edits change are gathered as ranges (merged as they come) and the next job recomputes them once, with the
// report, in one copy of the analysis.

#include <cstdint>
#include <memory>
#include <vector>

#include <QFutureWatcher>
#include <QObject>

#include "core/FrameRanges.h"
#include "core/NormSet.h"
#include "ui/document/MotionAnalysis.h"

namespace kinema::ui {

class Document;

class AnalysisUpdater : public QObject {
    Q_OBJECT
public:
    /// Edits of at most this many frames are analysed from a copy of their poses (the UI stays free to edit
    /// meanwhile); larger ones read the document's poses in place (an edit made meanwhile waits for them).
    static constexpr std::size_t kCopiedFrames = 4096;

    AnalysisUpdater(Document* document, QObject* parent = nullptr);
    ~AnalysisUpdater() override;

    /// Compares with `norms` from now on (recomputes the report).
    void setNormSet(std::shared_ptr<const core::NormSet> norms);
    std::shared_ptr<const core::NormSet> normSet() const { return m_norms; }
    /// True from the start of a job until its result is installed (the table shows "Analysing" while
    /// the document has no analysis yet). QFutureWatcher::isRunning() turns false before that.
    bool isBusy() const { return m_jobRunning || m_startQueued; }
    /// True while a job's work runs on its thread (its result may still wait for the event loop after).
    bool isJobWorking() const { return m_watcher.isRunning(); }
    /// Blocks until no job runs and none is pending (tests).
    void waitForIdle();

signals:
    void busyChanged(bool busy);

private:
    void onFramesChanged(int first, int last);
    void onAboutToEdit();
    void startNext();
    void onFinished();

    /// What a job made: the analysis (or why none), and frames after an edit whose unwrapping changed but
    /// whose poses the job did not have (recomputed by the next job, in place).
    struct JobResult {
        AnalysisResult result;
        std::vector<std::size_t> left;
        bool failed = false;  ///< an update threw (no analysis made): analyse from scratch instead
    };

    Document* m_document;
    std::shared_ptr<const core::NormSet> m_norms;
    core::FrameRanges m_pendingFrames;  ///< edited frames not yet analysed
    bool m_readInPlaceNext =
        false;  ///< the next job reads the document's poses (re-unwrapping after an edit)
    std::uint64_t m_jobRevision = 0;  ///< the document's edit revision the running job reads
    /// The analysis the last update replaced, when nothing else held it: the next update copies into it.
    std::shared_ptr<MotionAnalysis> m_spare;
    bool m_normsPending = false;
    bool m_fullPending = false;  ///< a new content (or a first norm set) needs an analysis from scratch
    int m_generation = 0;
    int m_jobGeneration = 0;
    bool m_jobRunning = false;
    bool m_startQueued = false;  ///< a new content's analysis starts once the event loop turns
    bool m_jobReadsDocument = false;  ///< the running job reads the document's motion and poses
    QFutureWatcher<JobResult> m_watcher;
};

}  // namespace kinema::ui
