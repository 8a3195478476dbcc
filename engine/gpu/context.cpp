#include "engine/gpu/context.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>

#include "engine/faults/injected_faults.h"
#include "engine/gpu/check.h"

namespace s2d::gpu {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL on_validation_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                     VkDebugUtilsMessageTypeFlagsEXT,
                                                     const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* sink = static_cast<ValidationSink*>(user);
    bool is_error = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
    sink->add({is_error, data && data->pMessage ? data->pMessage : "(no text)"});
    return VK_FALSE;
}

std::string device_type_name(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
        default: return "other";
    }
}

int device_type_rank(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
        default: return 0;
    }
}

std::string lowercase(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

bool find_queue_family(VkPhysicalDevice device, uint32_t& family) {
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    for (uint32_t i = 0; i < count; ++i) {
        VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        if ((families[i].queueFlags & need) == need && families[i].timestampValidBits > 0) {
            family = i;
            return true;
        }
    }
    return false;
}

// What s2d needs of a device, or "" when it has everything.
std::string missing_requirement(VkPhysicalDevice device) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(device, &props);
    if (props.apiVersion < VK_API_VERSION_1_3) return "Vulkan 1.3";
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &f13};
    VkPhysicalDeviceFeatures2 f{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f12};
    vkGetPhysicalDeviceFeatures2(device, &f);
    if (!f.features.shaderInt64) return "shaderInt64";
    if (!f12.bufferDeviceAddress) return "bufferDeviceAddress";
    if (!f12.shaderOutputLayer) return "shaderOutputLayer";
    if (!f13.dynamicRendering) return "dynamicRendering";
    if (!f13.synchronization2) return "synchronization2";
    uint32_t family;
    if (!find_queue_family(device, family)) return "a graphics+compute queue with timestamps";
    return "";
}

VkInstance create_bare_instance(const std::vector<const char*>& layers, const std::vector<const char*>& extensions,
                                const void* next) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "s2d";
    app.pEngineName = "s2d";
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, next};
    info.pApplicationInfo = &app;
    info.enabledLayerCount = uint32_t(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VkInstance instance = VK_NULL_HANDLE;
    VkResult r = vkCreateInstance(&info, nullptr, &instance);
    if (r == VK_ERROR_INCOMPATIBLE_DRIVER)
        throw NoDeviceError(
            "no Vulkan driver found (vkCreateInstance returned VK_ERROR_INCOMPATIBLE_DRIVER); "
            "install one, for example Mesa's lavapipe: apt-get install mesa-vulkan-drivers");
    if (r == VK_ERROR_LAYER_NOT_PRESENT)
        throw NoDeviceError("the Vulkan validation layer is not installed: apt-get install vulkan-validationlayers");
    S2D_VK_CHECK(r);
    return instance;
}

std::vector<VkPhysicalDevice> enumerate(VkInstance instance) {
    uint32_t count = 0;
    S2D_VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    S2D_VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
    return devices;
}

DeviceInfo describe(VkPhysicalDevice device, uint32_t index) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(device, &props);
    DeviceInfo info;
    info.index = index;
    info.name = props.deviceName;
    info.type = device_type_name(props.deviceType);
    info.api_version = props.apiVersion;
    info.unusable_reason = missing_requirement(device);
    info.usable = info.unusable_reason.empty();
    return info;
}

std::string describe_all(const std::vector<DeviceInfo>& infos) {
    std::string s;
    for (const DeviceInfo& d : infos) {
        s += "\n  " + std::to_string(d.index) + ": " + d.name + " (" + d.type + ")";
        if (!d.usable) s += " - unusable, lacks " + d.unusable_reason;
    }
    return s;
}

}  // namespace

std::vector<DeviceInfo> list_devices() {
    VkInstance instance = create_bare_instance({}, {}, nullptr);
    std::vector<DeviceInfo> infos;
    try {
        std::vector<VkPhysicalDevice> devices = enumerate(instance);
        for (uint32_t i = 0; i < devices.size(); ++i) infos.push_back(describe(devices[i], i));
    } catch (...) {
        vkDestroyInstance(instance, nullptr);
        throw;
    }
    vkDestroyInstance(instance, nullptr);
    return infos;
}

