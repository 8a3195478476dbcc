#include "engine/contours/contour_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

#include "engine/gpu/check.h"
#include "engine/gpu/offscreen.h"
#include "shaders/shared/contour_raster_push.h"

namespace s2d::contours {
namespace {

constexpr VkFormat kColorFormat = VK_FORMAT_R8_UNORM;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr uint32_t kPushSize = sizeof(gpu_layout::ContourPush);
static_assert(sizeof(gpu_layout::ContourRasterPush) == 88);
static_assert(offsetof(gpu_layout::ContourRasterPush, views) == 16);

uint32_t groups(uint32_t n, uint32_t size) { return (n + size - 1) / size; }

// A compute dispatch with its push block.
template <typename Push>
void dispatch(VkCommandBuffer cmd, const gpu::Pipeline& p, const Push& push, uint32_t x, uint32_t y) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline.get());
    vkCmdPushConstants(cmd, p.layout.get(), VK_SHADER_STAGE_ALL, 0, sizeof(Push), &push);
    vkCmdDispatch(cmd, x, y, 1);
}

}  // namespace

ContourRenderer::ContourRenderer(gpu::Context& context, const ContourParams& params, ViewBatching batching)
    : context_(context), params_(params), batching_(batching), timer_(context, 8) {
    if (params.image_size < 8 || params.image_size > 4096)
        throw std::invalid_argument("contour image size must be within 8..4096, is " +
                                    std::to_string(params.image_size));
    texel_sets_ = std::make_unique<gpu::DescriptorSets>(
        context, std::vector<VkDescriptorType>(4, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER), 1);
    texel_set_ = texel_sets_->allocate();
    gpu::ComputeOptions texel_options;
    texel_options.set_layouts = {texel_sets_->layout()};
    perview_ = gpu::create_compute_pipeline(context, "contour_perview.comp", kPushSize, texel_options);
    segments_ = gpu::create_compute_pipeline(context, "contour_segments.comp", kPushSize, texel_options);
    finish_ = gpu::create_compute_pipeline(context, "contour_finish.comp", kPushSize);

    gpu::GraphicsPipelineDesc depth;
    depth.vertex_module = "contour_depth.vert";
    depth.color_format = kColorFormat;
    depth.depth_format = kDepthFormat;
    depth.color_write = false;
    depth.depth_test = true;
    depth.depth_write = true;
    depth.depth_compare = VK_COMPARE_OP_LESS;
    depth.dynamic_cull = true;
    depth.push_size = kPushSize;
    depth_ = gpu::create_graphics_pipeline(context, depth);

    gpu::GraphicsPipelineDesc lines;
    lines.vertex_module = "contour_lines.vert";
    lines.fragment_module = "contour_lines.frag";
    lines.color_format = kColorFormat;
    lines.depth_format = kDepthFormat;
    lines.depth_test = true;
    lines.depth_write = false;
    lines.depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
    lines.push_size = kPushSize;
    lines_ = gpu::create_graphics_pipeline(context, lines);

    if (batching == ViewBatching::Compute) {
        raster_depth_ = gpu::create_compute_pipeline(context, "contour_raster_depth.comp",
                                                     sizeof(gpu_layout::ContourRasterPush), texel_options);
        raster_lines_ =
            gpu::create_compute_pipeline(context, "contour_raster_lines.comp", sizeof(gpu_layout::ContourRasterPush));
    }
    counter_buffer_ = gpu::Buffer(context, sizeof(gpu_layout::ContourCounters), VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT,
                                  gpu::MemoryKind::DeviceLocal);
    counter_readback_ = gpu::Buffer(context, sizeof(gpu_layout::ContourCounters), 0, gpu::MemoryKind::Readback);
}

uint32_t ContourRenderer::atlas_columns(int views) const {
    if (batching_ != ViewBatching::Atlas) return 0;
    return uint32_t(std::ceil(std::sqrt(double(views))));
}

