#include "engine/index/assign_gpu.h"

#include <cstring>
#include <stdexcept>

#include "engine/gpu/image.h"
#include "engine/gpu/timer.h"
#include "shaders/shared/assign_push.h"

namespace s2d::index {

static_assert(sizeof(gpu_layout::AssignPush) == 40);

WordAssignerGpu::WordAssignerGpu(gpu::Context& context, const Vocabulary& vocabulary)
    : context_(context),
      vocabulary_(vocabulary),
      pipeline_(gpu::create_compute_pipeline(context, "assign_words.comp", sizeof(gpu_layout::AssignPush))) {
    if (vocabulary.dims % 4 != 0) throw std::invalid_argument("GPU word assignment needs dims divisible by 4");
    if (vocabulary.size() == 0) throw std::invalid_argument("empty vocabulary");
    gpu::Buffer upload(context, vocabulary.centroids.size() * 4, 0, gpu::MemoryKind::Upload);
    std::memcpy(upload.mapped(), vocabulary.centroids.data(), vocabulary.centroids.size() * 4);
    centroids_ = gpu::Buffer(context, upload.size(), 0, gpu::MemoryKind::DeviceLocal);
    context.submit_and_wait([&](VkCommandBuffer cmd) {
        VkBufferCopy region{0, 0, upload.size()};
        vkCmdCopyBuffer(cmd, upload.handle(), centroids_.handle(), 1, &region);
    });
}

std::vector<uint32_t> WordAssignerGpu::assign(std::span<const float> features) {
    const uint32_t dims = uint32_t(vocabulary_.dims);
    const uint32_t count = uint32_t(features.size() / dims);
    if (count == 0) return {};
    gpu::Buffer input(context_, VkDeviceSize(count) * dims * 4, 0, gpu::MemoryKind::Upload);
    std::memcpy(input.mapped(), features.data(), size_t(count) * dims * 4);
    gpu::Buffer words(context_, VkDeviceSize(count) * 4, 0, gpu::MemoryKind::Readback);
    gpu::GpuTimer timer(context_, 2);
    gpu_layout::AssignPush push{input.address(), centroids_.address(), words.address(), count, uint32_t(vocabulary_.size()), dims, 0};
    context_.submit_and_wait([&](VkCommandBuffer cmd) {
        // The centroid upload of the constructor finished before this submission began.
        timer.reset(cmd);
        timer.stamp(cmd, 0, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline.get());
        vkCmdPushConstants(cmd, pipeline_.layout.get(), VK_SHADER_STAGE_ALL, 0, sizeof(push), &push);
        vkCmdDispatch(cmd, (count + 63) / 64, 1, 1);
        gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
        timer.stamp(cmd, 1, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    });
    gpu_ms_ = timer.read_ms(2)[1];
    words.invalidate();
    const auto* w = static_cast<const uint32_t*>(words.mapped());
    return std::vector<uint32_t>(w, w + count);
}

}  // namespace s2d::index
