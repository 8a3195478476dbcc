#pragma once
// Compute and graphics pipelines built from embedded SPIR-V modules (shaders/registry.h).
// Shaders reach their buffers through device addresses in push constants; a compute kernel
// that reads data where lavapipe makes device addresses slow takes it from descriptor sets
// (engine/gpu/descriptor_sets.h). (The studio's picture pipeline adds a vertex layout and one
// sampled image set, and draws in a classic render pass.)
#include <string_view>
#include <vector>
#include <vulkan/vulkan.h>

#include "engine/gpu/context.h"

namespace s2d::gpu {

struct Pipeline {
    UniquePipelineLayout layout;
    UniquePipeline pipeline;
};

struct ComputeOptions {
    std::vector<VkDescriptorSetLayout> set_layouts;
    // Specialization constant i (layout(constant_id = i)) gets specialization[i]: sizes the
    // driver should compile in, so loops over them unroll without per-lane masks.
    std::vector<uint32_t> specialization;
};

// `module` is a shaders/ file name without ".glsl", e.g. "contour_perview.comp".
Pipeline create_compute_pipeline(Context& context, std::string_view module, uint32_t push_size,
                                 const ComputeOptions& options = {});

struct GraphicsPipelineDesc {
    std::string_view vertex_module;
    std::string_view fragment_module;  // may be empty for depth-only passes
    VkFormat color_format = VK_FORMAT_UNDEFINED;
    VkFormat depth_format = VK_FORMAT_UNDEFINED;
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    bool color_write = true;
    bool depth_test = false;
    bool depth_write = false;
    VkCompareOp depth_compare = VK_COMPARE_OP_LESS;
    bool blend = false;           // premultiplied-alpha blending of the colour output
    bool straight_alpha = false;  // with blend: the source is not premultiplied
    bool dynamic_cull = false;    // cull mode set with vkCmdSetCullMode; otherwise none
    VkFrontFace front_face = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;  // the attachments' sample count
    uint32_t push_size = 0;
    std::vector<VkVertexInputBindingDescription> vertex_bindings;  // none: vertices from buffers by address
    std::vector<VkVertexInputAttributeDescription> vertex_attributes;
    std::vector<VkDescriptorSetLayout> set_layouts;
    VkRenderPass render_pass =
        VK_NULL_HANDLE;  // set: draws in this render pass's subpass 0 instead of dynamic rendering
};

// A pipeline for dynamic rendering (or desc.render_pass); viewport and scissor are dynamic state.
Pipeline create_graphics_pipeline(Context& context, const GraphicsPipelineDesc& desc);

}  // namespace s2d::gpu
