// Background jobs lower their own thread's priority, and only their own: the UI thread keeps its.

#include <thread>

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include "ui/BackgroundPriority.h"

namespace {

int niceOfThisThread() { return ::getpriority(PRIO_PROCESS, static_cast<id_t>(::gettid())); }

TEST(BackgroundPriorityTest, LowersTheCallingThreadAndTheThreadsItStarts) {
    const int before = niceOfThisThread();
    int job = -100, child = -100;
    std::thread([&] {
        kinema::ui::runAtBackgroundPriority();
        kinema::ui::runAtBackgroundPriority();  // idempotent
        job = niceOfThisThread();
        std::thread([&] { child = niceOfThisThread(); }).join();
    }).join();
    EXPECT_GE(job, 10);
    EXPECT_EQ(child, job);  // the pose cache's threads inherit it
    EXPECT_EQ(niceOfThisThread(), before);
}

}  // namespace
