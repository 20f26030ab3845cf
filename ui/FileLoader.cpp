#include "ui/FileLoader.h"

#include <chrono>

#include <QFileInfo>
#include <QMetaObject>
#include <QtConcurrent/QtConcurrentRun>

#include "core/Error.h"
#include "core/HugePages.h"
#include "io/DemoGaits.h"

namespace kinema::ui {
namespace {

constexpr double kReadShare = 0.7;  // fraction of the progress bar for reading, the rest for poses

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

FileLoader::FileLoader(QObject* parent, Work work) : QObject(parent), m_work(std::move(work)) {}

FileLoader::~FileLoader() { discardJob(); }

LoadOutcome FileLoader::loadNow(const QString& source, const std::atomic<bool>& cancelFlag,
                                const std::function<void(double)>& progress) {
    LoadOutcome outcome;
    try {
        if (source.startsWith(QStringLiteral("demo:"))) {
            const std::string name = source.mid(5).toStdString();
            io::BvhDocument bvh = io::bakeDemoGait(name, 4, 60.0);
            outcome.content = finishContent(std::move(bvh), cancelFlag, progress);
            outcome.content->isDemo = true;
            QString title = QString::fromStdString(name);
            for (const auto& info : io::demoGaits())
                if (info.name == name) title = QString::fromStdString(info.title);
            outcome.content->displayName = QStringLiteral("Demo: %1").arg(title);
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
    m_watcher->disconnect(this);
    m_watcher->waitForFinished();
    // A job that ended before it saw the cancel made a whole document's content: free it now rather
    // than when the worker thread drops its copy of the future.
    if (const std::shared_ptr<LoadOutcome> outcome = m_watcher->result()) outcome->content.reset();
    delete m_watcher;  // not emitting: none of its signals is connected any more
    m_watcher = nullptr;
}

void FileLoader::start(const QString& source) {
    discardJob();
    m_content.reset();  // a delivered content nobody took belongs to the load being replaced
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    auto cancelFlag = m_cancel;
    FileLoader* self = this;  // outlives the job: the destructor waits for it
    m_watcher = new QFutureWatcher<std::shared_ptr<LoadOutcome>>(this);
    connect(m_watcher, &QFutureWatcher<std::shared_ptr<LoadOutcome>>::finished, this, &FileLoader::onFinished);
    m_watcher->setFuture(QtConcurrent::run([work = m_work, source, cancelFlag, self]() {
        // At most ten updates a second: with a QVTKOpenGLNativeWidget in the window every repaint of the
        // progress bar recomposes the whole window in OpenGL (llvmpipe), which cost the loader its core.
        using Clock = std::chrono::steady_clock;
        Clock::time_point last{};
        bool first = true;
        auto progress = [&](double f) {
            const Clock::time_point now = Clock::now();
            if (!first && now - last < std::chrono::milliseconds(100)) return;
            first = false;
            last = now;
            QMetaObject::invokeMethod(self, [self, f] { emit self->progressChanged(f); }, Qt::QueuedConnection);
        };
        auto outcome = std::make_shared<LoadOutcome>();
        try {
            *outcome = work(source, *cancelFlag, progress);  // loadNow never throws; a stand-in might
        } catch (const std::exception& e) {
            outcome->error = QString::fromStdString(e.what());
        }
        return outcome;
    }));
}

void FileLoader::cancel() {
    if (m_cancel) m_cancel->store(true);
}

bool FileLoader::isRunning() const { return m_watcher != nullptr; }  // until its result is delivered

void FileLoader::waitForFinished() {
    if (m_watcher) m_watcher->waitForFinished();
}

void FileLoader::onFinished() {
    const std::shared_ptr<LoadOutcome> outcome = m_watcher->result();
    m_watcher->deleteLater();  // we are in its finished() signal
    m_watcher = nullptr;
    if (outcome->content) {
        m_content = std::move(outcome->content);
        emit loaded();
    } else if (outcome->cancelled) {
        emit cancelled();
    } else {
        emit failed(outcome->error);
    }
}

}  // namespace kinema::ui
