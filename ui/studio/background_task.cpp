#include "ui/studio/background_task.h"

#include <chrono>

namespace s2d::studio {

BackgroundTask::~BackgroundTask() {
    if (running_.valid()) running_.wait();
}

void BackgroundTask::start(std::string what, Job job) {
    queued_.emplace_back(std::move(what), std::move(job));
    if (!running_.valid()) launch_next();
}

void BackgroundTask::launch_next() {
    if (queued_.empty()) return;
    auto [what, job] = std::move(queued_.front());
    queued_.pop_front();
    what_ = std::move(what);
    running_ = std::async(std::launch::async, std::move(job));
}

std::vector<std::string> BackgroundTask::collect(bool wait) {
    std::vector<std::string> errors;
    while (running_.valid()) {
        if (!wait && running_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) break;
        try {
            Completion done = running_.get();
            if (done) done();
        } catch (const std::exception& e) {
            errors.push_back(what_ + " failed: " + e.what());
        }
        launch_next();
        if (!wait) break;  // one a frame
    }
    return errors;
}

std::vector<std::string> BackgroundTask::poll() { return collect(false); }
std::vector<std::string> BackgroundTask::drain() { return collect(true); }

}  // namespace s2d::studio
