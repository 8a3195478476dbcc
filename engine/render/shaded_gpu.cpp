#include "engine/render/shaded_gpu.h"

#include <cstring>
#include <span>
#include <limits>

#include "engine/gpu/offscreen.h"
#include "engine/io/atomic_file.h"
#include "shaders/shared/shaded_push.h"

namespace s2d::render {
namespace {

constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr uint32_t kFloatsPerCorner = 9;
static_assert(sizeof(gpu_layout::ShadedPush) == 80, "shaders/shared/shaded_push.h: five vec4");

}  // namespace

ShadedRendererGpu::ShadedRendererGpu(gpu::Context& context) : context_(context) {
    gpu::GraphicsPipelineDesc d;
    d.vertex_module = "shaded_mesh.vert";
    d.fragment_module = "shaded_mesh.frag";
    d.color_format = kColorFormat;
    d.depth_format = kDepthFormat;
    d.depth_test = true;
    d.depth_write = true;
    d.depth_compare = VK_COMPARE_OP_LESS;
    d.push_size = sizeof(gpu_layout::ShadedPush);
    d.vertex_bindings = {{0, kFloatsPerCorner * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX}};
    d.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                           {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 3 * sizeof(float)},
                           {2, 0, VK_FORMAT_R32G32B32_SFLOAT, 6 * sizeof(float)}};
    pipeline_ = gpu::create_graphics_pipeline(context_, d);
}

void ShadedRendererGpu::ensure_target(int size) {
    if (size == size_) return;
    const uint32_t s = uint32_t(size);
    color_ = gpu::Image(context_, {kColorFormat, s, s, 1, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, false});
    depth_ = gpu::Image(context_, {kDepthFormat, s, s, 1, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, false});
    readback_ = gpu::Buffer(context_, VkDeviceSize(s) * s * 4, 0, gpu::MemoryKind::Readback);
    size_ = size;
}

bool ShadedRendererGpu::prepare_vertices(const std::vector<ColoredMesh>& meshes) {
    uint64_t content = 0x9e3779b97f4a7c15ull;
    size_t corners = 0;
    for (const ColoredMesh& m : meshes) {
        const auto bytes = [](const auto& v) { return std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(v.data()), v.size() * sizeof(v[0])); };
        const uint64_t parts[3] = {io::checksum(bytes(m.mesh->positions)), io::checksum(bytes(m.mesh->faces)),
                                   io::checksum(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(&m.color), sizeof m.color))};
        content = io::checksum(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(parts), sizeof parts)) ^ (content * 31);
        corners += 3 * m.mesh->faces.size();
    }
    if (content == content_ && vertices_.handle() != VK_NULL_HANDLE) return false;
    const VkDeviceSize bytes = std::max<VkDeviceSize>(corners, 1) * kFloatsPerCorner * sizeof(float);
    if (staging_.handle() == VK_NULL_HANDLE || staging_.size() < bytes) {
        staging_ = gpu::Buffer(context_, bytes + bytes / 4, 0, gpu::MemoryKind::Upload);
        vertices_ = gpu::Buffer(context_, bytes + bytes / 4, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, gpu::MemoryKind::DeviceLocal);
    }
    // Every face corner with its face's normal and its mesh's colour; faces of no area are
    // skipped, as the CPU reference skips them.
    float* out = staging_.as<float>().data();
    uint32_t drawn = 0;
    for (const ColoredMesh& cm : meshes) {
        const geometry::Mesh& m = *cm.mesh;
        for (const glm::uvec3& f : m.faces) {
            const glm::vec3 p[3] = {m.positions[f.x], m.positions[f.y], m.positions[f.z]};
            glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
            const float len = glm::length(n);
            if (len <= 0.0f) continue;
            n /= len;
            for (const glm::vec3& q : p) {
                const float corner[kFloatsPerCorner] = {q.x, q.y, q.z, n.x, n.y, n.z, cm.color.r, cm.color.g, cm.color.b};
                std::memcpy(out + size_t(drawn) * kFloatsPerCorner, corner, sizeof corner);
                ++drawn;
            }
        }
    }
    corners_ = drawn;
    content_ = content;
    return true;
}

image::Image8 ShadedRendererGpu::render(const std::vector<ColoredMesh>& meshes, const contours::ViewFrame& view, int size) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const ColoredMesh& m : meshes)
        for (const glm::vec3& p : m.mesh->positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    if (lo.x > hi.x) return image::Image8(size, size, 3, 255);
    return render_framed(meshes, view, size, 0.5f * (lo + hi), 0.5f * glm::length(hi - lo) * 1.05f);  // as render_shaded
}

image::Image8 ShadedRendererGpu::render_framed(const std::vector<ColoredMesh>& meshes, const contours::ViewFrame& view, int size,
                                               glm::vec3 centre, float radius) {
    if (size < 1) throw std::invalid_argument("a picture needs a size of at least one pixel");
    ensure_target(size);
    const bool upload = prepare_vertices(meshes);
    const uint32_t drawn = corners_;
    gpu_layout::ShadedPush push;
    push.centre_radius = glm::vec4(centre, radius);
    push.right = glm::vec4(view.right, 0.0f);
    push.up = glm::vec4(view.up, 0.0f);
    push.toward = glm::vec4(view.toward_camera, 0.0f);
    push.light = glm::vec4(glm::normalize(view.toward_camera + 0.5f * view.up - 0.4f * view.right), 0.0f);  // as shaded_cpu

    const uint32_t s = uint32_t(size);
    context_.submit_and_wait([&](VkCommandBuffer cmd) {
        if (upload && drawn > 0) {
            VkBufferCopy copy{0, 0, VkDeviceSize(drawn) * kFloatsPerCorner * sizeof(float)};
            vkCmdCopyBuffer(cmd, staging_.handle(), vertices_.handle(), 1, &copy);
            gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT,
                                VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT);
        }
        gpu::begin_offscreen_rendering(cmd, {&color_, &depth_, {{1.0f, 1.0f, 1.0f, 1.0f}}, s, s, 1});
        if (drawn > 0) {
            VkViewport viewport{0.0f, 0.0f, float(s), float(s), 0.0f, 1.0f};
            VkRect2D scissor{{0, 0}, {s, s}};
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.pipeline.get());
            vkCmdSetViewport(cmd, 0, 1, &viewport);
            vkCmdSetScissor(cmd, 0, 1, &scissor);
            vkCmdPushConstants(cmd, pipeline_.layout.get(), VK_SHADER_STAGE_ALL, 0, sizeof push, &push);
            VkBuffer buffer = vertices_.handle();
            VkDeviceSize offset = 0;
            vkCmdBindVertexBuffers(cmd, 0, 1, &buffer, &offset);
            vkCmdDraw(cmd, drawn, 1, 0, 0);
        }
        vkCmdEndRendering(cmd);
        gpu::image_barrier(cmd, color_, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                           VK_ACCESS_2_TRANSFER_READ_BIT);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {s, s, 1};
        vkCmdCopyImageToBuffer(cmd, color_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.handle(), 1, &region);
        gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                            VK_ACCESS_2_HOST_READ_BIT);
    });
    readback_.invalidate();
    image::Image8 picture(size, size, 3);
    const uint8_t* rgba = static_cast<const uint8_t*>(readback_.mapped());
    for (size_t i = 0; i < size_t(size) * size_t(size); ++i) std::memcpy(&picture.pixels[3 * i], rgba + 4 * i, 3);
    return picture;
}

}  // namespace s2d::render