Context::Context(const ContextOptions& options) {
    try {
        create_instance(options);
        pick_device(options.device_selector);
        create_device(options.surface_support);
    } catch (...) {
        release();
        throw;
    }
}

Context::~Context() { release(); }

void Context::release() {
    submit_fence_ = {};
    command_pool_ = {};
    if (device_ != VK_NULL_HANDLE) {
        vkDestroyDevice(device_, nullptr);
        device_ = VK_NULL_HANDLE;
    }
    if (messenger_ != VK_NULL_HANDLE) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
        messenger_ = VK_NULL_HANDLE;
    }
    if (instance_ != VK_NULL_HANDLE) {
        vkDestroyInstance(instance_, nullptr);
        instance_ = VK_NULL_HANDLE;
    }
}

void Context::create_instance(const ContextOptions& options) {
    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    if (options.validation) {
        uint32_t count = 0;
        vkEnumerateInstanceLayerProperties(&count, nullptr);
        std::vector<VkLayerProperties> available(count);
        vkEnumerateInstanceLayerProperties(&count, available.data());
        bool found = std::any_of(available.begin(), available.end(), [](const VkLayerProperties& l) {
            return std::strcmp(l.layerName, kValidationLayer) == 0;
        });
        if (!found)
            throw NoDeviceError("validation was requested but " + std::string(kValidationLayer) +
                                " is not installed: apt-get install vulkan-validationlayers");
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    if (options.surface_support && !options.surface_extensions.empty()) {
        for (const std::string& e : options.surface_extensions) extensions.push_back(e.c_str());
    } else if (options.surface_support) {
        extensions.push_back("VK_KHR_surface");
        extensions.push_back("VK_KHR_xcb_surface");
        extensions.push_back("VK_KHR_xlib_surface");
        extensions.push_back("VK_KHR_wayland_surface");
    }

    VkDebugUtilsMessengerCreateInfoEXT messenger_info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messenger_info.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                 VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                 VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messenger_info.pfnUserCallback = on_validation_message;
    messenger_info.pUserData = &sink_;

    // Synchronization validation catches missing barriers between passes, which core
    // validation does not.
    VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT, &messenger_info};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = enables;

    instance_ = create_bare_instance(layers, extensions, options.validation ? &features : nullptr);
    validation_enabled_ = options.validation;
    if (options.validation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        if (!create) throw NoDeviceError("the validation layer offers no VK_EXT_debug_utils");
        S2D_VK_CHECK(create(instance_, &messenger_info, nullptr, &messenger_));
    }
}

void Context::pick_device(const std::string& selector) {
    std::vector<VkPhysicalDevice> devices = enumerate(instance_);
    if (devices.empty())
        throw NoDeviceError(
            "no Vulkan device found; install a driver, for example Mesa's lavapipe: "
            "apt-get install mesa-vulkan-drivers");
    std::vector<DeviceInfo> infos;
    for (uint32_t i = 0; i < devices.size(); ++i) infos.push_back(describe(devices[i], i));

    int chosen = -1;
    if (!selector.empty()) {
        uint32_t index = 0;
        auto [end, ec] = std::from_chars(selector.data(), selector.data() + selector.size(), index);
        if (ec == std::errc() && end == selector.data() + selector.size()) {
            if (index >= devices.size())
                throw NoDeviceError("Vulkan device index " + selector +
                                    " is out of range; devices:" + describe_all(infos));
            chosen = int(index);
        } else {
            for (const DeviceInfo& d : infos)
                if (lowercase(d.name).find(lowercase(selector)) != std::string::npos) {
                    chosen = int(d.index);
                    break;
                }
            if (chosen < 0)
                throw NoDeviceError("no Vulkan device matches '" + selector + "'; devices:" + describe_all(infos));
        }
        if (!infos[size_t(chosen)].usable)
            throw NoDeviceError("Vulkan device '" + infos[size_t(chosen)].name + "' lacks " +
                                infos[size_t(chosen)].unusable_reason);
    } else {
        int best_rank = -1;
        for (uint32_t i = 0; i < devices.size(); ++i) {
            if (!infos[i].usable) continue;
            VkPhysicalDeviceProperties props;
            vkGetPhysicalDeviceProperties(devices[i], &props);
            int rank = device_type_rank(props.deviceType);
            if (rank > best_rank) {
                best_rank = rank;
                chosen = int(i);
            }
        }
        if (chosen < 0) throw NoDeviceError("no usable Vulkan device; devices:" + describe_all(infos));
    }
    physical_device_ = devices[size_t(chosen)];
    info_ = infos[size_t(chosen)];
    vkGetPhysicalDeviceProperties(physical_device_, &properties_);
    vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_properties_);
    find_queue_family(physical_device_, queue_family_);
}

