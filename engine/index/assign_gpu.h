#pragma once
// Word assignment (vocabulary.h's assign_words) on the GPU: one invocation per feature, a
// scan of the vocabulary in the CPU kernel's arithmetic (norm expansion, fused multiply-adds in
// dimension order), so its words are the CPU's AVX2 kernel's, ties included
// (tests/index_gpu_test.cpp). The vocabulary is split into chunks of one uniform buffer each
// (64 KiB: 256 words of 64 dimensions), scanned by one dispatch each in one submission.
#include <span>
#include <vector>

#include "engine/gpu/buffer.h"
#include "engine/gpu/context.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/descriptor_sets.h"
#include "engine/index/vocabulary.h"
#include "shaders/shared/assign_push.h"

namespace s2d::index {

// What one recorded assignment reads and writes.
struct AssignTarget {
    VkDescriptorSet features = VK_NULL_HANDLE;  // a set whose binding 0 is the features as RGBA32F texels
    VkDeviceAddress words = 0, scores = 0;      // count uints and floats
    uint32_t count = 0;                         // features (the capacity, when count_ref is set)
    // A pass that computes the count on the device gives its address and an indirect dispatch
    // (VkDispatchIndirectCommand: ceil(count / kFeaturesPerGroup) groups) instead.
    VkDeviceAddress count_ref = 0;
    VkBuffer indirect = VK_NULL_HANDLE;
    VkDeviceSize indirect_offset = 0;
};

class WordAssignerGpu {
public:
    static constexpr uint32_t kFeaturesPerGroup = 64 * S2D_ASSIGN_PER_LANE;

    // `dims` must be a multiple of 4.
    WordAssignerGpu(gpu::Context& context, const Vocabulary& vocabulary);
    std::vector<uint32_t> assign(std::span<const float> features);
    double last_gpu_ms() const { return gpu_ms_; }

    const Vocabulary& vocabulary() const { return vocabulary_; }
    // Records the scan of the whole vocabulary; the features must be visible to compute
    // shaders. Ends with a barrier that makes words and scores visible to copies and the host.
    // A single range of features (at most descriptor_limits().texel_elements / (dims / 4)).
    void record(VkCommandBuffer cmd, const AssignTarget& target) const;

private:
    gpu::Context& context_;
    Vocabulary vocabulary_;
    uint32_t chunk_words_ = 0;
    gpu::DescriptorSets chunk_layout_;         // set 0: a chunk's centroids and norms
    gpu::DescriptorSets feature_layout_;       // set 1: the features (only its layout is used)
    std::vector<VkDescriptorSet> chunk_sets_;  // one per chunk of chunk_words_ words
    gpu::Pipeline pipeline_;
    gpu::Buffer centroids_;  // chunk by chunk, each padded to the full range
    gpu::Buffer norms_;
    double gpu_ms_ = 0.0;
};

}  // namespace s2d::index
