#pragma once
// Progress of a long job: a bar with rate and ETA on a terminal, plain lines otherwise.
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

namespace s2d::cli {

class ProgressReporter {
public:
    explicit ProgressReporter(std::string what);
    void update(size_t done, size_t total);
    void finish();

private:
    std::string what_;
    bool terminal_;
    std::chrono::steady_clock::time_point start_, last_;
    int last_percent_ = -1;
};

// A bar per stage of a job that reports (stage, done, total): a new bar whenever the stage
// changes. Pass as the callback of database::build.
class StageProgress {
public:
    void operator()(const std::string& stage, size_t done, size_t total);
    void finish();
    ~StageProgress() { finish(); }

private:
    std::string current_;
    std::unique_ptr<ProgressReporter> bar_;
};

}  // namespace s2d::cli
