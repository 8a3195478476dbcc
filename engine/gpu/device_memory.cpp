#include "engine/gpu/device_memory.h"

#include <atomic>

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
    S2D_VK_CHECK(vkAllocateMemory(device, &info, nullptr, &memory));
    ++live;
    return UniqueMemory(device, memory);
}

long live_device_allocations() { return live.load(); }

}  // namespace s2d::gpu
