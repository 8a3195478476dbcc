#pragma once
// Descriptor sets for the compute kernels that need more than device addresses.
//
// Most of what a kernel reads goes through device addresses in push constants, but on lavapipe
// (Mesa 22.3) a load through a device address or a storage buffer is a loop over the lanes with
// a branch per lane. Two descriptor kinds are cheaper there, and the kernels use them where the
// cost shows (docs/architecture.md, "Buffers"):
// - a uniform buffer read at an offset the compiler can see is the same in every lane (a
//   constant or a push constant) is one scalar load and a broadcast: data all lanes read in
//   step, such as vocabulary centroids;
// - a uniform texel buffer fetch is a vector load per lane with no branches: per-lane data read
//   once, such as each invocation's feature.
#include <cstdint>
#include <span>
#include <vector>
#include <vulkan/vulkan.h>

#include "engine/gpu/buffer.h"
#include "engine/gpu/context.h"

namespace s2d::gpu {

// A set layout whose binding b has descriptor type types[b] (one descriptor each, seen by
// `stages`) and a pool for up to `max_sets` sets of it, all freed with this object.
class DescriptorSets {
public:
    DescriptorSets(Context& context, std::vector<VkDescriptorType> types, uint32_t max_sets,
                   VkShaderStageFlags stages = VK_SHADER_STAGE_COMPUTE_BIT);
    Context& context() const { return context_; }
    VkDescriptorSetLayout layout() const { return layout_.get(); }
    VkDescriptorSet allocate();

    // Points binding `binding` of `set` at a buffer range or a texel-buffer view. The set must
    // not be in use by a submission that has not finished.
    void write(VkDescriptorSet set, uint32_t binding, const VkDescriptorBufferInfo& range) const;
    void write(VkDescriptorSet set, uint32_t binding, VkBufferView view) const;
    void write(VkDescriptorSet set, uint32_t binding, const VkDescriptorImageInfo& image) const;

private:
    void write(VkDescriptorSet set, uint32_t binding, const VkDescriptorBufferInfo* range, const VkBufferView* view,
               const VkDescriptorImageInfo* image) const;

    Context& context_;
    std::vector<VkDescriptorType> types_;
    UniqueDescriptorSetLayout layout_;
    UniqueDescriptorPool pool_;
};

// A view of `buffer` as texels of `format`, from byte `offset`, `bytes` long.
UniqueBufferView create_texel_view(Context& context, const Buffer& buffer, VkFormat format, VkDeviceSize offset,
                                   VkDeviceSize bytes);

// Device limits the kernels size their chunks by.
struct DescriptorLimits {
    VkDeviceSize uniform_range;      // maxUniformBufferRange
    VkDeviceSize uniform_alignment;  // minUniformBufferOffsetAlignment
    uint32_t texel_elements;         // maxTexelBufferElements
    VkDeviceSize texel_alignment;    // minTexelBufferOffsetAlignment
};
DescriptorLimits descriptor_limits(const Context& context);

}  // namespace s2d::gpu
