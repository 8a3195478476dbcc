#pragma once
// A 2D array image with its own memory and one view over all layers.
#include <vulkan/vulkan.h>

#include "engine/gpu/context.h"

namespace s2d::gpu {

struct ImageDesc {
    VkFormat format = VK_FORMAT_R8_UNORM;
    uint32_t width = 1;
    uint32_t height = 1;
    uint32_t layers = 1;
    VkImageUsageFlags usage = 0;
    bool array_view = true;  // the view is 2D_ARRAY (the contour targets); false: a plain 2D view (sampled pictures)
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;  // more: a multisampled attachment (anti-aliased pictures)
};

// A view of `layers` layers of `image` (the engine's images, and the studio's swapchain images).
UniqueImageView create_image_view(VkDevice device, VkImage image, VkFormat format, VkImageViewType type,
                                  VkImageAspectFlags aspect, uint32_t layers = 1);

class Image {
public:
    Image() = default;
    Image(Context& context, const ImageDesc& desc);
    Image(Image&&) noexcept = default;
    Image& operator=(Image&&) noexcept = default;

    VkImage handle() const { return image_.get(); }
    VkImageView view() const { return view_.get(); }
    const ImageDesc& desc() const { return desc_; }
    VkImageAspectFlags aspect() const;

private:
    ImageDesc desc_;
    UniqueImage image_;
    UniqueMemory memory_;
    UniqueImageView view_;
};

// A global memory barrier (synchronization2).
void memory_barrier(VkCommandBuffer commands, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                    VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access);

// Compute-shader storage writes made visible to later compute-shader reads of any kind
// (storage, uniform, texel) and writes: the barrier between two dependent dispatches.
void compute_to_compute_barrier(VkCommandBuffer commands);

// A layout transition of every layer of `image`.
void image_barrier(VkCommandBuffer commands, const Image& image, VkImageLayout old_layout, VkImageLayout new_layout,
                   VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage,
                   VkAccessFlags2 dst_access);

}  // namespace s2d::gpu
