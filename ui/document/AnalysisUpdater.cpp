#include "ui/document/AnalysisUpdater.h"

#include <QCoreApplication>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include "ui/document/Document.h"
#include "ui/document/MotionAnalysis.h"

namespace kinema::ui {

AnalysisUpdater::AnalysisUpdater(Document* document, QObject* parent) : QObject(parent), m_document(document) {
    connect(document, &Document::framesChanged, this, &AnalysisUpdater::onFramesChanged);
    connect(document, &Document::aboutToEdit, this, &AnalysisUpdater::onAboutToEdit, Qt::DirectConnection);
    connect(document, &Document::analysisChoicesChanged, this, [this] {
        // From scratch with the new choices; a running job's result is for the old ones.
        m_pendingFrames.clear();
        m_readInPlaceNext = false;
        m_normsPending = false;
        m_fullPending = true;
        ++m_generation;
        startNext();
    });
    connect(document, &Document::contentReset, this, [this] {
        m_spare.reset();
        m_pendingFrames.clear();
        m_readInPlaceNext = false;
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
    connect(&m_watcher, &QFutureWatcher<JobResult>::finished, this, &AnalysisUpdater::onFinished);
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
    if (first < 0 || last < first) return;
    m_pendingFrames.add(static_cast<std::size_t>(first), static_cast<std::size_t>(last));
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
    m_jobRevision = m_document->editRevision();
    if (m_fullPending && m_norms) {
        // From scratch. No edit changes the motion or the poses while this job reads them (onAboutToEdit
        // waits); the shared pointers keep them alive if the document moves on to another file meanwhile.
        m_fullPending = false;
        m_normsPending = false;
        m_pendingFrames.clear();
        m_readInPlaceNext = false;
        const core::Skeleton skeleton = m_document->skeleton();
        std::shared_ptr<const core::Motion> motion = m_document->sharedMotion();
        std::shared_ptr<const core::PoseCache> poses = m_document->sharedPoses();
        const AnalysisChoices choices = m_document->analysisChoices();
        auto norms = m_norms;
        m_jobReadsDocument = true;
        m_watcher.setFuture(QtConcurrent::run([skeleton, motion, poses, norms, choices] {
            return JobResult{MotionAnalysis::create(skeleton, *motion, *poses, norms, choices), {}, false};
        }));
        m_jobRunning = true;
        emit busyChanged(true);
        return;
    }
    auto base = m_document->analysis();
    if (!base) {
        m_pendingFrames.clear();
        m_readInPlaceNext = false;
        m_normsPending = false;
        return;
    }
    if (m_pendingFrames.empty() && !m_normsPending) return;
    const core::FrameRanges frames = m_pendingFrames;
    m_pendingFrames.clear();
    auto norms = m_normsPending ? m_norms : nullptr;
    m_normsPending = false;
    if (m_readInPlaceNext || frames.frameCount() > kCopiedFrames) {
        // In place, as the analysis from scratch (an edit made meanwhile waits): copying the poses of many
        // frames would cost the UI thread about as much as the job. Frames whose unwrapping changed after an
        // edit are recomputed here too, as far as needed.
        m_readInPlaceNext = false;
        std::shared_ptr<const core::PoseCache> poses = m_document->sharedPoses();
        m_jobReadsDocument = true;
        m_watcher.setFuture(QtConcurrent::run([base, frames, norms, poses,
                                               spare = std::move(m_spare)]() mutable {
            try {
                std::shared_ptr<const MotionAnalysis> a = norms ? base->withNorms(norms) : std::move(base);
                base.reset();  // the task may outlive the result: it must not keep the analysis replaced
                if (!frames.empty())
                    a = a->withFrames(
                        frames, [&poses](std::size_t f) { return poses->rotations(f); }, nullptr,
                        std::move(spare));
                return JobResult{{a, {}}, {}, false};
            } catch (const std::exception& e) {
                return JobResult{{nullptr, e.what()}, {}, true};
            }
        }));
    } else {
        // A copy of the edited frames' rotations (small), taken on the UI thread: the job never reads what an
        // edit may write meanwhile.
        const core::PoseCache& poses = m_document->poses();
        const auto joints = static_cast<std::size_t>(poses.jointCount());
        std::vector<glm::dquat> rotations;
        rotations.reserve(frames.frameCount() * joints);
        for (const core::FrameRange& r : frames.ranges())
            rotations.insert(rotations.end(), poses.rotations(r.first), poses.rotations(r.last) + joints);
        m_watcher.setFuture(QtConcurrent::run([base, frames, norms, joints, rotations = std::move(rotations),
                                               spare = std::move(m_spare)]() mutable {
            try {
                std::shared_ptr<const MotionAnalysis> a = norms ? base->withNorms(norms) : std::move(base);
                base.reset();  // the task may outlive the result: it must not keep the analysis replaced
                std::vector<std::size_t> left;
                if (!frames.empty()) {
                    // Frame f's rotations: where its range starts in the copy plus its offset in the range.
                    const auto rotationsOf = [&frames, &rotations,
                                              joints](std::size_t f) -> const glm::dquat* {
                        std::size_t offset = 0;
                        for (const core::FrameRange& r : frames.ranges()) {
                            if (r.contains(f)) return rotations.data() + (offset + f - r.first) * joints;
                            offset += r.count();
                        }
                        return nullptr;
                    };
                    a = a->withFrames(frames, rotationsOf, &left, std::move(spare));
                }
                return JobResult{{a, {}}, std::move(left), false};
            } catch (const std::exception& e) {
                return JobResult{{nullptr, e.what()}, {}, true};
            }
        }));
    }
    m_jobRunning = true;
    emit busyChanged(true);
}

void AnalysisUpdater::onFinished() {
    m_jobRunning = false;
    m_jobReadsDocument = false;
    if (m_jobGeneration == m_generation && m_watcher.result().failed) {
        m_fullPending = true;  // never expected: an update that could not be made; analyse from scratch
    } else if (m_jobGeneration == m_generation) {
        const JobResult job = m_watcher.result();
        // Frames after an edit whose unwrapping changed: the next job recomputes them from there, in place.
        for (std::size_t f : job.left) m_pendingFrames.add(f, f);
        if (!job.left.empty()) m_readInPlaceNext = true;
        std::shared_ptr<const MotionAnalysis> replaced = m_document->analysis();
        m_document->setAnalysis(job.result.analysis, QString::fromStdString(job.result.error),
                                job.left.empty() ? m_jobRevision : Document::kAnalysisIncomplete);
        // The views have let go of the one replaced (analysisChanged): when nothing holds it any more, the
        // next update copies into it. Only this thread can take a new reference, so a count of 1 is final.
        if (replaced && replaced != job.result.analysis && replaced.use_count() == 1)
            m_spare = std::const_pointer_cast<MotionAnalysis>(std::move(replaced));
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
