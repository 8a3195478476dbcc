#pragma once
// The Vulkan instance, device and queue that every GPU stage runs on. Needs no window.
//
// Device choice: a discrete GPU, else an integrated one, else any other (lavapipe, a CPU
// device, is never filtered out); `device_selector` overrides it with an index into
// list_devices() or a case-insensitive substring of the device name.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

#include "engine/gpu/handle.h"
#include "engine/gpu/validation.h"

namespace s2d::gpu {

struct ContextOptions {
    bool validation = false;       // load VK_LAYER_KHRONOS_validation (with synchronization validation)
    std::string device_selector;   // "" picks automatically; "1" or "llvmpipe" chooses
    bool surface_support = false;  // also enable the window-system extensions (studio)
    // The instance extensions the window system asks for (glfwGetRequiredInstanceExtensions);
    // with surface_support and this empty, the surface extensions of X11 and Wayland.
    std::vector<std::string> surface_extensions;
};

struct DeviceInfo {
    uint32_t index = 0;
    std::string name;
    std::string type;  // "discrete", "integrated", "virtual", "cpu", "other"
    uint32_t api_version = 0;
    bool usable = false;
    std::string unusable_reason;  // the missing feature when !usable
};

// Thrown when no loader, driver or usable device exists; the message says what to install.
class NoDeviceError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Every physical device the loader reports, with whether s2d can use it. Throws NoDeviceError.
std::vector<DeviceInfo> list_devices();

class Context {
public:
    explicit Context(const ContextOptions& options = {});
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physical_device() const { return physical_device_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queue_family() const { return queue_family_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    const DeviceInfo& device_info() const { return info_; }
    bool validation_enabled() const { return validation_enabled_; }
    // Whether shaders may use 64-bit floats (enabled when the device has them).
    bool has_float64() const { return float64_; }
    ValidationSink& validation() { return sink_; }

    // Nanoseconds per timestamp tick.
    double timestamp_period_ns() const { return properties_.limits.timestampPeriod; }

    // A memory type index with all `required` flags among `type_bits`, preferring one that also
    // has `preferred`; throws when none exists.
    uint32_t find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                              VkMemoryPropertyFlags preferred = 0) const;

    // Records commands with `record` into a fresh command buffer, submits it and waits.
    void submit_and_wait(const std::function<void(VkCommandBuffer)>& record);

    // A command buffer from the context's pool (the caller submits it; free with free_commands).
    VkCommandBuffer allocate_commands();
    void free_commands(VkCommandBuffer commands);

private:
    void create_instance(const ContextOptions& options);
    void pick_device(const std::string& selector);
    void create_device(bool surface_support);
    void release();

    ValidationSink sink_;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memory_properties_{};
    DeviceInfo info_;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queue_family_ = 0;
    UniqueCommandPool command_pool_;
    UniqueFence submit_fence_;
    bool validation_enabled_ = false;
    bool float64_ = false;
};

}  // namespace s2d::gpu
