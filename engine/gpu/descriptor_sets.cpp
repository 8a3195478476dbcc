#include "engine/gpu/descriptor_sets.h"

#include <map>
#include <stdexcept>

#include "engine/gpu/check.h"

namespace s2d::gpu {

DescriptorSets::DescriptorSets(Context& context, std::vector<VkDescriptorType> types, uint32_t max_sets,
                               VkShaderStageFlags stages)
    : context_(context), types_(std::move(types)) {
    std::vector<VkDescriptorSetLayoutBinding> list(types_.size());
    std::map<VkDescriptorType, uint32_t> per_type;
    for (uint32_t b = 0; b < types_.size(); ++b) {
        list[b].binding = b;
        list[b].descriptorType = types_[b];
        list[b].descriptorCount = 1;
        list[b].stageFlags = stages;
        per_type[types_[b]] += max_sets;
    }
    VkDescriptorSetLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    layout_info.bindingCount = uint32_t(list.size());
    layout_info.pBindings = list.data();
    VkDescriptorSetLayout layout;
    S2D_VK_CHECK(vkCreateDescriptorSetLayout(context.device(), &layout_info, nullptr, &layout));
    layout_ = UniqueDescriptorSetLayout(context.device(), layout);

    std::vector<VkDescriptorPoolSize> sizes;
    for (auto [type, count] : per_type) sizes.push_back({type, count});
    VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool_info.maxSets = max_sets;
    pool_info.poolSizeCount = uint32_t(sizes.size());
    pool_info.pPoolSizes = sizes.data();
    VkDescriptorPool pool;
    S2D_VK_CHECK(vkCreateDescriptorPool(context.device(), &pool_info, nullptr, &pool));
    pool_ = UniqueDescriptorPool(context.device(), pool);
}

VkDescriptorSet DescriptorSets::allocate() {
    VkDescriptorSetLayout layout = layout_.get();
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorPool = pool_.get();
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout;
    VkDescriptorSet set;
    S2D_VK_CHECK(vkAllocateDescriptorSets(context_.device(), &info, &set));
    return set;
}

void DescriptorSets::write(VkDescriptorSet set, uint32_t binding, const VkDescriptorBufferInfo& range) const {
    write(set, binding, &range, nullptr, nullptr);
}

void DescriptorSets::write(VkDescriptorSet set, uint32_t binding, VkBufferView view) const {
    write(set, binding, nullptr, &view, nullptr);
}

void DescriptorSets::write(VkDescriptorSet set, uint32_t binding, const VkDescriptorImageInfo& image) const {
    write(set, binding, nullptr, nullptr, &image);
}

void DescriptorSets::write(VkDescriptorSet set, uint32_t binding, const VkDescriptorBufferInfo* range,
                           const VkBufferView* view, const VkDescriptorImageInfo* image) const {
    if (binding >= types_.size()) throw std::invalid_argument("descriptor binding out of range");
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set;
    write.dstBinding = binding;
    write.descriptorCount = 1;
    write.descriptorType = types_[binding];
    write.pBufferInfo = range;
    write.pTexelBufferView = view;
    write.pImageInfo = image;
    vkUpdateDescriptorSets(context_.device(), 1, &write, 0, nullptr);
}

UniqueBufferView create_texel_view(Context& context, const Buffer& buffer, VkFormat format, VkDeviceSize offset,
                                   VkDeviceSize bytes) {
    VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
    info.buffer = buffer.handle();
    info.format = format;
    info.offset = offset;
    info.range = bytes;
    VkBufferView view;
    S2D_VK_CHECK(vkCreateBufferView(context.device(), &info, nullptr, &view));
    return UniqueBufferView(context.device(), view);
}

DescriptorLimits descriptor_limits(const Context& context) {
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(context.physical_device(), &properties);
    const VkPhysicalDeviceLimits& l = properties.limits;
    return {l.maxUniformBufferRange, l.minUniformBufferOffsetAlignment, l.maxTexelBufferElements,
            l.minTexelBufferOffsetAlignment};
}

}  // namespace s2d::gpu
