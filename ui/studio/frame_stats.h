#pragma once
// The studio's own measurements: every frame's time, the recent median for the status line,
// the latency from a stroke's end to its candidates on screen, and memory after the warm-up
// frames and at the end (the soak test reads them). Written as JSON at exit (--frame-stats).
#include <chrono>
#include <deque>
#include <filesystem>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

namespace s2d::studio {

// This process's resident memory in MB (Linux: /proc/self/statm), 0 where unknown.
double resident_mb();

class FrameStats {
public:
    using Clock = std::chrono::steady_clock;
    static constexpr int kWarmUpFrames = 200;

    // A frame that started at `start` has ended; `device_blocks`: the engine's live device
    // memory blocks now.
    void frame_done(Clock::time_point start, long device_blocks);
    void stroke_ended() { stroke_ended_ = Clock::now(); }
    // The gallery now on screen shows candidates: the latency from the last stroke's end.
    void candidates_shown();

    int frames() const { return frames_; }
    double median_ms() const;         // over every frame
    double recent_median_ms() const;  // over the last 120 frames

    // The statistics as JSON, the frames after the first tenth (at most 30: they build
    // pictures and pipelines); `memory` and `state` are the studio's figures, added as they are.
    // Empty (null) with fewer than 3 frames.
    nlohmann::json summary(nlohmann::json state, nlohmann::json memory) const;

private:
    int frames_ = 0;
    std::vector<double> frame_ms_;
    std::deque<double> recent_ms_;
    std::optional<Clock::time_point> stroke_ended_;
    std::vector<double> gallery_ms_;  // stroke end to gallery shown
    double resident_after_warm_up_mb_ = 0.0;
    long blocks_after_warm_up_ = 0;
};

}  // namespace s2d::studio
