#include "ui/studio/texture.h"

#include <cstring>
#include <stdexcept>

#include "engine/gpu/check.h"

namespace s2d::studio {

TextureSet::TextureSet(gpu::Context& context, uint32_t max_textures)
    : context_(context),
      sets_(context, {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, max_textures, VK_SHADER_STAGE_FRAGMENT_BIT) {
    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    si.magFilter = si.minFilter = VK_FILTER_LINEAR;
    si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    si.maxLod = 1.0f;
    VkSampler s = VK_NULL_HANDLE;
    S2D_VK_CHECK(vkCreateSampler(context.device(), &si, nullptr, &s));
    sampler_ = gpu::UniqueSampler(context.device(), s);
}

VkDescriptorSet TextureSet::allocate_for(VkImageView view) {
    VkDescriptorSet set = allocate();
    VkDescriptorImageInfo info{sampler(), view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = set;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w.pImageInfo = &info;
    vkUpdateDescriptorSets(context_.device(), 1, &w, 0, nullptr);
    return set;
}

Texture::Texture(TextureSet& set, int width, int height) : context_(set.context()), width_(width), height_(height) {
    gpu::ImageDesc desc;
    desc.format = VK_FORMAT_R8G8B8A8_UNORM;
    desc.width = uint32_t(width);
    desc.height = uint32_t(height);
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    desc.array_view = false;  // ImGui's and the studio's shaders sample a sampler2D
    image_ = gpu::Image(context_, desc);
    staging_ = gpu::Buffer(context_, VkDeviceSize(width) * height * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                           gpu::MemoryKind::Upload);
    mapped_ = staging_.mapped();
    std::memset(mapped_, 255, size_t(width) * height * 4);

    set_ = set.allocate_for(image_.view());
}

void Texture::update(const image::Image8& picture) {
    if (picture.width != width_ || picture.height != height_)
        throw std::invalid_argument("texture update of another size");
    uint8_t* dst = pixels();
    for (size_t i = 0; i < size_t(width_) * height_; ++i) {
        const uint8_t* s = picture.pixels.data() + i * size_t(picture.channels);
        dst[i * 4 + 0] = s[0];
        dst[i * 4 + 1] = picture.channels >= 3 ? s[1] : s[0];
        dst[i * 4 + 2] = picture.channels >= 3 ? s[2] : s[0];
        dst[i * 4 + 3] = 255;
    }
    dirty_ = true;
}

void Texture::record_upload(VkCommandBuffer commands) {
    if (!dirty_) return;
    VkImageMemoryBarrier to_dst{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    to_dst.srcAccessMask = initialised_ ? VK_ACCESS_SHADER_READ_BIT : 0;
    to_dst.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    to_dst.oldLayout = initialised_ ? VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL : VK_IMAGE_LAYOUT_UNDEFINED;
    to_dst.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    to_dst.srcQueueFamilyIndex = to_dst.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    to_dst.image = image_.handle();
    to_dst.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdPipelineBarrier(commands,
                         initialised_ ? VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT : VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 1, &to_dst);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {uint32_t(width_), uint32_t(height_), 1};
    vkCmdCopyBufferToImage(commands, staging_.handle(), image_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                           &region);
    VkImageMemoryBarrier to_read = to_dst;
    to_read.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    to_read.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
    to_read.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    to_read.newLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, 0, 0, nullptr,
                         0, nullptr, 1, &to_read);
    dirty_ = false;
    initialised_ = true;
}

}  // namespace s2d::studio
