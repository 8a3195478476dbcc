#include "engine/index/assign_gpu.h"

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/gpu/image.h"
#include "engine/gpu/timer.h"
#include "shaders/shared/assign_push.h"

namespace s2d::index {

static_assert(sizeof(gpu_layout::AssignPush) == 48);

WordAssignerGpu::WordAssignerGpu(gpu::Context& context, const Vocabulary& vocabulary)
    : context_(context),
      vocabulary_(vocabulary),
      pipeline_(gpu::create_compute_pipeline(context, "assign_words.comp", sizeof(gpu_layout::AssignPush))) {
    if (vocabulary.dims % 4 != 0 || vocabulary.dims > S2D_ASSIGN_MAX_DIMS)
        throw std::invalid_argument("GPU word assignment needs dims divisible by 4 and at most " + std::to_string(S2D_ASSIGN_MAX_DIMS));
    if (vocabulary.size() == 0) throw std::invalid_argument("empty vocabulary");
    // The shader shares each centroid among the lanes of a subgroup of at least 8 with
    // broadcasts in compute shaders.
    VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &subgroup};
    vkGetPhysicalDeviceProperties2(context.physical_device(), &properties);
    if (subgroup.subgroupSize < 8 || !(subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) ||
        !(subgroup.supportedOperations & VK_SUBGROUP_FEATURE_BALLOT_BIT))
        throw std::invalid_argument("GPU word assignment needs compute subgroups of 8 or more lanes with broadcast (this device has " +
                                    std::to_string(subgroup.subgroupSize) + ")");
    // |c|^2 summed in dimension order by plain multiplies and adds, as the CPU's blocked
    // vocabulary does, so the scores match bit for bit.
    std::vector<float> norms(size_t(vocabulary.size()));
    for (size_t c = 0; c < norms.size(); ++c) {
        float n2 = 0.0f;
        for (int d = 0; d < vocabulary.dims; ++d) {
            float v = vocabulary.centroids[c * size_t(vocabulary.dims) + size_t(d)];
            n2 += v * v;
        }
        norms[c] = n2;
    }
    const size_t centroid_bytes = vocabulary.centroids.size() * 4, norm_bytes = norms.size() * 4;
    gpu::Buffer upload(context, centroid_bytes + norm_bytes, 0, gpu::MemoryKind::Upload);
    std::memcpy(upload.mapped(), vocabulary.centroids.data(), centroid_bytes);
    std::memcpy(static_cast<uint8_t*>(upload.mapped()) + centroid_bytes, norms.data(), norm_bytes);
    centroids_ = gpu::Buffer(context, centroid_bytes, 0, gpu::MemoryKind::DeviceLocal);
    norms_ = gpu::Buffer(context, norm_bytes, 0, gpu::MemoryKind::DeviceLocal);
    context.submit_and_wait([&](VkCommandBuffer cmd) {
        VkBufferCopy centroids{0, 0, centroid_bytes}, norms_region{centroid_bytes, 0, norm_bytes};
        vkCmdCopyBuffer(cmd, upload.handle(), centroids_.handle(), 1, &centroids);
        vkCmdCopyBuffer(cmd, upload.handle(), norms_.handle(), 1, &norms_region);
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
    gpu_layout::AssignPush push{input.address(), centroids_.address(), norms_.address(), words.address(), count, uint32_t(vocabulary_.size()), dims, 0};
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
