#include "engine/gpu/backend.h"

#include <cstdio>
#include <stdexcept>

namespace s2d::gpu {

Backend parse_backend(const std::string& name, const std::string& option) {
    if (name == "auto") return Backend::Automatic;
    if (name == "vulkan") return Backend::Vulkan;
    if (name == "cpu") return Backend::Cpu;
    throw std::invalid_argument(option + ": unknown backend '" + name + "' (auto, vulkan, cpu)");
}

const char* backend_name(Backend backend) {
    switch (backend) {
        case Backend::Automatic: return "auto";
        case Backend::Vulkan: return "vulkan";
        case Backend::Cpu: return "cpu";
    }
    return "?";
}

std::unique_ptr<Context> open_device_for(Backend requested, const ContextOptions& options, const std::string& what) {
    if (requested == Backend::Cpu) return nullptr;
    try {
        return std::make_unique<Context>(options);
    } catch (const std::exception& e) {
        if (requested == Backend::Vulkan) throw;
        std::fprintf(stderr, "s2d: note: no usable Vulkan device (%s); %s run on the CPU\n", e.what(), what.c_str());
        return nullptr;
    }
}

Backend resolve_unmeasured(Backend requested, const Context* context) {
    if (requested != Backend::Automatic) return requested;
    if (!context) return Backend::Cpu;
    return context->device_info().type == "cpu" ? Backend::Cpu : Backend::Vulkan;
}

}  // namespace s2d::gpu
