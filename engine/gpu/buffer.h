#pragma once
// A VkBuffer with its own memory and a device address; host-visible kinds stay mapped.
#include <span>
#include <vulkan/vulkan.h>

#include "engine/gpu/context.h"

namespace s2d::gpu {

enum class MemoryKind {
    DeviceLocal,  // fastest for the GPU; not mapped
    Upload,       // host-visible and coherent, written by the CPU, read by shaders
    Readback,     // host-visible, cached where possible, read by the CPU after a copy
};

class Buffer {
public:
    Buffer() = default;
    // `usage` gets storage, transfer and device-address bits added.
    Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryKind kind);
    Buffer(Buffer&&) noexcept = default;
    Buffer& operator=(Buffer&&) noexcept = default;
    ~Buffer();

    VkBuffer handle() const { return buffer_.get(); }
    VkDeviceAddress address() const { return address_; }
    VkDeviceSize size() const { return size_; }
    void* mapped() const { return mapped_; }

    template <typename T>
    std::span<T> as() const {
        return {static_cast<T*>(mapped_), size_t(size_ / sizeof(T))};
    }
    // Makes device writes visible to the host for non-coherent memory (a no-op otherwise).
    void invalidate() const;

private:
    VkDevice device_ = VK_NULL_HANDLE;
    UniqueBuffer buffer_;
    UniqueMemory memory_;
    VkDeviceSize size_ = 0;
    VkDeviceAddress address_ = 0;
    void* mapped_ = nullptr;
    bool coherent_ = true;
};

}  // namespace s2d::gpu
