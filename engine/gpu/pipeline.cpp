#include "engine/gpu/pipeline.h"

#include <string>
#include <vector>

#include "engine/gpu/check.h"
#include "shaders/registry.h"

namespace s2d::gpu {
namespace {

UniqueShaderModule create_module(Context& context, std::string_view name) {
    const shaders::Module* module = shaders::find(name);
    if (!module) throw std::runtime_error("no embedded shader module named '" + std::string(name) + "'");
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = module->words.size_bytes();
    info.pCode = module->words.data();
    VkShaderModule handle;
    S2D_VK_CHECK(vkCreateShaderModule(context.device(), &info, nullptr, &handle));
    return UniqueShaderModule(context.device(), handle);
}

UniquePipelineLayout create_layout(Context& context, uint32_t push_size,
                                   const std::vector<VkDescriptorSetLayout>& sets = {}) {
    VkPushConstantRange range{VK_SHADER_STAGE_ALL, 0, push_size};
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = uint32_t(sets.size());
    info.pSetLayouts = sets.data();
    info.pushConstantRangeCount = push_size ? 1 : 0;
    info.pPushConstantRanges = &range;
    VkPipelineLayout layout;
    S2D_VK_CHECK(vkCreatePipelineLayout(context.device(), &info, nullptr, &layout));
    return UniquePipelineLayout(context.device(), layout);
}

}  // namespace

Pipeline create_compute_pipeline(Context& context, std::string_view module_name, uint32_t push_size,
                                 const ComputeOptions& options) {
    Pipeline result;
    result.layout = create_layout(context, push_size, options.set_layouts);
    UniqueShaderModule module = create_module(context, module_name);
    std::vector<VkSpecializationMapEntry> entries;
    for (uint32_t i = 0; i < options.specialization.size(); ++i) entries.push_back({i, i * 4, 4});
    VkSpecializationInfo specialization{uint32_t(entries.size()), entries.data(), options.specialization.size() * 4,
                                        options.specialization.data()};
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module.get();
    info.stage.pName = "main";
    info.stage.pSpecializationInfo = entries.empty() ? nullptr : &specialization;
    info.layout = result.layout.get();
    VkPipeline pipeline;
    S2D_VK_CHECK(vkCreateComputePipelines(context.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    result.pipeline = UniquePipeline(context.device(), pipeline);
    return result;
}

Pipeline create_graphics_pipeline(Context& context, const GraphicsPipelineDesc& desc) {
    Pipeline result;
    result.layout = create_layout(context, desc.push_size, desc.set_layouts);

    std::vector<UniqueShaderModule> modules;
    std::vector<VkPipelineShaderStageCreateInfo> stages;
    auto add_stage = [&](std::string_view name, VkShaderStageFlagBits stage) {
        modules.push_back(create_module(context, name));
        VkPipelineShaderStageCreateInfo s{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
        s.stage = stage;
        s.module = modules.back().get();
        s.pName = "main";
        stages.push_back(s);
    };
    add_stage(desc.vertex_module, VK_SHADER_STAGE_VERTEX_BIT);
    if (!desc.fragment_module.empty()) add_stage(desc.fragment_module, VK_SHADER_STAGE_FRAGMENT_BIT);

    VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vertex_input.vertexBindingDescriptionCount = uint32_t(desc.vertex_bindings.size());
    vertex_input.pVertexBindingDescriptions = desc.vertex_bindings.data();
    vertex_input.vertexAttributeDescriptionCount = uint32_t(desc.vertex_attributes.size());
    vertex_input.pVertexAttributeDescriptions = desc.vertex_attributes.data();
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = desc.topology;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_NONE;
    raster.frontFace = desc.front_face;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = desc.samples;
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = desc.depth_test;
    depth.depthWriteEnable = desc.depth_write;
    depth.depthCompareOp = desc.depth_compare;
    VkPipelineColorBlendAttachmentState attachment{};
    attachment.colorWriteMask = desc.color_write ? (VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                                    VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT)
                                                 : 0;
    if (desc.blend) {
        attachment.blendEnable = VK_TRUE;
        attachment.srcColorBlendFactor = desc.straight_alpha ? VK_BLEND_FACTOR_SRC_ALPHA : VK_BLEND_FACTOR_ONE;
        attachment.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        attachment.colorBlendOp = VK_BLEND_OP_ADD;
        attachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
        attachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        attachment.alphaBlendOp = VK_BLEND_OP_ADD;
    }
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    bool has_color = desc.color_format != VK_FORMAT_UNDEFINED || desc.render_pass != VK_NULL_HANDLE;
    blend.attachmentCount = has_color ? 1 : 0;
    blend.pAttachments = &attachment;

    std::vector<VkDynamicState> dynamic_states = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    if (desc.dynamic_cull) dynamic_states.push_back(VK_DYNAMIC_STATE_CULL_MODE);
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = uint32_t(dynamic_states.size());
    dynamic.pDynamicStates = dynamic_states.data();

    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = has_color ? 1 : 0;
    rendering.pColorAttachmentFormats = &desc.color_format;
    rendering.depthAttachmentFormat = desc.depth_format;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
                                      desc.render_pass ? nullptr : &rendering};
    info.renderPass = desc.render_pass;
    info.stageCount = uint32_t(stages.size());
    info.pStages = stages.data();
    info.pVertexInputState = &vertex_input;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = result.layout.get();
    VkPipeline pipeline;
    S2D_VK_CHECK(vkCreateGraphicsPipelines(context.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    result.pipeline = UniquePipeline(context.device(), pipeline);
    return result;
}

}  // namespace s2d::gpu
