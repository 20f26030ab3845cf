// The loader owns what its jobs make: closing the program (destroying the loader or the window) during a
// load or just as it ends, and replacing a load by another, free the content. The tests watch the content
// through a weak pointer to its poses (a stand-in job records it); under ASan (preset asan) LeakSanitizer
// also checks every test here at exit, the real loads included.

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

#include "UiTestSupport.h"
#include "ui/document/FileLoader.h"
#include "ui/app/MainWindow.h"

using namespace kinema;

namespace {

/// The poses of every content the stand-in jobs made, as weak pointers (thread-safe).
class MadeContents {
public:
    void add(const std::shared_ptr<core::PoseCache>& poses) {
        const std::lock_guard<std::mutex> lock(m_mutex);
        m_poses.push_back(poses);
    }
    std::size_t count() const {
        const std::lock_guard<std::mutex> lock(m_mutex);
        return m_poses.size();
    }
    bool alive(std::size_t i) const {
        const std::lock_guard<std::mutex> lock(m_mutex);
        return !m_poses.at(i).expired();
    }
    std::shared_ptr<core::PoseCache> poses(std::size_t i) const {
        const std::lock_guard<std::mutex> lock(m_mutex);
        return m_poses.at(i).lock();
    }

private:
    mutable std::mutex m_mutex;
    std::vector<std::weak_ptr<core::PoseCache>> m_poses;
};

const QString kLate = QStringLiteral("late:");

/// A job that loads as loadNow does and records its content. For a source "late:SOURCE" it then waits until
/// it is cancelled and still returns the content: the cancel came after the load's last check, as when the
/// window closes or another file is opened just as a load ends.
ui::FileLoader::Work recordingWork(const std::shared_ptr<MadeContents>& made) {
    return [made](const QString& source, const std::atomic<bool>& cancelFlag, const std::function<void(double)>& progress) {
        const bool late = source.startsWith(kLate);
        const std::atomic<bool> notYet{false};
        ui::LoadOutcome outcome =
            ui::FileLoader::loadNow(late ? source.mid(kLate.size()) : source, late ? notYet : cancelFlag, progress);
        if (outcome.content) made->add(outcome.content->poses);
        if (late)
            while (!cancelFlag.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        return outcome;
    };
}

}  // namespace

TEST(FileLoaderTest, ClosingDuringALoadFreesWhatTheJobMade) {
    auto loader = std::make_unique<ui::FileLoader>();  // the real job: it sees the cancel
    QSignalSpy progress(loader.get(), &ui::FileLoader::progressChanged);
    loader->loadFile(test::bigBvhFile());
    ASSERT_TRUE(test::waitUntil([&] { return progress.count() > 0 || !loader->isRunning(); }));
    EXPECT_TRUE(loader->isRunning());
    loader.reset();  // as closing the window does: cancels, waits for the job
}

TEST(FileLoaderTest, ClosingJustAsTheLoadEndsFreesTheContent) {
    auto made = std::make_shared<MadeContents>();
    auto loader = std::make_unique<ui::FileLoader>(nullptr, recordingWork(made));
    loader->loadDemo(QStringLiteral("normal"));
    loader->waitForFinished();  // the job is done: its content waits for the event loop to be delivered
    ASSERT_EQ(made->count(), 1u);
    EXPECT_TRUE(made->alive(0));
    loader.reset();
    EXPECT_FALSE(made->alive(0));
}

TEST(FileLoaderTest, ClosingWhenTheCancelComesTooLateFreesTheContent) {
    auto made = std::make_shared<MadeContents>();
    auto loader = std::make_unique<ui::FileLoader>(nullptr, recordingWork(made));
    loader->loadFile(kLate + QStringLiteral("demo:normal"));
    ASSERT_TRUE(test::waitUntil([&] { return made->count() > 0; }));  // made, waiting for the cancel
    loader.reset();  // cancels; the job returns its content all the same
    EXPECT_FALSE(made->alive(0));
}

TEST(FileLoaderTest, ReplacingALoadFreesTheFirstOnesContent) {
    auto made = std::make_shared<MadeContents>();
    ui::FileLoader loader(nullptr, recordingWork(made));
    QSignalSpy loaded(&loader, &ui::FileLoader::loaded);
    loader.loadFile(kLate + QStringLiteral("demo:normal"));
    ASSERT_TRUE(test::waitUntil([&] { return made->count() > 0; }));
    loader.loadDemo(QStringLiteral("normal"));  // cancels the first; it returns its content all the same
    EXPECT_FALSE(made->alive(0));
    ASSERT_TRUE(test::waitUntil([&] { return loaded.count() > 0 || !loader.isRunning(); }));
    EXPECT_EQ(loaded.count(), 1);  // only the second one's
    const std::unique_ptr<ui::DocumentContent> content = loader.takeContent();
    ASSERT_TRUE(content);
    ASSERT_EQ(made->count(), 2u);
    EXPECT_EQ(content->poses, made->poses(1));
    EXPECT_FALSE(made->alive(0));
}

TEST(FileLoaderTest, ReplacingALoadThatJustEndedFreesItsContent) {
    auto made = std::make_shared<MadeContents>();
    ui::FileLoader loader(nullptr, recordingWork(made));
    QSignalSpy loaded(&loader, &ui::FileLoader::loaded);
    loader.loadDemo(QStringLiteral("normal"));
    loader.waitForFinished();  // the first content is made, not yet delivered
    loader.loadDemo(QStringLiteral("normal"));
    EXPECT_FALSE(made->alive(0));
    ASSERT_TRUE(test::waitUntil([&] { return loaded.count() > 0 || !loader.isRunning(); }));
    EXPECT_EQ(loaded.count(), 1);
    EXPECT_TRUE(loader.takeContent());
}

// Closing the main window while it opens a big file (needs OpenGL: xvfb-run -a).
TEST(GlFileLoaderTest, ClosingTheWindowDuringALoadFreesWhatTheJobMade) {
    auto window = std::make_unique<ui::MainWindow>();
    window->resize(1280, 860);
    window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    QSignalSpy progress(&window->loader(), &ui::FileLoader::progressChanged);
    window->openFile(test::bigBvhFile());
    ASSERT_TRUE(test::waitUntil([&] { return progress.count() > 0 || !window->isLoading(); }));
    EXPECT_TRUE(window->isLoading());
    window.reset();
}
