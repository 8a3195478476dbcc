#include "ui/cli/progress.h"

#include <unistd.h>

namespace s2d::cli {

ProgressReporter::ProgressReporter(std::string what)
    : what_(std::move(what)),
      terminal_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void ProgressReporter::update(size_t done, size_t total) {
    auto now = std::chrono::steady_clock::now();
    double elapsed = std::chrono::duration<double>(now - start_).count();
    double rate = elapsed > 0.0 ? double(done) / elapsed : 0.0;
    double eta = rate > 0.0 ? double(total - done) / rate : 0.0;
    int percent = total ? int(100 * done / total) : 100;
    if (terminal_) {
        if (std::chrono::duration<double>(now - last_).count() < 0.1 && done != total) return;
        last_ = now;
        const int width = 30;
        int filled = total ? int(width * done / total) : width;
        std::fprintf(stderr, "\r%s [%s%s] %zu/%zu %.1f/s ETA %.0fs ", what_.c_str(),
                     std::string(size_t(filled), '#').c_str(), std::string(size_t(width - filled), '.').c_str(), done,
                     total, rate, eta);
    } else if (percent / 10 != last_percent_ / 10 || done == total) {
        std::fprintf(stderr, "%s: %zu/%zu (%d%%), %.1f/s, ETA %.0f s\n", what_.c_str(), done, total, percent, rate,
                     eta);
    }
    last_percent_ = percent;
}

void ProgressReporter::finish() {
    if (terminal_) std::fprintf(stderr, "\n");
}

void StageProgress::operator()(const std::string& stage, size_t done, size_t total) {
    if (stage != current_ || !bar_) {
        finish();
        bar_ = std::make_unique<ProgressReporter>(stage);
        current_ = stage;
    }
    bar_->update(done, total);
}

void StageProgress::finish() {
    if (bar_) bar_->finish();
    bar_.reset();
}

}  // namespace s2d::cli
