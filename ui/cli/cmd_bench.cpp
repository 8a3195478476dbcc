// s2d bench [--quick] [--json FILE] [--plot FILE.png] [--device N]: the throughput of every stage on the CPU and
// on a Vulkan device, side by side (ui/cli/bench/stages.h).
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "engine/io/atomic_file.h"
#include "ui/cli/bench/plot.h"
#include "ui/cli/bench/report.h"
#include "ui/cli/bench/stages.h"
#include "ui/cli/commands.h"
#include "ui/cli/config.h"

namespace s2d::cli {

void add_bench_command(CLI::App& app, const GlobalOptions& global, Action& action) {
    CLI::App* cmd =
        app.add_subcommand("bench", "Throughput of every stage on the CPU and on the Vulkan device, side by side");
    auto options = std::make_shared<bench::BenchOptions>();
    auto json_path = std::make_shared<std::string>();
    auto plot_path = std::make_shared<std::string>();
    cmd->add_flag("--quick", options->quick, "A small input and one timed run per path (seconds instead of minutes)");
    cmd->add_option("--json", *json_path, "Also write the results as JSON to this file");
    cmd->add_option("--plot", *plot_path, "Also draw each stage's Vulkan / CPU ratio into this PNG");
    cmd->callback([&action, &global, options, json_path, plot_path] {
        action = [&global, options, json_path, plot_path] {
            // Refused before minutes of measuring, not after.
            for (const std::string* path : {json_path.get(), plot_path.get()}) {
                if (path->empty()) continue;
                std::filesystem::path folder = std::filesystem::absolute(*path).parent_path();
                if (!std::filesystem::is_directory(folder))
                    throw std::runtime_error(*path + ": cannot write the results: folder " + folder.string() +
                                             " does not exist");
            }
            gpu::Context context(context_options_from_environment(global.device));
            bench::BenchReport report = bench::run_bench(context, *options, [](const std::string& stage) {
                std::fprintf(stderr, "bench: %s\n", stage.c_str());
            });
            std::printf("%s\n%s", bench::format_table(report).c_str(), bench::format_summary(report).c_str());
            if (!json_path->empty()) {
                io::write_file_atomically(*json_path, bench::to_json(report).dump(2) + "\n");
                std::printf("wrote %s\n", json_path->c_str());
            }
            if (!plot_path->empty()) {
                bench::write_ratio_plot(*plot_path, report);
                std::printf("wrote %s\n", plot_path->c_str());
            }
            return 0;
        };
    });
}

}  // namespace s2d::cli
