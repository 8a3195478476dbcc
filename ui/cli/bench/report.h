#pragma once
// What `s2d bench` prints: a Markdown table (docs/performance.md's speed tables are pasted from it), a
// summary line per stage, or JSON for scripts.
#include <string>

#include <nlohmann/json.hpp>

#include "ui/cli/bench/stages.h"

namespace s2d::cli::bench {

std::string format_table(const BenchReport& report);
std::string format_summary(const BenchReport& report);
nlohmann::json to_json(const BenchReport& report);

}  // namespace s2d::cli::bench
