#pragma once
// Each s2d subcommand registers its options on the CLI11 app and returns the action to run.
#include <functional>

#include <CLI/CLI.hpp>

namespace s2d::cli {

using Action = std::function<int()>;

// Options every GPU command accepts.
struct GlobalOptions {
    std::string device;  // --device
};

void add_contours_command(CLI::App& app, const GlobalOptions& global, Action& action);
void add_devices_command(CLI::App& app, Action& action);
void add_build_commands(CLI::App& app, const GlobalOptions& global, Action& action);
void add_shard_commands(CLI::App& app, const GlobalOptions& global, Action& action);
void add_generate_command(CLI::App& app, Action& action);
void add_default_database_command(CLI::App& app, Action& action);
void add_query_command(CLI::App& app, Action& action);
void add_eval_command(CLI::App& app, Action& action);
void add_realism_command(CLI::App& app, Action& action);
void add_design_command(CLI::App& app, const GlobalOptions& global, Action& action);
void add_studio_command(CLI::App& app, const GlobalOptions& global, Action& action);
void add_features_command(CLI::App& app, const GlobalOptions& global, Action& action);
void add_bench_command(CLI::App& app, const GlobalOptions& global, Action& action);

}  // namespace s2d::cli
