#pragma once
// `s2d bench --plot`: each stage's Vulkan / CPU ratio as a bar on a log scale around 1 (right of
// the line: Vulkan faster), with the device named; the picture docs/performance.md shows beside the table.
#include <filesystem>

#include "ui/cli/bench/stages.h"

namespace s2d::cli::bench {

void write_ratio_plot(const std::filesystem::path& path, const BenchReport& report);

}  // namespace s2d::cli::bench
