#include "engine/features/skeleton_gpu.h"

#include <stdexcept>

#include "engine/gpu/image.h"
#include "shaders/shared/skeleton_push.h"

namespace s2d::features {

static_assert(sizeof(gpu_layout::SkeletonPush) == 40);

SkeletonGpu::SkeletonGpu(gpu::Context& context)
    : context_(context), pipeline_(gpu::create_compute_pipeline(context, "skeleton_zhang_suen.comp", sizeof(gpu_layout::SkeletonPush))) {}

std::vector<LineImage> SkeletonGpu::skeletonize(std::span<const LineImage> images, int* iterations) {
    if (images.empty()) return {};
    const uint32_t w = uint32_t(images[0].width), h = uint32_t(images[0].height), n = uint32_t(images.size());
    for (const LineImage& im : images)
        if (uint32_t(im.width) != w || uint32_t(im.height) != h) throw std::invalid_argument("skeleton batch images differ in size");
    const VkDeviceSize bytes = VkDeviceSize(w) * h * n * sizeof(uint32_t);
    gpu::Buffer staging(context_, bytes, 0, gpu::MemoryKind::Upload);
    gpu::Buffer a(context_, bytes, 0, gpu::MemoryKind::DeviceLocal);
    gpu::Buffer b(context_, bytes, 0, gpu::MemoryKind::DeviceLocal);
    gpu::Buffer flags(context_, sizeof(uint32_t), 0, gpu::MemoryKind::Readback);
    gpu::Buffer readback(context_, bytes, 0, gpu::MemoryKind::Readback);
    auto* up = static_cast<uint32_t*>(staging.mapped());
    for (uint32_t i = 0; i < n; ++i)
        for (size_t p = 0; p < size_t(w) * h; ++p) up[size_t(i) * w * h + p] = images[i].pixels[p] ? 1u : 0u;

    auto pass = [&](VkCommandBuffer cmd, const gpu::Buffer& src, const gpu::Buffer& dst, uint32_t which) {
        gpu_layout::SkeletonPush push{src.address(), dst.address(), flags.address(), w, h, n, which};
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline.get());
        vkCmdPushConstants(cmd, pipeline_.layout.get(), VK_SHADER_STAGE_ALL, 0, sizeof(push), &push);
        vkCmdDispatch(cmd, (w + 7) / 8, (h + 7) / 8, n);
        gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_HOST_BIT,
                            VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                                VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_HOST_READ_BIT);
    };

    int count = 0;
    bool first = true;
    for (;;) {
        ++count;
        context_.submit_and_wait([&](VkCommandBuffer cmd) {
            if (first) {
                VkBufferCopy region{0, 0, bytes};
                vkCmdCopyBuffer(cmd, staging.handle(), a.handle(), 1, &region);
            }
            vkCmdFillBuffer(cmd, flags.handle(), 0, sizeof(uint32_t), 0);
            gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
            pass(cmd, a, b, 0);
            pass(cmd, b, a, 1);
        });
        first = false;
        flags.invalidate();
        if (*static_cast<const uint32_t*>(flags.mapped()) == 0u) break;
        if (count > int(w + h)) throw std::runtime_error("Zhang-Suen thinning did not converge");
    }
    context_.submit_and_wait([&](VkCommandBuffer cmd) {
        VkBufferCopy region{0, 0, bytes};
        vkCmdCopyBuffer(cmd, a.handle(), readback.handle(), 1, &region);
        gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                            VK_ACCESS_2_HOST_READ_BIT);
    });
    readback.invalidate();
    const auto* out = static_cast<const uint32_t*>(readback.mapped());
    std::vector<LineImage> result;
    for (uint32_t i = 0; i < n; ++i) {
        LineImage im{int(w), int(h)};
        for (size_t p = 0; p < size_t(w) * h; ++p) im.pixels[p] = out[size_t(i) * w * h + p] ? 255 : 0;
        result.push_back(std::move(im));
    }
    if (iterations) *iterations = count;
    return result;
}

}  // namespace s2d::features
