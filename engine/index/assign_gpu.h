#pragma once
// Word assignment (vocabulary.h's assign_words) on the GPU: one invocation per feature, a
// brute-force scan of the vocabulary. Agrees with the CPU except where two words are equally
// near to within float rounding (tests/index_gpu_test.cpp measures how often).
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
    double gpu_ms_ = 0.0;
};

}  // namespace s2d::index
