#include "engine/contours/contour_backend.h"

#include <stdexcept>

namespace s2d::contours {

ContourBackend resolve_backend(ContourBackend requested, const gpu::Context* context) {
    if (requested != ContourBackend::Automatic) return requested;
    if (!context) return ContourBackend::Cpu;
    return context->device_info().type == "cpu" ? ContourBackend::Cpu : ContourBackend::Vulkan;
}

ContourBackend parse_backend(const std::string& name) {
    if (name == "auto") return ContourBackend::Automatic;
    if (name == "vulkan") return ContourBackend::Vulkan;
    if (name == "cpu") return ContourBackend::Cpu;
    throw std::invalid_argument("unknown contour backend '" + name + "' (auto, vulkan, cpu)");
}

const char* backend_name(ContourBackend backend) {
    switch (backend) {
    case ContourBackend::Automatic: return "auto";
    case ContourBackend::Vulkan: return "vulkan";
    case ContourBackend::Cpu: return "cpu";
    }
    return "?";
}

}  // namespace s2d::contours
