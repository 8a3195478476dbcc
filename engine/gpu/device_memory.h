#pragma once
// Every block of device memory the engine allocates goes through here, so the count of blocks
// alive is known: a long session (the studio's soak test) must end with as many as it began
// with. (Dear ImGui's Vulkan backend allocates its own few and is not counted.)
#include <vulkan/vulkan.h>

#include "engine/gpu/handle.h"

namespace s2d::gpu {

// vkAllocateMemory, counted; throws as S2D_VK_CHECK does.
UniqueMemory allocate_device_memory(VkDevice device, const VkMemoryAllocateInfo& info);

// The blocks allocated and not yet freed, in this process.
long live_device_allocations();

}  // namespace s2d::gpu
