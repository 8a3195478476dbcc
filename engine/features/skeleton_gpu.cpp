#include "engine/features/skeleton_gpu.h"

#include <algorithm>
#include <stdexcept>

#include "engine/features/bit_image.h"
#include "engine/gpu/image.h"
#include "shaders/shared/skeleton_push.h"

namespace s2d::features {
namespace {

static_assert(sizeof(gpu_layout::SkeletonPush) == 48);

// Iterations recorded per submission. An image stops at its first iteration that removes
// nothing (after each submission the host marks it inactive, and the passes skip it), so a
// submission may run it one iteration too many; on lavapipe an iteration over 169 images costs
// milliseconds and a host round trip far less, so submissions stay short.
constexpr int kIterationsPerSubmission = 2;

}  // namespace

SkeletonGpu::SkeletonGpu(gpu::Context& context)
    : context_(context), source_layout_(context, {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER}, 2) {
    gpu::ComputeOptions options;
    options.set_layouts = {source_layout_.layout()};
    pipeline_ =
        gpu::create_compute_pipeline(context, "skeleton_zhang_suen.comp", sizeof(gpu_layout::SkeletonPush), options);
}

std::vector<LineImage> SkeletonGpu::skeletonize(std::span<const LineImage> images, int* iterations) {
    if (images.empty()) return {};
    const int w = images[0].width, h = images[0].height;
    for (const LineImage& im : images)
        if (im.width != w || im.height != h) throw std::invalid_argument("skeleton batch images differ in size");
    if (w <= 0 || h <= 0) throw std::invalid_argument("skeleton batch of empty images");
    const size_t per_run = images_per_run(w, h);
    std::vector<LineImage> out;
    out.reserve(images.size());
    int most = 0;
    for (size_t first = 0; first < images.size(); first += per_run)
        most = std::max(most, thin_chunk(images.subspan(first, std::min(per_run, images.size() - first)), out));
    if (iterations) *iterations = most;
    return out;
}

size_t SkeletonGpu::images_per_run(int width, int height) const {
    const size_t words_per_image = size_t(words_per_row(width)) * size_t(height);
    const size_t by_texels = gpu::descriptor_limits(context_).texel_elements / words_per_image;
    const size_t by_grid = size_t(65535) * 64 / words_per_image;
    return std::max<size_t>(1, std::min(by_texels, by_grid));
}

int SkeletonGpu::thin_chunk(std::span<const LineImage> images, std::vector<LineImage>& out) {
    const int w = images[0].width, h = images[0].height;
    const uint32_t n = uint32_t(images.size());
    const size_t words_per_image = size_t(words_per_row(w)) * size_t(h);
    const VkDeviceSize bytes = VkDeviceSize(words_per_image) * n * sizeof(uint32_t);
    gpu::Buffer staging(context_, bytes, 0, gpu::MemoryKind::Upload);
    gpu::Buffer a(context_, bytes, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, gpu::MemoryKind::DeviceLocal);
    gpu::Buffer b(context_, bytes, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, gpu::MemoryKind::DeviceLocal);
    gpu::Buffer readback(context_, bytes, 0, gpu::MemoryKind::Readback);
    auto* up = static_cast<uint32_t*>(staging.mapped());
    for (uint32_t i = 0; i < n; ++i) pack_bits(images[i], up + size_t(i) * words_per_image);
    const int most = thin_resident(a, b, n, w, h, [&](VkCommandBuffer cmd) {
        VkBufferCopy region{0, 0, bytes};
        vkCmdCopyBuffer(cmd, staging.handle(), a.handle(), 1, &region);
    });
    context_.submit_and_wait([&](VkCommandBuffer cmd) {
        VkBufferCopy region{0, 0, bytes};
        vkCmdCopyBuffer(cmd, a.handle(), readback.handle(), 1, &region);
        gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    readback.invalidate();
    const auto* result = static_cast<const uint32_t*>(readback.mapped());
    for (uint32_t i = 0; i < n; ++i) out.push_back(unpack_bits(result + size_t(i) * words_per_image, w, h));
    return most;
}

int SkeletonGpu::thin_resident(const gpu::Buffer& a, const gpu::Buffer& b, uint32_t n, int w, int h,
                               const std::function<void(VkCommandBuffer)>& first) {
    const uint32_t per_row = words_per_row(w);
    const VkDeviceSize bytes = VkDeviceSize(per_row) * uint32_t(h) * n * sizeof(uint32_t);
    if (a.size() < bytes || b.size() < bytes) throw std::invalid_argument("thinning buffers smaller than their images");
    gpu::Buffer flags(context_, VkDeviceSize(kIterationsPerSubmission) * n * sizeof(uint32_t), 0,
                      gpu::MemoryKind::Readback);
    gpu::Buffer active(context_, VkDeviceSize(n) * sizeof(uint32_t), 0, gpu::MemoryKind::Upload);
    auto* is_active = static_cast<uint32_t*>(active.mapped());
    std::fill_n(is_active, n, 1u);
    gpu::UniqueBufferView view_a = gpu::create_texel_view(context_, a, VK_FORMAT_R32_UINT, 0, bytes);
    gpu::UniqueBufferView view_b = gpu::create_texel_view(context_, b, VK_FORMAT_R32_UINT, 0, bytes);
    gpu::DescriptorSets sets(context_, {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER}, 2);
    VkDescriptorSet read_a = sets.allocate(), read_b = sets.allocate();
    sets.write(read_a, 0, view_a.get());
    sets.write(read_b, 0, view_b.get());

    const uint32_t strips = (uint32_t(h) + S2D_SKELETON_STRIP_ROWS - 1) / S2D_SKELETON_STRIP_ROWS;
    const uint32_t invocations = per_row * strips * n;
    auto pass = [&](VkCommandBuffer cmd, VkDescriptorSet source, const gpu::Buffer& dst, uint32_t which,
                    uint32_t iteration) {
        gpu_layout::SkeletonPush push{dst.address(), flags.address(), active.address(), per_row, uint32_t(h), n,
                                      which,         iteration};
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.layout.get(), 0, 1, &source, 0, nullptr);
        vkCmdPushConstants(cmd, pipeline_.layout.get(), VK_SHADER_STAGE_ALL, 0, sizeof(push), &push);
        vkCmdDispatch(cmd, (invocations + 63) / 64, 1, 1);
        // The next pass reads (as texels) what this one wrote, and writes what it read.
        gpu::memory_barrier(
            cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
            VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_HOST_BIT,
            VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_READ_BIT |
                VK_ACCESS_2_HOST_READ_BIT);
    };

    // Zhang-Suen needs at most one iteration per pixel of the longer side (each removes a layer).
    const int limit = std::max(w, h) + 2;
    int done = 0, most = 0;
    uint32_t remaining = n;
    while (remaining > 0) {
        if (done > limit) throw std::runtime_error("Zhang-Suen thinning did not converge");
        const int batch = kIterationsPerSubmission;
        context_.submit_and_wait([&](VkCommandBuffer cmd) {
            if (done == 0 && first) first(cmd);
            vkCmdFillBuffer(cmd, flags.handle(), 0, VK_WHOLE_SIZE, 0);
            gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline.get());
            for (int k = 0; k < batch; ++k) {
                pass(cmd, read_a, b, 0, uint32_t(k));
                pass(cmd, read_b, a, 1, uint32_t(k));
            }
        });
        flags.invalidate();
        const auto* changed = static_cast<const uint32_t*>(flags.mapped());
        // An image's first iteration that removed nothing ends it (later ones change nothing
        // either) and counts, as in skeletonize().
        for (uint32_t i = 0; i < n; ++i) {
            if (!is_active[i]) continue;
            for (int k = 0; k < batch; ++k)
                if (changed[size_t(k) * n + i] == 0u) {
                    is_active[i] = 0;
                    --remaining;
                    most = std::max(most, done + k + 1);
                    break;
                }
        }
        done += batch;
    }
    return most;
}

}  // namespace s2d::features
