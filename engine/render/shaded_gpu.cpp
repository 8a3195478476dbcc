#include "engine/render/shaded_gpu.h"

#include <algorithm>
#include <cstring>

#include "engine/gpu/check.h"
#include "engine/gpu/offscreen.h"
#include "shaders/shared/shaded_push.h"

namespace s2d::render {
namespace {

constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
static_assert(sizeof(gpu_layout::ShadedPush) == 96, "shaders/shared/shaded_push.h: six vec4");

// shaders/shared/outline_edge.h's push constants.
struct OutlinePush {
    glm::vec4 color_step;
    glm::ivec4 tile;
};

gpu_layout::ShadedPush push_for(const ShadedPicture& p) {
    gpu_layout::ShadedPush push;
    push.centre_radius = glm::vec4(p.centre, p.radius);
    push.right = glm::vec4(p.view.right, 0.0f);
    push.up = glm::vec4(p.view.up, 0.0f);
    push.toward = glm::vec4(p.view.toward_camera, 0.0f);
    push.light = glm::vec4(glm::normalize(p.view.toward_camera + 0.5f * p.view.up - 0.4f * p.view.right),
                           0.0f);  // as shaded_cpu
    return push;
}

}  // namespace

ShadedTarget::ShadedTarget(gpu::Context& context, int tile, int columns, int rows, VkSampleCountFlagBits samples)
    : tile_(tile), columns_(columns), rows_(rows), samples_(samples) {
    if (tile < 1 || columns < 1 || rows < 1)
        throw std::invalid_argument("a picture needs a size of at least one pixel");
    const uint32_t w = width(), h = height();
    constexpr VkImageUsageFlags kPicture =
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    if (samples == VK_SAMPLE_COUNT_1_BIT) {
        color_ = gpu::Image(context, {kColorFormat, w, h, 1, kPicture, false});
    } else {
        color_ = gpu::Image(context, {kColorFormat, w, h, 1, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, false, samples});
        resolved_ = gpu::Image(context, {kColorFormat, w, h, 1, kPicture, false});
    }
    depth_ =
        gpu::Image(context, {kDepthFormat, w, h, 1,
                             VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT, false, samples});
    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};  // texelFetch only: the filter is unused
    si.magFilter = si.minFilter = VK_FILTER_NEAREST;
    si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VkSampler sampler = VK_NULL_HANDLE;
    S2D_VK_CHECK(vkCreateSampler(context.device(), &si, nullptr, &sampler));
    sampler_ = gpu::UniqueSampler(context.device(), sampler);
    depth_sets_ = std::make_unique<gpu::DescriptorSets>(context, std::vector{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                                                        1, VK_SHADER_STAGE_FRAGMENT_BIT);
    depth_set_ = depth_sets_->allocate();
    depth_sets_->write(depth_set_, 0,
                       VkDescriptorImageInfo{sampler_.get(), depth_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
}

ShadedRendererGpu::ShadedRendererGpu(gpu::Context& context, VkSampleCountFlagBits samples)
    : context_(context),
      samples_(samples),
      outline_layout_(context, {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, 1, VK_SHADER_STAGE_FRAGMENT_BIT),
      meshes_(context) {
    gpu::GraphicsPipelineDesc d;
    d.vertex_module = "shaded_mesh.vert";
    d.fragment_module = "shaded_mesh.frag";
    d.color_format = kColorFormat;
    d.depth_format = kDepthFormat;
    d.depth_test = true;
    d.depth_write = true;
    d.depth_compare = VK_COMPARE_OP_LESS;
    d.samples = samples;
    d.push_size = sizeof(gpu_layout::ShadedPush);
    d.vertex_bindings = {{0, DeviceMeshes::kFloatsPerCorner * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX}};
    d.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                           {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 3 * sizeof(float)}};
    pipeline_ = gpu::create_graphics_pipeline(context_, d);

    gpu::GraphicsPipelineDesc o;
    o.vertex_module = "shaded_outline.vert";
    o.fragment_module = samples == VK_SAMPLE_COUNT_1_BIT ? "shaded_outline.frag" : "shaded_outline_ms.frag";
    o.color_format = kColorFormat;
    o.blend = true;
    o.straight_alpha = true;
    o.push_size = sizeof(OutlinePush);
    o.set_layouts = {outline_layout_.layout()};
    outline_pipeline_ = gpu::create_graphics_pipeline(context_, o);
}

void ShadedRendererGpu::record(VkCommandBuffer cmd, ShadedTarget& target, const std::vector<ShadedPicture>& pictures,
                               ShadedUse use) {
    if (target.samples() != samples_)
        throw std::invalid_argument("a shaded target's sample count differs from its renderer's");
    if (pictures.size() > size_t(target.columns()) * size_t(target.rows()))
        throw std::invalid_argument("more shaded pictures than the target has tiles");
    std::vector<const geometry::Mesh*> all;
    for (const ShadedPicture& p : pictures)
        for (const ColoredMesh& m : p.meshes) all.push_back(m.mesh);
    const std::vector<DeviceMesh> device = meshes_.acquire(all);

    const bool resolving = samples_ != VK_SAMPLE_COUNT_1_BIT;
    gpu::begin_offscreen_rendering(cmd, {&target.color_,
                                         &target.depth_,
                                         resolving ? &target.resolved_ : nullptr,
                                         {{1.0f, 1.0f, 1.0f, 1.0f}},
                                         target.width(),
                                         target.height(),
                                         1});
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.pipeline.get());
    size_t next = 0;
    for (size_t i = 0; i < pictures.size(); ++i) {
        const int tile = target.tile();
        const VkRect2D rect{
            {int32_t(i % size_t(target.columns())) * tile, int32_t(i / size_t(target.columns())) * tile},
            {uint32_t(tile), uint32_t(tile)}};
        const VkViewport viewport{float(rect.offset.x), float(rect.offset.y), float(tile), float(tile), 0.0f, 1.0f};
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &rect);
        gpu_layout::ShadedPush push = push_for(pictures[i]);
        for (const ColoredMesh& m : pictures[i].meshes) {
            const DeviceMesh& dm = device[next++];
            if (dm.corners == 0) continue;
            push.color = glm::vec4(m.color, 1.0f);
            vkCmdPushConstants(cmd, pipeline_.layout.get(), VK_SHADER_STAGE_ALL, 0, sizeof push, &push);
            const VkDeviceSize offset = 0;
            vkCmdBindVertexBuffers(cmd, 0, 1, &dm.buffer, &offset);
            vkCmdDraw(cmd, dm.corners, 1, 0, 0);
        }
    }
    vkCmdEndRendering(cmd);
    if (std::any_of(pictures.begin(), pictures.end(), [](const ShadedPicture& p) { return p.outlines; }))
        record_outlines(cmd, target, pictures);
    const bool sampled = use == ShadedUse::Sampled;
    gpu::image_barrier(cmd, target.picture(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       sampled ? VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL : VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                       VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                       sampled ? VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT : VK_PIPELINE_STAGE_2_COPY_BIT,
                       sampled ? VK_ACCESS_2_SHADER_SAMPLED_READ_BIT : VK_ACCESS_2_TRANSFER_READ_BIT);
}

void ShadedRendererGpu::record_outlines(VkCommandBuffer cmd, ShadedTarget& target,
                                        const std::vector<ShadedPicture>& pictures) {
    // The depth written by the faces, read now; the picture (resolved) drawn on again.
    gpu::image_barrier(cmd, target.depth_, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                       VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                       VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    gpu::image_barrier(cmd, target.picture(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = target.picture().view();
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, {target.width(), target.height()}};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    vkCmdBeginRendering(cmd, &rendering);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, outline_pipeline_.pipeline.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, outline_pipeline_.layout.get(), 0, 1,
                            &target.depth_set_, 0, nullptr);
    const VkViewport viewport{0.0f, 0.0f, float(target.width()), float(target.height()), 0.0f, 1.0f};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    for (size_t i = 0; i < pictures.size(); ++i) {
        if (!pictures[i].outlines) continue;
        const int tile = target.tile();
        const VkRect2D rect{
            {int32_t(i % size_t(target.columns())) * tile, int32_t(i / size_t(target.columns())) * tile},
            {uint32_t(tile), uint32_t(tile)}};
        vkCmdSetScissor(cmd, 0, 1, &rect);
        // Depth is 0.5 - 0.25 * (toward the camera) / radius (shaded_mesh.vert): the reference's step in those units.
        const OutlinePush push{glm::vec4(kOutlineColor, 0.25f * kOutlineDepthStep),
                               glm::ivec4(rect.offset.x, rect.offset.y, rect.offset.x + tile, rect.offset.y + tile)};
        vkCmdPushConstants(cmd, outline_pipeline_.layout.get(), VK_SHADER_STAGE_ALL, 0, sizeof push, &push);
        vkCmdDraw(cmd, 3, 1, 0, 0);
    }
    vkCmdEndRendering(cmd);
}

std::vector<image::Image8> ShadedRendererGpu::render_many(const std::vector<ShadedPicture>& pictures, int size) {
    if (size < 1) throw std::invalid_argument("a picture needs a size of at least one pixel");
    if (pictures.empty()) return {};
    // Tiles in a row up to 4096 pixels wide, as many rows as needed.
    const int columns = int(std::clamp<size_t>(pictures.size(), 1, std::max(1, 4096 / size)));
    const int rows = int((pictures.size() + size_t(columns) - 1) / size_t(columns));
    if (target_.tile() != size || target_.columns() != columns || target_.rows() != rows)
        target_ = ShadedTarget(context_, size, columns, rows, samples_);
    const VkDeviceSize bytes = VkDeviceSize(target_.width()) * target_.height() * 4;
    if (readback_.size() < bytes) readback_ = gpu::Buffer(context_, bytes, 0, gpu::MemoryKind::Readback);

    context_.submit_and_wait([&](VkCommandBuffer cmd) {
        record(cmd, target_, pictures, ShadedUse::Copied);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {target_.width(), target_.height(), 1};
        vkCmdCopyImageToBuffer(cmd, target_.picture().handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               readback_.handle(), 1, &region);
        gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    readback_.invalidate();
    const uint8_t* rgba = static_cast<const uint8_t*>(readback_.mapped());
    const size_t row_pixels = target_.width();
    std::vector<image::Image8> out;
    for (size_t i = 0; i < pictures.size(); ++i) {
        const size_t x0 = (i % size_t(columns)) * size_t(size), y0 = (i / size_t(columns)) * size_t(size);
        image::Image8 picture(size, size, 3);
        for (size_t y = 0; y < size_t(size); ++y)
            for (size_t x = 0; x < size_t(size); ++x)
                std::memcpy(&picture.pixels[3 * (y * size_t(size) + x)], rgba + 4 * ((y0 + y) * row_pixels + x0 + x),
                            3);
        out.push_back(std::move(picture));
    }
    return out;
}

image::Image8 ShadedRendererGpu::render_framed(const std::vector<ColoredMesh>& meshes, const contours::ViewFrame& view,
                                               int size, glm::vec3 centre, float radius) {
    return std::move(render_many({{meshes, view, centre, radius}}, size).front());
}

image::Image8 ShadedRendererGpu::render(const std::vector<ColoredMesh>& meshes, const contours::ViewFrame& view,
                                        int size) {
    return std::move(render_many({shaded_framing(meshes, view)}, size).front());
}

}  // namespace s2d::render
