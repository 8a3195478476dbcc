#include "ui/studio/frame_stats.h"

#include <algorithm>
#include <cstdio>

#include <unistd.h>

namespace s2d::studio {
namespace {

double median_of(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

double resident_mb() {
    std::FILE* f = std::fopen("/proc/self/statm", "r");
    if (!f) return 0.0;
    long pages = 0, resident = 0;
    const int read = std::fscanf(f, "%ld %ld", &pages, &resident);
    std::fclose(f);
    return read == 2 ? double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0) : 0.0;
}

void FrameStats::frame_done(Clock::time_point start, long device_blocks) {
    ++frames_;
    if (frames_ == kWarmUpFrames) resident_after_warm_up_mb_ = resident_mb(), blocks_after_warm_up_ = device_blocks;
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    frame_ms_.push_back(ms);
    recent_ms_.push_back(ms);
    if (recent_ms_.size() > 120) recent_ms_.pop_front();
}

void FrameStats::candidates_shown() {
    if (!stroke_ended_) return;
    gallery_ms_.push_back(std::chrono::duration<double, std::milli>(Clock::now() - *stroke_ended_).count());
    stroke_ended_.reset();
}

double FrameStats::median_ms() const { return median_of(frame_ms_); }

double FrameStats::recent_median_ms() const { return median_of({recent_ms_.begin(), recent_ms_.end()}); }

nlohmann::json FrameStats::summary(nlohmann::json state, nlohmann::json memory) const {
    if (frame_ms_.size() < 3) return nullptr;
    std::vector<double> v(frame_ms_.begin() + std::min<size_t>(frame_ms_.size() / 10, 30), frame_ms_.end());
    std::sort(v.begin(), v.end());
    auto at = [&](double q) { return v[size_t(q * double(v.size() - 1))]; };
    nlohmann::json j = std::move(state);
    j["frames"] = v.size();
    j["median_ms"] = at(0.5);
    j["p99_ms"] = at(0.99);
    j["max_ms"] = v.back();
    j["fps_median"] = 1000.0 / at(0.5);
    if (frames_ >= kWarmUpFrames) {
        memory["warm_up_frames"] = kWarmUpFrames;
        memory["resident_mb_after_warm_up"] = resident_after_warm_up_mb_;
        memory["resident_mb_at_end"] = resident_mb();
        memory["device_blocks_after_warm_up"] = blocks_after_warm_up_;
        j["memory"] = std::move(memory);
    }
    if (!gallery_ms_.empty()) {
        std::vector<double> g = gallery_ms_;
        std::sort(g.begin(), g.end());
        j["gallery_after_stroke_ms"] = {{"strokes", g.size()}, {"median", g[g.size() / 2]}, {"max", g.back()}};
    }
    return j;
}

}  // namespace s2d::studio
