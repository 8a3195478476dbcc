#pragma once
// One always-on check for every VkResult: a failure throws gpu::VulkanError carrying the call,
// the result's name, the file and the line, in every build type.
#include <stdexcept>
#include <string>
#include <vulkan/vulkan.h>

namespace s2d::gpu {

class VulkanError : public std::runtime_error {
public:
    VulkanError(VkResult result, const std::string& message) : std::runtime_error(message), result_(result) {}
    VkResult result() const { return result_; }

private:
    VkResult result_;
};

// "VK_ERROR_OUT_OF_DEVICE_MEMORY" and so on; "VkResult(<n>)" for codes it does not know.
std::string result_name(VkResult result);

[[noreturn]] void throw_vulkan_error(VkResult result, const char* call, const char* file, int line);

}  // namespace s2d::gpu

// Evaluates a Vulkan call once; throws unless it returned VK_SUCCESS. Calls that may return
// other success codes (VK_SUBOPTIMAL_KHR, VK_TIMEOUT) handle them by name at the call site.
#define S2D_VK_CHECK(call)                                                                                           \
    do {                                                                                                             \
        VkResult s2d_vk_result_ = (call);                                                                            \
        if (s2d_vk_result_ != VK_SUCCESS) ::s2d::gpu::throw_vulkan_error(s2d_vk_result_, #call, __FILE__, __LINE__); \
    } while (0)
