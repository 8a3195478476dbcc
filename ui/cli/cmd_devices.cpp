#include <cstdio>

#include "engine/gpu/context.h"
#include "ui/cli/commands.h"

namespace s2d::cli {

void add_devices_command(CLI::App& app, Action& action) {
    CLI::App* cmd = app.add_subcommand("devices", "List the Vulkan devices and whether s2d can use them");
    cmd->callback([&action] {
        action = [] {
            for (const gpu::DeviceInfo& d : gpu::list_devices())
                std::printf("%u: %s (%s, Vulkan %u.%u)%s%s\n", d.index, d.name.c_str(), d.type.c_str(),
                            VK_API_VERSION_MAJOR(d.api_version), VK_API_VERSION_MINOR(d.api_version),
                            d.usable ? "" : " - unusable, lacks ", d.usable ? "" : d.unusable_reason.c_str());
            return 0;
        };
    });
}

}  // namespace s2d::cli
