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

namespace s2d::index {

class WordAssignerGpu {
public:
    // `dims` must be a multiple of 4.
    WordAssignerGpu(gpu::Context& context, const Vocabulary& vocabulary);
    std::vector<uint32_t> assign(std::span<const float> features);
    double last_gpu_ms() const { return gpu_ms_; }

private:
    gpu::Context& context_;
    Vocabulary vocabulary_;
    uint32_t chunk_words_ = 0;
    gpu::DescriptorSets chunk_layout_;         // set 0: a chunk's centroids and norms
    gpu::DescriptorSets feature_layout_;       // set 1: the features (only its layout is used)
    std::vector<VkDescriptorSet> chunk_sets_;  // one per chunk of chunk_words_ words
    gpu::Pipeline pipeline_;
    gpu::Buffer centroids_;                    // chunk by chunk, each padded to the full range
    gpu::Buffer norms_;
    double gpu_ms_ = 0.0;
};

}  // namespace s2d::index
