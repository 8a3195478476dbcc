#include "engine/index/assign_gpu.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/gpu/image.h"
#include "engine/gpu/timer.h"

namespace s2d::index {
namespace {

static_assert(sizeof(gpu_layout::AssignPush) == 40);
constexpr uint32_t kGroupWords = S2D_ASSIGN_GROUP_WORDS;
constexpr uint32_t kPerLane = S2D_ASSIGN_PER_LANE;

// Centroid vec4s in one uniform buffer: the shader's array, and the range every chunk binds.
uint32_t chunk_quads(const gpu::Context& context) {
    return uint32_t(std::min<VkDeviceSize>(gpu::descriptor_limits(context).uniform_range, 65536) / 16);
}

uint32_t chunk_count(const Vocabulary& vocabulary, uint32_t chunk_words) {
    return uint32_t((size_t(vocabulary.size()) + chunk_words - 1) / chunk_words);
}

void check_vocabulary(const Vocabulary& vocabulary) {
    if (vocabulary.dims % 4 != 0 || vocabulary.dims <= 0 || vocabulary.dims > S2D_ASSIGN_MAX_DIMS)
        throw std::invalid_argument("GPU word assignment needs dims divisible by 4 and at most " +
                                    std::to_string(S2D_ASSIGN_MAX_DIMS));
    if (vocabulary.size() == 0) throw std::invalid_argument("empty vocabulary");
}

const Vocabulary& checked(const Vocabulary& vocabulary) {
    check_vocabulary(vocabulary);
    return vocabulary;
}

}  // namespace

WordAssignerGpu::WordAssignerGpu(gpu::Context& context, const Vocabulary& vocabulary)
    : context_(context),
      vocabulary_(checked(vocabulary)),
      // Whole groups of words per chunk, so a group never straddles two uniform buffers.
      chunk_words_(chunk_quads(context) / uint32_t(vocabulary.dims / 4) / kGroupWords * kGroupWords),
      chunk_layout_(context, {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},
                    chunk_count(vocabulary, chunk_words_)),
      feature_layout_(context, {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER}, 1) {
    const uint32_t quads = uint32_t(vocabulary.dims / 4), range_quads = chunk_quads(context);
    const uint32_t norm_quads = (chunk_words_ + 3) / 4;
    gpu::ComputeOptions options;
    options.set_layouts = {chunk_layout_.layout(), feature_layout_.layout()};
    options.specialization = {quads, range_quads, norm_quads, kPerLane};
    pipeline_ = gpu::create_compute_pipeline(context, "assign_words.comp", sizeof(gpu_layout::AssignPush), options);

    // |c|^2 summed in dimension order by plain multiplies and adds, as the CPU's blocked
    // vocabulary does, so the scores match bit for bit. Each chunk's centroids and norms start
    // a full range apart (a multiple of every device's offset alignment). Padding words have
    // zero centroids and a norm of +infinity, so they never win.
    const uint32_t chunks = chunk_count(vocabulary, chunk_words_);
    const VkDeviceSize centroid_stride = VkDeviceSize(range_quads) * 16, norm_stride = VkDeviceSize(norm_quads) * 16;
    const VkDeviceSize alignment = gpu::descriptor_limits(context).uniform_alignment;
    const VkDeviceSize norm_pitch = (norm_stride + alignment - 1) / alignment * alignment;
    const VkDeviceSize centroid_bytes = centroid_stride * chunks, norm_bytes = norm_pitch * chunks;
    gpu::Buffer upload(context, centroid_bytes + norm_bytes, 0, gpu::MemoryKind::Upload);
    auto* bytes = static_cast<uint8_t*>(upload.mapped());
    std::memset(bytes, 0, size_t(centroid_bytes));
    std::fill_n(reinterpret_cast<float*>(bytes + centroid_bytes), size_t(norm_bytes / 4),
                std::numeric_limits<float>::infinity());
    const size_t dims = size_t(vocabulary.dims);
    for (size_t c = 0; c < size_t(vocabulary.size()); ++c) {
        const size_t chunk = c / chunk_words_, within = c % chunk_words_;
        const float* centroid = vocabulary.centroids.data() + c * dims;
        std::memcpy(bytes + chunk * centroid_stride + within * dims * 4, centroid, dims * 4);
        float n2 = 0.0f;
        for (size_t d = 0; d < dims; ++d) n2 += centroid[d] * centroid[d];
        std::memcpy(bytes + centroid_bytes + chunk * norm_pitch + within * 4, &n2, 4);
    }
    centroids_ = gpu::Buffer(context, centroid_bytes, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, gpu::MemoryKind::DeviceLocal);
    norms_ = gpu::Buffer(context, norm_bytes, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, gpu::MemoryKind::DeviceLocal);
    context.submit_and_wait([&](VkCommandBuffer cmd) {
        VkBufferCopy centroids{0, 0, centroid_bytes}, norms_region{centroid_bytes, 0, norm_bytes};
        vkCmdCopyBuffer(cmd, upload.handle(), centroids_.handle(), 1, &centroids);
        vkCmdCopyBuffer(cmd, upload.handle(), norms_.handle(), 1, &norms_region);
    });
    for (uint32_t k = 0; k < chunks; ++k) {
        VkDescriptorSet set = chunk_layout_.allocate();
        chunk_layout_.write(set, 0, {centroids_.handle(), k * centroid_stride, centroid_stride});
        chunk_layout_.write(set, 1, {norms_.handle(), k * norm_pitch, norm_stride});
        chunk_sets_.push_back(set);
    }
}

std::vector<uint32_t> WordAssignerGpu::assign(std::span<const float> features) {
    const uint32_t dims = uint32_t(vocabulary_.dims), quads = dims / 4;
    const uint32_t count = uint32_t(features.size() / dims);
    if (count == 0) return {};
    gpu::Buffer input(context_, VkDeviceSize(count) * dims * 4, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT,
                      gpu::MemoryKind::Upload);
    std::memcpy(input.mapped(), features.data(), size_t(count) * dims * 4);
    gpu::Buffer words(context_, VkDeviceSize(count) * 4, 0, gpu::MemoryKind::Readback);
    gpu::Buffer scores(context_, VkDeviceSize(count) * 4, 0, gpu::MemoryKind::DeviceLocal);

    // The features go in ranges that one texel-buffer view and one dispatch (the grid's x
    // limit) can hold, each range with its own view and set.
    const uint32_t per_range =
        std::min<uint32_t>(65535u * 64u * kPerLane, gpu::descriptor_limits(context_).texel_elements / quads);
    const uint32_t ranges = (count + per_range - 1) / per_range;
    gpu::DescriptorSets feature_sets(context_, {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER}, ranges);
    std::vector<gpu::UniqueBufferView> views;
    std::vector<VkDescriptorSet> range_sets;
    for (uint32_t r = 0; r < ranges; ++r) {
        const uint32_t n = std::min(per_range, count - r * per_range);
        views.push_back(gpu::create_texel_view(context_, input, VK_FORMAT_R32G32B32A32_SFLOAT,
                                               VkDeviceSize(r) * per_range * dims * 4, VkDeviceSize(n) * dims * 4));
        range_sets.push_back(feature_sets.allocate());
        feature_sets.write(range_sets.back(), 0, views.back().get());
    }

    gpu::GpuTimer timer(context_, 2);
    context_.submit_and_wait([&](VkCommandBuffer cmd) {
        // The centroid upload of the constructor finished before this submission began.
        timer.reset(cmd);
        timer.stamp(cmd, 0, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT);
        for (uint32_t r = 0; r < ranges; ++r) {
            const uint32_t base = r * per_range, n = std::min(per_range, count - base);
            if (r > 0) gpu::compute_to_compute_barrier(cmd);
            record(cmd, {range_sets[r], words.address() + VkDeviceSize(base) * 4,
                         scores.address() + VkDeviceSize(base) * 4, n});
        }
        timer.stamp(cmd, 1, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    });
    gpu_ms_ = timer.read_ms(2)[1];
    words.invalidate();
    const auto* w = static_cast<const uint32_t*>(words.mapped());
    return std::vector<uint32_t>(w, w + count);
}

void WordAssignerGpu::record(VkCommandBuffer cmd, const AssignTarget& target) const {
    const uint32_t vocabulary_size = uint32_t(vocabulary_.size());
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.layout.get(), 1, 1, &target.features, 0,
                            nullptr);
    for (uint32_t k = 0; k < chunk_sets_.size(); ++k) {
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.layout.get(), 0, 1, &chunk_sets_[k], 0,
                                nullptr);
        for (uint32_t group = 0; group < chunk_words_; group += kGroupWords) {
            const uint32_t first_word = k * chunk_words_ + group;
            if (first_word >= vocabulary_size) break;
            // Each group reads the best words the one before it wrote.
            if (first_word > 0) gpu::compute_to_compute_barrier(cmd);
            gpu_layout::AssignPush push{
                target.words, target.scores, target.count_ref, target.count, first_word, group, 0};
            vkCmdPushConstants(cmd, pipeline_.layout.get(), VK_SHADER_STAGE_ALL, 0, sizeof(push), &push);
            if (target.indirect != VK_NULL_HANDLE)
                vkCmdDispatchIndirect(cmd, target.indirect, target.indirect_offset);
            else
                vkCmdDispatch(cmd, (target.count + kFeaturesPerGroup - 1) / kFeaturesPerGroup, 1, 1);
        }
    }
    gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_HOST_BIT,
                        VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_HOST_READ_BIT);
}

}  // namespace s2d::index
