// s2d: Sketch-to-Design. Every subcommand exits 0 on success and 1 with a one-line message
// on any error (bad input, no Vulkan device, unwritable output).
#include <cstdio>
#include <exception>

#include "engine/gpu/check.h"
#include "engine/gpu/validation.h"
#include "ui/cli/commands.h"
#include "ui/cli/config.h"

int main(int argc, char** argv) {
    s2d::cli::arm_injected_fault_from_environment();
    CLI::App app{"s2d - Sketch-to-Design: design 3D objects by sketching their parts (Xie et al.)"};
    app.set_version_flag("--version", std::string("s2d ") + S2D_VERSION);
    app.require_subcommand(1);
    s2d::cli::GlobalOptions global;
    app.add_option("--device", global.device,
                   "Vulkan device: index or name substring (default: best GPU, else lavapipe)");

    s2d::cli::Action action;
    s2d::cli::add_contours_command(app, global, action);
    s2d::cli::add_devices_command(app, action);
    s2d::cli::add_build_commands(app, global, action);
    s2d::cli::add_shard_commands(app, global, action);
    s2d::cli::add_generate_command(app, action);
    s2d::cli::add_default_database_command(app, action);
    s2d::cli::add_query_command(app, action);
    s2d::cli::add_eval_command(app, action);
    s2d::cli::add_realism_command(app, action);
    s2d::cli::add_design_command(app, global, action);
    s2d::cli::add_studio_command(app, global, action);
    s2d::cli::add_features_command(app, global, action);
    s2d::cli::add_bench_command(app, global, action);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    int code = 1;
    try {
        code = action ? action() : 1;
    } catch (const s2d::gpu::VulkanError& e) {
        // The device failed under the command: say what it means and what to do.
        const VkResult r = e.result();
        const char* hint =
            r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY
                ? "the device ran out of memory: a smaller job (fewer views, smaller drawings) or --backend cpu avoids "
                  "it"
            : r == VK_ERROR_DEVICE_LOST
                ? "the device was lost (a driver reset or a GPU fault): run the command again, or with --backend cpu"
                : "the Vulkan device failed";
        std::fprintf(stderr, "s2d: error: %s\ns2d: %s\n", e.what(), hint);
        code = 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "s2d: error: %s\n", e.what());
        code = 1;
    }
    // Under S2D_VALIDATION=1 (as in the tests) any validation message is a failure.
    if (size_t n = s2d::gpu::validation_messages_in_process(); n > 0) {
        std::fprintf(stderr, "s2d: %zu Vulkan validation message(s); failing\n", n);
        if (code == 0) code = 3;
    }
    return code;
}