void ContourRenderer::ensure_targets(int views) {
    const uint32_t size = uint32_t(params_.image_size);
    uint32_t cols = atlas_columns(views);
    uint32_t width = size, height = size, layers = uint32_t(views);
    if (cols) {
        width = cols * size;
        height = ((uint32_t(views) + cols - 1) / cols) * size;
        layers = 1;
    }
    if (width == target_width_ && height == target_height_ && layers == target_layers_) return;
    target_width_ = width;
    target_height_ = height;
    target_layers_ = layers;
    if (batching_ == ViewBatching::Compute) {  // buffers instead of attachments
        raster_depth_buffer_ =
            gpu::Buffer(context_, VkDeviceSize(width) * height * layers * 4, 0, gpu::MemoryKind::DeviceLocal);
        raster_pixels_ = gpu::Buffer(context_, VkDeviceSize(width) * height * layers, 0, gpu::MemoryKind::DeviceLocal);
        pixel_readback_ = gpu::Buffer(context_, VkDeviceSize(width) * height * layers, 0, gpu::MemoryKind::Readback);
        return;
    }
    color_ = gpu::Image(context_, {kColorFormat, width, height, layers,
                                   VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    depth_image_ =
        gpu::Image(context_, {kDepthFormat, width, height, layers, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT});
    pixel_readback_ = gpu::Buffer(context_, VkDeviceSize(width) * height * layers, 0, gpu::MemoryKind::Readback);
}

void ContourRenderer::ensure_buffer(gpu::Buffer& buffer, VkDeviceSize size, VkBufferUsageFlags usage,
                                    gpu::MemoryKind kind) {
    size = std::max<VkDeviceSize>(size, 16);
    if (buffer.handle() != VK_NULL_HANDLE && buffer.size() >= size) return;
    // Grow with headroom so a stream of similar meshes does not reallocate every time.
    buffer = gpu::Buffer(context_, size + size / 4, usage, kind);
}

LineImages ContourRenderer::render(const ContourMesh& mesh, const std::vector<ViewFrame>& views) {
    if (views.empty()) throw std::invalid_argument("no views to render");
    const int n_views = int(views.size());
    ensure_targets(n_views);

    const VkBufferUsageFlags texels = VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;
    ensure_buffer(vertex_buffer_, mesh.vertices.size() * sizeof(gpu_layout::ContourVertex), texels,
                  gpu::MemoryKind::Upload);
    ensure_buffer(index_buffer_, mesh.indices.size() * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT | texels,
                  gpu::MemoryKind::Upload);
    ensure_buffer(boundary_buffer_, mesh.boundary.size() * sizeof(uint32_t), 0, gpu::MemoryKind::Upload);
    ensure_buffer(crease_buffer_, (1 + mesh.creases.size()) * sizeof(uint32_t), 0, gpu::MemoryKind::Upload);
    ensure_buffer(view_buffer_, views.size() * sizeof(gpu_layout::ContourView), texels, gpu::MemoryKind::Upload);
    ensure_buffer(perview_buffer_,
                  VkDeviceSize(mesh.vertices.size()) * views.size() * sizeof(gpu_layout::ContourPerView), texels,
                  gpu::MemoryKind::DeviceLocal);
    std::memcpy(vertex_buffer_.mapped(), mesh.vertices.data(),
                mesh.vertices.size() * sizeof(gpu_layout::ContourVertex));
    std::memcpy(index_buffer_.mapped(), mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t));
    if (!mesh.boundary.empty())
        std::memcpy(boundary_buffer_.mapped(), mesh.boundary.data(), mesh.boundary.size() * sizeof(uint32_t));
    // The crease list starts with its count (the push block has no room for another field).
    auto* creases = static_cast<uint32_t*>(crease_buffer_.mapped());
    creases[0] = mesh.crease_count();
    if (!mesh.creases.empty()) std::memcpy(creases + 1, mesh.creases.data(), mesh.creases.size() * sizeof(uint32_t));
    auto* gpu_views = static_cast<gpu_layout::ContourView*>(view_buffer_.mapped());
    for (size_t i = 0; i < views.size(); ++i) gpu_views[i] = to_gpu(views[i]);
    {  // the texel views of this render's buffers (which may have grown)
        texel_views_.clear();
        const gpu::Buffer* buffers[4] = {&vertex_buffer_, &index_buffer_, &view_buffer_, &perview_buffer_};
        const VkFormat formats[4] = {VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R32_UINT, VK_FORMAT_R32G32B32A32_SFLOAT,
                                     VK_FORMAT_R32G32B32A32_SFLOAT};
        const VkDeviceSize bytes[4] = {
            mesh.vertices.size() * sizeof(gpu_layout::ContourVertex), mesh.indices.size() * sizeof(uint32_t),
            views.size() * sizeof(gpu_layout::ContourView),
            VkDeviceSize(mesh.vertices.size()) * views.size() * sizeof(gpu_layout::ContourPerView)};
        for (uint32_t b = 0; b < 4; ++b) {
            texel_views_.push_back(gpu::create_texel_view(context_, *buffers[b], formats[b], 0, bytes[b]));
            texel_sets_->write(texel_set_, b, texel_views_.back().get());
        }
    }

    // A first guess at the segment count: silhouettes grow like sqrt(#F) per view.
    uint32_t capacity = uint32_t(n_views) * (uint32_t(16.0 * std::sqrt(double(mesh.face_count()))) +
                                             mesh.boundary_count() + mesh.crease_count() / 2) +
                        1024;
    LineImages out;
    uint32_t emitted = 0;
    timings_ = {};
    for (int attempt = 1; attempt <= 2; ++attempt) {
        timings_.attempts = attempt;
        if (try_render(mesh, n_views, capacity, out, emitted)) return out;
        capacity = emitted + emitted / 8 + 1024;
    }
    throw std::runtime_error("contour segment buffer overflowed twice");
}

bool ContourRenderer::try_render(const ContourMesh& mesh, int n_views, uint32_t capacity, LineImages& out,
                                 uint32_t& emitted) {
    const uint32_t size = uint32_t(params_.image_size);
    const uint32_t views = uint32_t(n_views);
    ensure_buffer(segment_buffer_, VkDeviceSize(capacity) * sizeof(gpu_layout::ContourSegment), 0,
                  gpu::MemoryKind::DeviceLocal);

    ContourSetup setup = contour_setup(mesh, params_);
    gpu_layout::ContourPush push{};
    push.vertices = vertex_buffer_.address();
    push.views = view_buffer_.address();
    push.perview = perview_buffer_.address();
    push.faces = index_buffer_.address();
    push.boundary = boundary_buffer_.address();
    push.segments = segment_buffer_.address();
    push.counters = counter_buffer_.address();
    push.creases = crease_buffer_.address();
    push.center_radius = setup.center_radius;
    push.vertex_count = mesh.vertex_count();
    push.face_count = mesh.face_count();
    push.boundary_count = mesh.boundary_count();
    push.view_count = views;
    push.sc_threshold = setup.sc_threshold;
    push.line_half_width_px = 0.5f * params_.line_width_px;
    push.depth_offset = setup.depth_offset;
    push.image_size = size;
    push.draw_silhouettes = params_.silhouettes;
    push.draw_suggestive = params_.suggestive;
    push.draw_boundaries = params_.boundaries;
    push.atlas_columns = atlas_columns(n_views);
    const uint32_t width = target_width_, height = target_height_, layers = target_layers_;

    context_.submit_and_wait([&](VkCommandBuffer cmd) {
        timer_.reset(cmd);
        gpu_layout::ContourCounters init{};
        init.capacity = capacity;
        vkCmdUpdateBuffer(cmd, counter_buffer_.handle(), 0, sizeof(init), &init);
        gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                            VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
        timer_.stamp(cmd, 0, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT);

        // perview, segments and the compute rasteriser share the texel set (the same layout).
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, perview_.layout.get(), 0, 1, &texel_set_, 0,
                                nullptr);
        dispatch(cmd, perview_, push, groups(mesh.vertex_count(), 64), views);
        gpu::compute_to_compute_barrier(cmd);
        dispatch(cmd, segments_, push, groups(mesh.face_count() + mesh.boundary_count() + mesh.crease_count(), 64),
                 views);
        gpu::compute_to_compute_barrier(cmd);
        dispatch(cmd, finish_, push, 1, 1);
        gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                                VK_PIPELINE_STAGE_2_COPY_BIT,
                            VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                                VK_ACCESS_2_TRANSFER_READ_BIT);
        timer_.stamp(cmd, 1, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);

        if (batching_ == ViewBatching::Compute) {
            raster_in_compute(cmd, mesh, setup, views, capacity);
        } else {
            gpu::begin_offscreen_rendering(cmd, {&color_, &depth_image_, nullptr, {}, width, height, layers});
            VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
            VkRect2D scissor{{0, 0}, {width, height}};

            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, depth_.pipeline.get());
            vkCmdSetViewport(cmd, 0, 1, &viewport);
            vkCmdSetScissor(cmd, 0, 1, &scissor);
            vkCmdSetCullMode(cmd, setup.cull_back_faces ? VK_CULL_MODE_BACK_BIT : VK_CULL_MODE_NONE);
            vkCmdPushConstants(cmd, depth_.layout.get(), VK_SHADER_STAGE_ALL, 0, kPushSize, &push);
            vkCmdBindIndexBuffer(cmd, index_buffer_.handle(), 0, VK_INDEX_TYPE_UINT32);
            vkCmdDrawIndexed(cmd, uint32_t(mesh.indices.size()), views, 0, 0, 0);

            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, lines_.pipeline.get());
            vkCmdSetViewport(cmd, 0, 1, &viewport);
            vkCmdSetScissor(cmd, 0, 1, &scissor);
            vkCmdPushConstants(cmd, lines_.layout.get(), VK_SHADER_STAGE_ALL, 0, kPushSize, &push);
            vkCmdDrawIndirect(cmd, counter_buffer_.handle(), 0, 1, sizeof(VkDrawIndirectCommand));
            vkCmdEndRendering(cmd);
            timer_.stamp(cmd, 2, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT);

            gpu::image_barrier(cmd, color_, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                               VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                               VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                               VK_ACCESS_2_TRANSFER_READ_BIT);
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, layers};
            region.imageExtent = {width, height, 1};
            vkCmdCopyImageToBuffer(cmd, color_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, pixel_readback_.handle(),
                                   1, &region);
        }
        VkBufferCopy counter_copy{0, 0, sizeof(gpu_layout::ContourCounters)};
        vkCmdCopyBuffer(cmd, counter_buffer_.handle(), counter_readback_.handle(), 1, &counter_copy);
        gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
        timer_.stamp(cmd, 3, VK_PIPELINE_STAGE_2_COPY_BIT);
    });

    counter_readback_.invalidate();
    gpu_layout::ContourCounters counters;
    std::memcpy(&counters, counter_readback_.mapped(), sizeof(counters));
    emitted = counters.segments_emitted;
    std::vector<double> ms = timer_.read_ms(4);
    timings_.compute_ms = ms[1];
    timings_.raster_ms = ms[2] - ms[1];
    timings_.readback_ms = ms[3] - ms[2];
    timings_.gpu_ms = ms[3];
    timings_.segments = std::min(emitted, capacity);
    if (emitted > capacity) return false;

    pixel_readback_.invalidate();
    out.size = int(size);
    out.views = n_views;
    out.pixels.resize(size_t(size) * size * views);
    const uint8_t* src = static_cast<const uint8_t*>(pixel_readback_.mapped());
    if (push.atlas_columns == 0) {
        std::copy(src, src + out.pixels.size(), out.pixels.begin());
    } else {
        // Cut the atlas into one image per view.
        const uint32_t cols = push.atlas_columns;
        for (uint32_t v = 0; v < views; ++v) {
            const uint8_t* tile = src + size_t(v / cols) * size * width + size_t(v % cols) * size;
            uint8_t* dst = out.view(int(v)).data();
            for (uint32_t y = 0; y < size; ++y) std::memcpy(dst + size_t(y) * size, tile + size_t(y) * width, size);
        }
    }
    return true;
}