void Context::create_device(bool surface_support) {
    float priority = 1.0f;
    VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue_info.queueFamilyIndex = queue_family_;
    queue_info.queueCount = 1;
    queue_info.pQueuePriorities = &priority;

    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    f13.dynamicRendering = VK_TRUE;
    f13.synchronization2 = VK_TRUE;
    VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &f13};
    f12.bufferDeviceAddress = VK_TRUE;
    f12.shaderOutputLayer = VK_TRUE;
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f12};
    features.features.shaderInt64 = VK_TRUE;  // 64-bit buffer addresses in push constants
    // Optional: the histogram scorer accumulates in double, as the CPU index does.
    VkPhysicalDeviceFeatures available;
    vkGetPhysicalDeviceFeatures(physical_device_, &available);
    float64_ = available.shaderFloat64 == VK_TRUE;
    features.features.shaderFloat64 = float64_ ? VK_TRUE : VK_FALSE;

    std::vector<const char*> extensions;
    if (surface_support) extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);

    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue_info;
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    S2D_VK_CHECK(vkCreateDevice(physical_device_, &info, nullptr, &device_));
    vkGetDeviceQueue(device_, queue_family_, 0, &queue_);

    VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool_info.queueFamilyIndex = queue_family_;
    VkCommandPool pool;
    S2D_VK_CHECK(vkCreateCommandPool(device_, &pool_info, nullptr, &pool));
    command_pool_ = UniqueCommandPool(device_, pool);

    VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence;
    S2D_VK_CHECK(vkCreateFence(device_, &fence_info, nullptr, &fence));
    submit_fence_ = UniqueFence(device_, fence);
}

uint32_t Context::find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                                   VkMemoryPropertyFlags preferred) const {
    int fallback = -1;
    for (uint32_t i = 0; i < memory_properties_.memoryTypeCount; ++i) {
        if (!(type_bits & (1u << i))) continue;
        VkMemoryPropertyFlags flags = memory_properties_.memoryTypes[i].propertyFlags;
        if ((flags & required) != required) continue;
        if ((flags & preferred) == preferred) return i;
        if (fallback < 0) fallback = int(i);
    }
    if (fallback < 0)
        throw VulkanError(VK_ERROR_FEATURE_NOT_PRESENT, "no Vulkan memory type has the required properties");
    return uint32_t(fallback);
}

VkCommandBuffer Context::allocate_commands() {
    VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    info.commandPool = command_pool_.get();
    info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    info.commandBufferCount = 1;
    VkCommandBuffer commands;
    S2D_VK_CHECK(vkAllocateCommandBuffers(device_, &info, &commands));
    return commands;
}

void Context::free_commands(VkCommandBuffer commands) {
    vkFreeCommandBuffers(device_, command_pool_.get(), 1, &commands);
}

void Context::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) {
    VkCommandBuffer commands = allocate_commands();
    try {
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        S2D_VK_CHECK(vkBeginCommandBuffer(commands, &begin));
        record(commands);
        S2D_VK_CHECK(vkEndCommandBuffer(commands));
        VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        submit.commandBufferCount = 1;
        submit.pCommandBuffers = &commands;
        VkFence fence = submit_fence_.get();
        S2D_VK_CHECK(vkResetFences(device_, 1, &fence));
        // Tests: S2D_INJECT_FAULT=vk-device-lost:N loses the device at the N-th submission.
        const VkResult submitted =
            faults::fail_now("vk-device-lost") ? VK_ERROR_DEVICE_LOST : vkQueueSubmit(queue_, 1, &submit, fence);
        if (submitted != VK_SUCCESS) throw_vulkan_error(submitted, "vkQueueSubmit", __FILE__, __LINE__);
        S2D_VK_CHECK(vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX));
    } catch (...) {
        free_commands(commands);
        throw;
    }
    free_commands(commands);
}

}  // namespace s2d::gpu
