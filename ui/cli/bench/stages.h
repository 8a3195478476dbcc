#pragma once
// `s2d bench`: every stage of the drawing-to-words pipeline run on the CPU and on a Vulkan
// device over the same real input (the parts of a generated chair drawn from the view sphere),
// timed after a warm-up (pipelines compile on first use), each path as the database build
// runs it (the CPU path on every thread).
#include <functional>
#include <string>
#include <vector>

#include "engine/gpu/context.h"
#include "ui/cli/bench/peak.h"

namespace s2d::cli::bench {

struct BenchOptions {
    bool quick = false;  // a small input and one timed run per path (seconds, not minutes)
};

struct StageResult {
    std::string name;        // e.g. "thinning"
    std::string unit;        // what an item is: "views", "images"
    size_t items = 0;        // items per run
    double cpu_per_s = 0.0;  // items per second; 0 when the path was not run
    double vulkan_per_s = 0.0;
    double flops_per_item = 0.0;  // floating-point operations an item costs, where counted
    double cpu_work_share = 1.0;  // the share of them the CPU path performs (a pruned search: less)
    std::string note;             // how the two paths were run

    double ratio() const { return cpu_per_s > 0.0 ? vulkan_per_s / cpu_per_s : 0.0; }
};

struct BenchReport {
    std::string device;       // the Vulkan device's name
    std::string device_type;  // "cpu", "discrete", ...
    CpuPeak cpu_peak;
    bool quick = false;
    std::string input;  // what was drawn
    std::vector<StageResult> stages;
};

using BenchProgress = std::function<void(const std::string& stage)>;

BenchReport run_bench(gpu::Context& context, const BenchOptions& options, const BenchProgress& progress = {});

}  // namespace s2d::cli::bench