// Depth, then lines, in compute: the same pixels as render_contours_cpu() (same projection,
// pixel-centre test and depth test). The fills come first; the segment pass has finished.
void ContourRenderer::raster_in_compute(VkCommandBuffer cmd, const ContourMesh& mesh, const ContourSetup& setup,
                                        uint32_t views, uint32_t capacity) {
    const uint32_t size = uint32_t(params_.image_size);
    gpu::compute_to_compute_barrier(cmd);  // the segments and their count are written
    vkCmdFillBuffer(cmd, raster_depth_buffer_.handle(), 0, VK_WHOLE_SIZE, 0x3f800000u);  // 1.0f: nothing drawn
    vkCmdFillBuffer(cmd, raster_pixels_.handle(), 0, VK_WHOLE_SIZE, 0u);
    gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                        VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    gpu_layout::ContourRasterPush push{};
    push.views = view_buffer_.address();
    push.segments = segment_buffer_.address();
    push.counters = counter_buffer_.address();
    push.depth = raster_depth_buffer_.address();
    push.pixels = raster_pixels_.address();
    push.center_radius = setup.center_radius;
    push.face_count = mesh.face_count();
    push.view_count = views;
    push.image_size = size;
    push.cull_back_faces = setup.cull_back_faces ? 1u : 0u;
    push.line_half_width_px = 0.5f * params_.line_width_px;
    push.depth_offset = setup.depth_offset;
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, raster_depth_.layout.get(), 0, 1, &texel_set_, 0,
                            nullptr);
    dispatch(cmd, raster_depth_, push, groups(mesh.face_count(), 64), views);
    gpu::compute_to_compute_barrier(cmd);
    dispatch(cmd, raster_lines_, push, groups(capacity, 64), 1);  // past the stored count they return at once
    gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    timer_.stamp(cmd, 2, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    VkBufferCopy region{0, 0, raster_pixels_.size()};
    vkCmdCopyBuffer(cmd, raster_pixels_.handle(), pixel_readback_.handle(), 1, &region);
}

std::vector<LineImages> ContourRenderer::render_all(const std::vector<const ContourMesh*>& meshes,
                                                    const std::vector<ViewFrame>& views) {
    std::vector<LineImages> out;
    out.reserve(meshes.size());
    for (const ContourMesh* m : meshes) out.push_back(render(*m, views));
    return out;
}

}  // namespace s2d::contours
