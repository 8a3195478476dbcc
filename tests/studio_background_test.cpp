// The studio's background task (ui/studio/background_task): jobs run off the calling thread,
// one after another in the order asked; their completions run on the thread that polls, one a
// poll; a job that throws is reported by its name; drain() finishes everything asked.
#include <atomic>
#include <thread>

#include <gtest/gtest.h>

#include "ui/studio/background_task.h"

namespace s2d::studio {
namespace {

TEST(BackgroundTask, JobsRunAwayInOrderAndCompleteWhereTheyArePolled) {
    BackgroundTask task;
    const std::thread::id ui = std::this_thread::get_id();
    std::vector<int> order;
    std::atomic<bool> job_on_ui_thread = false;
    for (int i = 0; i < 3; ++i)
        task.start("job " + std::to_string(i), [&, i]() -> BackgroundTask::Completion {
            if (std::this_thread::get_id() == ui) job_on_ui_thread = true;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            return [&, i] {
                EXPECT_EQ(std::this_thread::get_id(), ui);
                order.push_back(i);
            };
        });
    EXPECT_TRUE(task.busy());
    while (order.size() < 3) {
        const size_t before = order.size();
        EXPECT_TRUE(task.poll().empty());
        EXPECT_LE(order.size(), before + 1);  // one completion a poll
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    EXPECT_EQ(order, (std::vector<int>{0, 1, 2}));
    EXPECT_FALSE(job_on_ui_thread);
    EXPECT_FALSE(task.busy());
}

TEST(BackgroundTask, AFailedJobIsNamedAndDrainFinishesEverything) {
    BackgroundTask task;
    int done = 0;
    task.start("exporting", []() -> BackgroundTask::Completion { throw std::runtime_error("disk full"); });
    task.start("saving", [&]() -> BackgroundTask::Completion { return [&] { ++done; }; });
    std::vector<std::string> errors = task.drain();
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0], "exporting failed: disk full");
    EXPECT_EQ(done, 1);
    EXPECT_FALSE(task.busy());
}

}  // namespace
}  // namespace s2d::studio
