#pragma once
// Word assignment (vocabulary.h's assign_words) on the GPU: one invocation per feature, a
// scan of the vocabulary in the CPU kernel's arithmetic (norm expansion, fused multiply-adds in
// dimension order), so its words are the CPU's AVX2 kernel's, ties included
// (tests/index_gpu_test.cpp).
#include <span>
#include <vector>

#include "engine/gpu/buffer.h"
#include "engine/gpu/context.h"
#include "engine/gpu/pipeline.h"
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
    gpu::Pipeline pipeline_;
    gpu::Buffer centroids_;
    gpu::Buffer norms_;
    double gpu_ms_ = 0.0;
};

}  // namespace s2d::index
