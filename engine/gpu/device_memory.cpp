#include "engine/gpu/device_memory.h"

#include <atomic>

#include "engine/faults/injected_faults.h"
#include "engine/gpu/check.h"

namespace s2d::gpu {
namespace {

std::atomic<long> live{0};

}  // namespace

void free_device_memory(VkDevice device, VkDeviceMemory memory, const VkAllocationCallbacks* callbacks) {
    vkFreeMemory(device, memory, callbacks);
    --live;
}

UniqueMemory allocate_device_memory(VkDevice device, const VkMemoryAllocateInfo& info) {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    // Tests: S2D_INJECT_FAULT=vk-out-of-memory:N fails the N-th allocation as a full device would.
    const VkResult allocated = faults::fail_now("vk-out-of-memory") ? VK_ERROR_OUT_OF_DEVICE_MEMORY
                                                                    : vkAllocateMemory(device, &info, nullptr, &memory);
    if (allocated != VK_SUCCESS) throw_vulkan_error(allocated, "vkAllocateMemory", __FILE__, __LINE__);
    ++live;
    return UniqueMemory(device, memory);
}

long live_device_allocations() { return live.load(); }

}  // namespace s2d::gpu
