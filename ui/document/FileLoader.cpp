#include "ui/document/FileLoader.h"

#include <QCoreApplication>

#include "ui/document/Vocabulary.h"

#include <QFileInfo>
#include <QtConcurrent/QtConcurrentRun>

#include "core/Error.h"
#include "core/HugePages.h"
#include "io/CurveSetFile.h"
#include "io/DemoGaits.h"

namespace kinema::ui {
namespace {

constexpr double kReadShare = 0.7;  // fraction of the progress bar for reading, the rest for poses
// A gait made from a curve set (a demo, a .cset file) is baked for this many cycles at this frame rate.
constexpr int kGaitCycles = 4;
constexpr double kGaitFrameRate = 60.0;

std::unique_ptr<DocumentContent> finishContent(io::BvhDocument bvh, const std::atomic<bool>& cancelFlag,
                                               const std::function<void(double)>& progress) {
    auto content = std::make_unique<DocumentContent>();
    content->bvh = std::move(bvh);
    const core::Motion& captured = content->bvh.motion;
    content->effective = std::make_shared<core::Motion>(core::copyWithHugePages(captured.values()),
                                                        captured.channelCount(), captured.frameTimeSeconds());
    core::ProgressCallback fk = [&](double f) {
        if (progress) progress(kReadShare + (1.0 - kReadShare) * f);
        return !cancelFlag.load();
    };
    content->poses = std::make_shared<core::PoseCache>(content->bvh.skeleton, *content->effective, fk);
    if (cancelFlag.load()) throw CancelledError();
    return content;
}

}  // namespace

FileLoader::FileLoader(QObject* parent, Work work) : QObject(parent), m_work(std::move(work)) {
    // At most ten updates a second: with a QVTKOpenGLNativeWidget in the window every repaint of the
    // progress bar recomposes the whole window in OpenGL (llvmpipe), which cost the loader its core. The
    // job only stores its progress; nothing crosses from its thread to this one but the outcome.
    m_progressTimer.setInterval(100);
    connect(&m_progressTimer, &QTimer::timeout, this, &FileLoader::pollProgress);
}

FileLoader::~FileLoader() { discardJob(); }

LoadOutcome FileLoader::loadNow(const QString& source, const std::atomic<bool>& cancelFlag,
                                const std::function<void(double)>& progress) {
    LoadOutcome outcome;
    try {
        if (source.startsWith(QStringLiteral("demo:"))) {
            const std::string name = source.mid(5).toStdString();
            auto set = std::make_shared<const core::CurveSet>(io::loadDemoCurveSet(name));
            io::BvhDocument bvh = io::bakeGaitOnDefaultSkeleton(*set, kGaitCycles, kGaitFrameRate);
            outcome.content = finishContent(std::move(bvh), cancelFlag, progress);
            outcome.content->isDemo = true;
            outcome.content->gaitSet = std::move(set);
            outcome.content->gaitCycles = kGaitCycles;
            outcome.content->gaitFrameRate = kGaitFrameRate;
            QString title = QString::fromStdString(name);
            for (const auto& info : io::demoGaits())
                if (info.name == name) title = vocabulary(info.title);
            outcome.content->displayName = QCoreApplication::translate("kinema::ui::FileLoader", "Demo: %1").arg(title);
        } else if (source.endsWith(QStringLiteral(".cset"), Qt::CaseInsensitive)) {
            // A gait curve set: baked like a demo, its curves editable in the chart.
            std::vector<std::string> warnings;
            auto set = std::make_shared<const core::CurveSet>(io::readCurveSet(source.toStdString(), &warnings));
            if (set->timeBase() != core::TimeBase::GaitCyclePercent)
                throw Error(source.toStdString() + ": the program opens gait-cycle curve sets; bake a clip set "
                                                   "with `kinema bake`");
            io::BvhDocument bvh = io::bakeGaitOnDefaultSkeleton(*set, kGaitCycles, kGaitFrameRate);
            bvh.warnings.insert(bvh.warnings.end(), warnings.begin(), warnings.end());
            outcome.content = finishContent(std::move(bvh), cancelFlag, progress);
            outcome.content->gaitSet = std::move(set);
            outcome.content->gaitCycles = kGaitCycles;
            outcome.content->gaitFrameRate = kGaitFrameRate;
            outcome.content->gaitSetPath = source;
            outcome.content->path = source;
            outcome.content->displayName = QFileInfo(source).fileName();
        } else {
            io::BvhReadOptions options;
            options.progress = [&](double f) {
                if (progress) progress(kReadShare * f);
                return !cancelFlag.load();
            };
            io::BvhDocument bvh = io::readBvhFile(source.toStdString(), options);
            outcome.content = finishContent(std::move(bvh), cancelFlag, progress);
            outcome.content->path = source;
            outcome.content->displayName = QFileInfo(source).fileName();
        }
    } catch (const CancelledError&) {
        outcome.content.reset();
        outcome.cancelled = true;
    } catch (const std::exception& e) {
        outcome.content.reset();
        outcome.error = QString::fromStdString(e.what());
    }
    return outcome;
}

void FileLoader::loadFile(const QString& path) { start(path); }

void FileLoader::loadDemo(const QString& name) { start(QStringLiteral("demo:") + name); }

void FileLoader::discardJob() {
    if (!m_watcher) return;
    cancel();
    m_progressTimer.stop();
    m_watcher->disconnect(this);
    m_watcher->waitForFinished();
    delete m_watcher;  // not emitting: none of its signals is connected any more
    m_watcher = nullptr;
    // A job that ended before it saw the cancel made a whole document's content: freed here, now.
    takeOutcome();
}

LoadOutcome FileLoader::takeOutcome() {
    LoadOutcome outcome;
    if (m_job && m_job->done.load(std::memory_order_acquire)) outcome = std::move(m_job->outcome);
    m_job.reset();
    return outcome;
}

void FileLoader::start(const QString& source) {
    discardJob();
    m_content.reset();  // a delivered content nobody took belongs to the load being replaced
    m_job = std::make_shared<JobState>();
    // The job's first read of the flag pairs with this store, so that ThreadSanitizer sees the hand-off
    // of the new state to the pool thread (Qt makes it under its own lock, which it cannot see).
    m_job->cancel.store(false, std::memory_order_release);
    m_shownProgress = -1.0;
    m_watcher = new QFutureWatcher<void>(this);
    connect(m_watcher, &QFutureWatcher<void>::finished, this, &FileLoader::onFinished);
    m_watcher->setFuture(QtConcurrent::run([work = m_work, source, job = m_job] {
        const auto progress = [&job](double f) { job->progress.store(f, std::memory_order_relaxed); };
        if (job->cancel.load(std::memory_order_acquire)) {  // pairs with the store above
            job->outcome.cancelled = true;  // cancelled before it began
        } else {
            try {
                job->outcome = work(source, job->cancel, progress);  // loadNow reports its failures; a stand-in might throw
            } catch (const std::exception& e) {
                job->outcome = LoadOutcome{};
                job->outcome.error = QString::fromStdString(e.what());
            }
        }
        job->done.store(true, std::memory_order_release);  // the outcome is the UI thread's from here on
    }));
    m_progressTimer.start();
}

void FileLoader::cancel() {
    if (m_job) m_job->cancel.store(true);
}

bool FileLoader::isRunning() const { return m_watcher != nullptr; }  // until its result is delivered

void FileLoader::waitForFinished() {
    if (m_watcher) m_watcher->waitForFinished();
}

void FileLoader::pollProgress() {
    if (!m_job) return;
    const double f = m_job->progress.load(std::memory_order_relaxed);
    if (f < 0.0 || f == m_shownProgress) return;
    m_shownProgress = f;
    emit progressChanged(f);
}

void FileLoader::onFinished() {
    m_progressTimer.stop();
    m_watcher->deleteLater();  // we are in its finished() signal
    m_watcher = nullptr;
    LoadOutcome outcome = takeOutcome();
    if (outcome.content) {
        m_content = std::move(outcome.content);
        emit loaded();
    } else if (outcome.cancelled) {
        emit cancelled();
    } else {
        emit failed(outcome.error);
    }
}

}  // namespace kinema::ui
