#pragma once
// Progress of a long job: a bar with rate and ETA on a terminal, plain lines otherwise.
#include <chrono>
#include <cstdio>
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

}  // namespace s2d::cli
