#pragma once
// Slow work off the UI thread (export, save, open), so the canvas keeps drawing: jobs run one
// after another, in the order asked, on a thread of their own; each returns what to do with
// its result, which runs on the UI thread between frames (poll()).
#include <deque>
#include <functional>
#include <future>
#include <optional>
#include <string>

namespace s2d::studio {

class BackgroundTask {
public:
    using Completion = std::function<void()>;
    using Job = std::function<Completion()>;
    ~BackgroundTask();  // waits for the job running; the ones still queued are dropped (drain() first)

    bool busy() const { return running_.valid() || !queued_.empty(); }
    const std::string& what() const { return what_; }  // "exporting", ...: for the status line

    // Queues `job` (named `what`). It must not touch the UI's state: it gets copies, and
    // hands back a completion that may.
    void start(std::string what, Job job);
    // On the UI thread, once a frame: runs the completion of a finished job and starts the
    // next. Returns the messages of jobs that threw.
    std::vector<std::string> poll();
    // Waits for every job and runs their completions (at exit, so nothing asked is lost).
    std::vector<std::string> drain();

private:
    void launch_next();
    std::vector<std::string> collect(bool wait);

    std::future<Completion> running_;
    std::string what_;
    std::deque<std::pair<std::string, Job>> queued_;
};

}  // namespace s2d::studio
