#pragma once
// Drawing the studio's textures inside Dear ImGui (see shaders/studio_image.vert.glsl): a
// graphics pipeline with ImGui's vertex layout that samples a picture's own descriptor set,
// switched to by a draw-list callback just before a picture's quad and switched back (ImGui's
// ImDrawCallback_ResetRenderState) right after it.
#include <map>
#include <memory>

#include <imgui.h>

#include "ui/studio/texture.h"

namespace s2d::studio {

using UniquePipelineLayout = gpu::UniquePipelineLayout;

class ImagePipeline {
public:
    ImagePipeline(gpu::Context& context, const TextureSet& set, VkRenderPass render_pass);
    // Call with the frame's command buffer before ImGui_ImplVulkan_RenderDrawData.
    void begin_frame(VkCommandBuffer commands) { commands_ = commands; }
    // ImGui::Image / ImGui::ImageButton equivalents that show `picture`.
    void image(const ShownImage& picture, ImVec2 size);
    bool image_button(const char* id, const ShownImage& picture, ImVec2 size);

private:
    struct BindRequest {
        ImagePipeline* pipeline;
        VkDescriptorSet set;
    };
    static void bind(const ImDrawList* list, const ImDrawCmd* cmd);
    void add(ImDrawList* list, const ShownImage& picture, ImVec2 lo, ImVec2 hi);

    gpu::UniquePipelineLayout layout_;
    gpu::UniquePipeline pipeline_;
    VkCommandBuffer commands_ = VK_NULL_HANDLE;
    std::map<VkDescriptorSet, std::unique_ptr<BindRequest>> requests_;
};

}  // namespace s2d::studio
