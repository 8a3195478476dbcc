#pragma once
// Pictures the studio shows through Dear ImGui (the canvas, the design, the gallery's
// thumbnails): an RGBA image on the device, a persistently mapped staging buffer the CPU
// writes into, and a descriptor set laid out as ImGui's Vulkan backend expects (one combined
// image sampler for the fragment shader), so the set is the ImTextureID. Updates are recorded
// into the frame's command buffer before its render pass.
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/gpu/buffer.h"
#include "engine/gpu/context.h"
#include "engine/gpu/image.h"
#include "engine/gpu/handle.h"
#include "engine/gpu/descriptor_sets.h"
#include "engine/image/png.h"

namespace s2d::studio {

// A picture as the studio's image pipeline shows it: the descriptor set that samples it and the
// part of it to show (a tile of an atlas, or all of it).
struct ShownImage {
    VkDescriptorSet set = VK_NULL_HANDLE;
    float u0 = 0.0f, v0 = 0.0f, u1 = 1.0f, v1 = 1.0f;
};

// What every texture shares: the sampler, the set layout and a pool for their sets.
class TextureSet {
public:
    TextureSet(gpu::Context& context, uint32_t max_textures);
    gpu::Context& context() { return context_; }
    VkSampler sampler() const { return sampler_.get(); }
    VkDescriptorSetLayout layout() const { return sets_.layout(); }
    VkDescriptorSet allocate() { return sets_.allocate(); }
    // A set that samples `view` (in SHADER_READ_ONLY_OPTIMAL layout when drawn).
    VkDescriptorSet allocate_for(VkImageView view);

private:
    gpu::Context& context_;
    gpu::UniqueSampler sampler_;
    gpu::DescriptorSets sets_;  // one combined image sampler, fragment stage
};

class Texture {
public:
    Texture(TextureSet& set, int width, int height);
    int width() const { return width_; }
    int height() const { return height_; }
    VkDescriptorSet descriptor_set() const { return set_; }
    ShownImage shown() const { return {set_}; }
    // Copies an RGB or RGBA picture of the texture's size into the staging buffer.
    void update(const image::Image8& picture);
    // Direct access to the staging pixels (RGBA), for incremental drawing; call mark_dirty() after.
    uint8_t* pixels() { return static_cast<uint8_t*>(mapped_); }
    void mark_dirty() { dirty_ = true; }
    // Records the upload if the pixels changed since the last one.
    void record_upload(VkCommandBuffer commands);

private:
    gpu::Context& context_;
    int width_, height_;
    gpu::Image image_;
    gpu::Buffer staging_;
    void* mapped_ = nullptr;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    bool dirty_ = true;
    bool initialised_ = false;
};

}  // namespace s2d::studio
