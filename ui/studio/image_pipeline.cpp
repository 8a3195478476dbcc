#include "ui/studio/image_pipeline.h"

#include <cstddef>
#include <stdexcept>

#include "engine/gpu/check.h"
#include "shaders/registry.h"

namespace s2d::studio {
namespace {

gpu::UniqueShaderModule module(VkDevice d, const char* name) {
    const shaders::Module* m = shaders::find(name);
    if (!m) throw std::logic_error(std::string("shader module ") + name + " is not embedded");
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = m->words.size_bytes();
    info.pCode = m->words.data();
    VkShaderModule sm = VK_NULL_HANDLE;
    S2D_VK_CHECK(vkCreateShaderModule(d, &info, nullptr, &sm));
    return gpu::UniqueShaderModule(d, sm);
}

}  // namespace

ImagePipeline::ImagePipeline(gpu::Context& context, const TextureSet& set, VkRenderPass render_pass) {
    VkDevice d = context.device();
    VkDescriptorSetLayout set_layout = set.layout();
    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, 4 * sizeof(float)};
    VkPipelineLayoutCreateInfo li{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    li.setLayoutCount = 1;
    li.pSetLayouts = &set_layout;
    li.pushConstantRangeCount = 1;
    li.pPushConstantRanges = &push;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    S2D_VK_CHECK(vkCreatePipelineLayout(d, &li, nullptr, &layout));
    layout_ = gpu::UniquePipelineLayout(d, layout);

    gpu::UniqueShaderModule vs = module(d, "studio_image.vert"), fs = module(d, "studio_image.frag");
    VkPipelineShaderStageCreateInfo stages[2]{{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}, {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = vs.get();
    stages[0].pName = "main";
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = fs.get();
    stages[1].pName = "main";
    VkVertexInputBindingDescription binding{0, sizeof(ImDrawVert), VK_VERTEX_INPUT_RATE_VERTEX};
    VkVertexInputAttributeDescription attributes[3] = {
        {0, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(ImDrawVert, pos)},
        {1, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(ImDrawVert, uv)},
        {2, 0, VK_FORMAT_R8G8B8A8_UNORM, offsetof(ImDrawVert, col)},
    };
    VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vi.vertexBindingDescriptionCount = 1;
    vi.pVertexBindingDescriptions = &binding;
    vi.vertexAttributeDescriptionCount = 3;
    vi.pVertexAttributeDescriptions = attributes;
    VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    vp.viewportCount = vp.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    rs.polygonMode = VK_POLYGON_MODE_FILL;
    rs.cullMode = VK_CULL_MODE_NONE;
    rs.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineColorBlendAttachmentState blend{};
    blend.blendEnable = VK_TRUE;
    blend.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
    blend.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blend.colorBlendOp = VK_BLEND_OP_ADD;
    blend.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    blend.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blend.alphaBlendOp = VK_BLEND_OP_ADD;
    blend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    cb.attachmentCount = 1;
    cb.pAttachments = &blend;
    VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    VkDynamicState dyn[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dy{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dy.dynamicStateCount = 2;
    dy.pDynamicStates = dyn;
    VkGraphicsPipelineCreateInfo pi{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    pi.stageCount = 2;
    pi.pStages = stages;
    pi.pVertexInputState = &vi;
    pi.pInputAssemblyState = &ia;
    pi.pViewportState = &vp;
    pi.pRasterizationState = &rs;
    pi.pMultisampleState = &ms;
    pi.pDepthStencilState = &ds;
    pi.pColorBlendState = &cb;
    pi.pDynamicState = &dy;
    pi.layout = layout;
    pi.renderPass = render_pass;
    VkPipeline p = VK_NULL_HANDLE;
    S2D_VK_CHECK(vkCreateGraphicsPipelines(d, VK_NULL_HANDLE, 1, &pi, nullptr, &p));
    pipeline_ = gpu::UniquePipeline(d, p);
}

void ImagePipeline::bind(const ImDrawList*, const ImDrawCmd* cmd) {
    auto* request = static_cast<BindRequest*>(cmd->UserCallbackData);
    ImagePipeline& self = *request->pipeline;
    VkDescriptorSet set = request->texture->descriptor_set();
    vkCmdBindPipeline(self.commands_, VK_PIPELINE_BIND_POINT_GRAPHICS, self.pipeline_.get());
    vkCmdBindDescriptorSets(self.commands_, VK_PIPELINE_BIND_POINT_GRAPHICS, self.layout_.get(), 0, 1, &set, 0, nullptr);
    // ImGui's transform: display rectangle to clip space.
    const ImDrawData* dd = ImGui::GetDrawData();
    float t[4] = {2.0f / dd->DisplaySize.x, 2.0f / dd->DisplaySize.y, 0.0f, 0.0f};
    t[2] = -1.0f - dd->DisplayPos.x * t[0];
    t[3] = -1.0f - dd->DisplayPos.y * t[1];
    vkCmdPushConstants(self.commands_, self.layout_.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof t, t);
}

void ImagePipeline::add(ImDrawList* list, Texture& texture, ImVec2 lo, ImVec2 hi) {
    // A callback's data must outlive ImGui::Render: one request per texture, kept here.
    std::unique_ptr<BindRequest>& request = requests_[&texture];
    if (!request) request = std::make_unique<BindRequest>(BindRequest{this, &texture});
    list->AddCallback(&ImagePipeline::bind, request.get());
    list->AddImage(texture.imgui_id(), lo, hi);
    list->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
}

void ImagePipeline::image(Texture& texture, ImVec2 size) {
    ImGui::Dummy(size);
    add(ImGui::GetWindowDrawList(), texture, ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
}

bool ImagePipeline::image_button(const char* id, Texture& texture, ImVec2 size) {
    bool clicked = ImGui::InvisibleButton(id, size);
    ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    add(ImGui::GetWindowDrawList(), texture, lo, hi);
    ImU32 frame = ImGui::IsItemHovered() ? IM_COL32(40, 110, 230, 255) : IM_COL32(190, 190, 200, 255);
    ImGui::GetWindowDrawList()->AddRect(lo, hi, frame, 0.0f, 0, ImGui::IsItemHovered() ? 3.0f : 1.0f);
    return clicked;
}

}  // namespace s2d::studio
