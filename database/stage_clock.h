#pragma once
// How long a build stage took, on the wall clock and in CPU time over all threads: their ratio
// is how many cores the stage kept busy, which the meta records beside the time (a stage that
// runs on one core of two shows as 1.0).
#include <chrono>
#include <ctime>
#include <map>
#include <string>

namespace s2d::database {

class StageClock {
public:
    StageClock() : wall_(std::chrono::steady_clock::now()), cpu_(std::clock()) {}
    double wall_seconds() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_).count();
    }
    double cpu_seconds() const { return double(std::clock() - cpu_) / CLOCKS_PER_SEC; }
    // Adds `name` (wall seconds) and `name`_cpu (CPU seconds) to `stages`.
    void record(std::map<std::string, double>& stages, const std::string& name) const {
        stages[name] += wall_seconds();
        stages[name + "_cpu"] += cpu_seconds();
    }

private:
    std::chrono::steady_clock::time_point wall_;
    std::clock_t cpu_;
};

}  // namespace s2d::database
