#include "ui/studio/image_pipeline.h"

#include <cstddef>
#include <stdexcept>

#include "engine/gpu/check.h"
#include "engine/gpu/pipeline.h"

namespace s2d::studio {

ImagePipeline::ImagePipeline(gpu::Context& context, const TextureSet& set, VkRenderPass render_pass) {
    gpu::GraphicsPipelineDesc desc;
    desc.vertex_module = "studio_image.vert";
    desc.fragment_module = "studio_image.frag";
    desc.blend = true;
    desc.straight_alpha = true;  // ImGui's vertex colours are not premultiplied
    desc.push_size = 4 * sizeof(float);
    desc.vertex_bindings = {{0, sizeof(ImDrawVert), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertex_attributes = {
        {0, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(ImDrawVert, pos)},
        {1, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(ImDrawVert, uv)},
        {2, 0, VK_FORMAT_R8G8B8A8_UNORM, offsetof(ImDrawVert, col)},
    };
    desc.set_layouts = {set.layout()};
    desc.render_pass = render_pass;
    gpu::Pipeline p = gpu::create_graphics_pipeline(context, desc);
    layout_ = std::move(p.layout);
    pipeline_ = std::move(p.pipeline);
}

void ImagePipeline::bind(const ImDrawList*, const ImDrawCmd* cmd) {
    auto* request = static_cast<BindRequest*>(cmd->UserCallbackData);
    ImagePipeline& self = *request->pipeline;
    VkDescriptorSet set = request->set;
    vkCmdBindPipeline(self.commands_, VK_PIPELINE_BIND_POINT_GRAPHICS, self.pipeline_.get());
    vkCmdBindDescriptorSets(self.commands_, VK_PIPELINE_BIND_POINT_GRAPHICS, self.layout_.get(), 0, 1, &set, 0,
                            nullptr);
    // ImGui's transform: display rectangle to clip space.
    const ImDrawData* dd = ImGui::GetDrawData();
    float t[4] = {2.0f / dd->DisplaySize.x, 2.0f / dd->DisplaySize.y, 0.0f, 0.0f};
    t[2] = -1.0f - dd->DisplayPos.x * t[0];
    t[3] = -1.0f - dd->DisplayPos.y * t[1];
    vkCmdPushConstants(self.commands_, self.layout_.get(), VK_SHADER_STAGE_ALL, 0, sizeof t, t);
}

void ImagePipeline::add(ImDrawList* list, const ShownImage& picture, ImVec2 lo, ImVec2 hi) {
    // A callback's data must outlive ImGui::Render: one request per picture, kept here.
    std::unique_ptr<BindRequest>& request = requests_[picture.set];
    if (!request) request = std::make_unique<BindRequest>(BindRequest{this, picture.set});
    list->AddCallback(&ImagePipeline::bind, request.get());
    list->AddImage(reinterpret_cast<ImTextureID>(picture.set), lo, hi, {picture.u0, picture.v0},
                   {picture.u1, picture.v1});
    list->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
}

void ImagePipeline::image(const ShownImage& picture, ImVec2 size) {
    ImGui::Dummy(size);
    add(ImGui::GetWindowDrawList(), picture, ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
}

bool ImagePipeline::image_button(const char* id, const ShownImage& picture, ImVec2 size) {
    bool clicked = ImGui::InvisibleButton(id, size);
    ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    add(ImGui::GetWindowDrawList(), picture, lo, hi);
    ImU32 frame = ImGui::IsItemHovered() ? IM_COL32(40, 110, 230, 255) : IM_COL32(190, 190, 200, 255);
    ImGui::GetWindowDrawList()->AddRect(lo, hi, frame, 0.0f, 0, ImGui::IsItemHovered() ? 3.0f : 1.0f);
    return clicked;
}

}  // namespace s2d::studio
