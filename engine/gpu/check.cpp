#include "engine/gpu/check.h"

namespace s2d::gpu {

std::string result_name(VkResult result) {
    switch (result) {
#define S2D_RESULT(name) \
    case name: return #name;
        S2D_RESULT(VK_SUCCESS)
        S2D_RESULT(VK_NOT_READY)
        S2D_RESULT(VK_TIMEOUT)
        S2D_RESULT(VK_EVENT_SET)
        S2D_RESULT(VK_EVENT_RESET)
        S2D_RESULT(VK_INCOMPLETE)
        S2D_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
        S2D_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        S2D_RESULT(VK_ERROR_INITIALIZATION_FAILED)
        S2D_RESULT(VK_ERROR_DEVICE_LOST)
        S2D_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
        S2D_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
        S2D_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
        S2D_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
        S2D_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
        S2D_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
        S2D_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
        S2D_RESULT(VK_ERROR_FRAGMENTED_POOL)
        S2D_RESULT(VK_ERROR_UNKNOWN)
        S2D_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
        S2D_RESULT(VK_ERROR_INVALID_EXTERNAL_HANDLE)
        S2D_RESULT(VK_ERROR_FRAGMENTATION)
        S2D_RESULT(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
        S2D_RESULT(VK_PIPELINE_COMPILE_REQUIRED)
        S2D_RESULT(VK_ERROR_SURFACE_LOST_KHR)
        S2D_RESULT(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
        S2D_RESULT(VK_SUBOPTIMAL_KHR)
        S2D_RESULT(VK_ERROR_OUT_OF_DATE_KHR)
        S2D_RESULT(VK_ERROR_VALIDATION_FAILED_EXT)
#undef S2D_RESULT
        default: return "VkResult(" + std::to_string(static_cast<int>(result)) + ")";
    }
}

void throw_vulkan_error(VkResult result, const char* call, const char* file, int line) {
    throw VulkanError(
        result, std::string(call) + " failed with " + result_name(result) + " at " + file + ":" + std::to_string(line));
}

}  // namespace s2d::gpu
