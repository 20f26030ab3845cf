#include "ui/AnalysisUpdater.h"

#include <QCoreApplication>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include "ui/Document.h"
#include "ui/MotionAnalysis.h"

namespace kinema::ui {

AnalysisUpdater::AnalysisUpdater(Document* document, QObject* parent) : QObject(parent), m_document(document) {
    connect(document, &Document::framesChanged, this, &AnalysisUpdater::onFramesChanged);
    connect(document, &Document::aboutToEdit, this, &AnalysisUpdater::onAboutToEdit, Qt::DirectConnection);
    connect(document, &Document::analysisChoicesChanged, this, [this] {
        // From scratch with the new choices; a running job's result is for the old ones.
        m_pendingFrames.clear();
        m_normsPending = false;
        m_fullPending = true;
        ++m_generation;
        startNext();
    });
    connect(document, &Document::contentReset, this, [this] {
        m_pendingFrames.clear();
        m_normsPending = false;
        m_fullPending = !m_document->analysis();  // a loaded file has none yet
        ++m_generation;  // a running job's result belongs to the old content
        m_jobReadsDocument = false;  // it reads the old content's motion and poses, which it keeps alive
        // After the first frame is drawn: a job started now would compete with that render for a core.
        m_startQueued = true;
        QTimer::singleShot(0, this, [this, generation = m_generation] {
            if (generation != m_generation) return;  // replaced again meanwhile: that reset queued its own
            m_startQueued = false;
            startNext();
            if (!m_jobRunning) emit busyChanged(false);  // nothing to compute (no norm set)
        });
    });
    connect(&m_watcher, &QFutureWatcher<AnalysisResult>::finished, this, &AnalysisUpdater::onFinished);
}

AnalysisUpdater::~AnalysisUpdater() { m_watcher.waitForFinished(); }

void AnalysisUpdater::setNormSet(std::shared_ptr<const core::NormSet> norms) {
    m_norms = std::move(norms);
    if (m_document->hasContent() && !m_document->analysis())
        m_fullPending = true;  // none yet (the previous norm set was missing, or none was set)
    else
        m_normsPending = true;
    startNext();
}

void AnalysisUpdater::onFramesChanged(int first, int last) {
    for (int f = first; f <= last; ++f) m_pendingFrames.insert(f);
    startNext();
}

void AnalysisUpdater::onAboutToEdit() {
    // A from-scratch job reads the document's motion and poses in place (copying them would stall the UI
    // after every load): an edit made meanwhile (raw channels, an undo after a change of choices) waits
    // for it. Its frames are analysed by the next job.
    if (!m_jobReadsDocument) return;
    m_watcher.waitForFinished();
    m_jobReadsDocument = false;
}

void AnalysisUpdater::startNext() {
    if (m_jobRunning || !m_document->hasContent()) return;
    m_jobGeneration = m_generation;
    if (m_fullPending && m_norms) {
        // From scratch. No edit changes the motion or the poses while this job reads them (onAboutToEdit
        // waits); the shared pointers keep them alive if the document moves on to another file meanwhile.
        m_fullPending = false;
        m_normsPending = false;
        m_pendingFrames.clear();
        const core::Skeleton skeleton = m_document->skeleton();
        std::shared_ptr<const core::Motion> motion = m_document->sharedMotion();
        std::shared_ptr<const core::PoseCache> poses = m_document->sharedPoses();
        const AnalysisChoices choices = m_document->analysisChoices();
        auto norms = m_norms;
        m_jobReadsDocument = true;
        m_watcher.setFuture(QtConcurrent::run([skeleton, motion, poses, norms, choices] {
            return MotionAnalysis::create(skeleton, *motion, *poses, norms, choices);
        }));
        m_jobRunning = true;
        emit busyChanged(true);
        return;
    }
    auto base = m_document->analysis();
    if (!base) {
        m_pendingFrames.clear();
        m_normsPending = false;
        return;
    }
    if (m_pendingFrames.empty() && !m_normsPending) return;
    // Snapshot the inputs on the UI thread: the rotations of the edited frames (small).
    std::vector<std::pair<int, std::vector<glm::dquat>>> frames;
    const core::PoseCache& poses = m_document->poses();
    for (int f : m_pendingFrames) {
        const glm::dquat* r = poses.rotations(static_cast<std::size_t>(f));
        frames.emplace_back(f, std::vector<glm::dquat>(r, r + poses.jointCount()));
    }
    m_pendingFrames.clear();
    auto norms = m_normsPending ? m_norms : nullptr;
    m_normsPending = false;
    m_watcher.setFuture(QtConcurrent::run([base, frames = std::move(frames), norms]() {
        std::shared_ptr<const MotionAnalysis> a = base;
        if (norms) a = a->withNorms(norms);
        for (const auto& [f, rotations] : frames) a = a->withFrame(f, rotations);
        return AnalysisResult{a, {}};
    }));
    m_jobRunning = true;
    emit busyChanged(true);
}

void AnalysisUpdater::onFinished() {
    m_jobRunning = false;
    m_jobReadsDocument = false;
    if (m_jobGeneration == m_generation) {
        const AnalysisResult result = m_watcher.result();
        m_document->setAnalysis(result.analysis, QString::fromStdString(result.error));
    }
    startNext();
    if (!m_jobRunning) emit busyChanged(false);
}

void AnalysisUpdater::waitForIdle() {
    const auto pending = [this] {
        return m_jobRunning || m_startQueued || (m_document->hasContent() &&
                                (!m_pendingFrames.empty() || m_normsPending || (m_fullPending && m_norms)));
    };
    while (pending()) {
        m_watcher.waitForFinished();
        QCoreApplication::processEvents();
    }
}

}  // namespace kinema::ui
