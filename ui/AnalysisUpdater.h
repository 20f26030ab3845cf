#pragma once
// Keeps the document's analysis current after edits and norm set changes, off the UI thread: jobs run
// one at a time in a worker; edits made while one runs are gathered into the next job.

#include <memory>
#include <set>

#include <QFutureWatcher>
#include <QObject>

#include "core/NormSet.h"

namespace kinema::ui {

class Document;
class MotionAnalysis;

class AnalysisUpdater : public QObject {
    Q_OBJECT
public:
    AnalysisUpdater(Document* document, QObject* parent = nullptr);
    ~AnalysisUpdater() override;

    /// Compares with `norms` from now on (recomputes the report).
    void setNormSet(std::shared_ptr<const core::NormSet> norms);
    std::shared_ptr<const core::NormSet> normSet() const { return m_norms; }
    bool isBusy() const { return m_watcher.isRunning(); }
    /// Blocks until no job runs and none is pending (tests).
    void waitForIdle();

private:
    void onFramesChanged(int first, int last);
    void startNext();
    void onFinished();

    Document* m_document;
    std::shared_ptr<const core::NormSet> m_norms;
    std::set<int> m_pendingFrames;
    bool m_normsPending = false;
    int m_generation = 0;
    int m_jobGeneration = 0;
    QFutureWatcher<std::shared_ptr<const MotionAnalysis>> m_watcher;
};

}  // namespace kinema::ui
