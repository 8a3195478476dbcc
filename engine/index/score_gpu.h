#pragma once
// Histogram scoring on the GPU: the TF-IDF cosine of a query against every indexed image (a
// view's drawings), one invocation per image, ranked as InvertedIndex::query ranks. The sums
// are the CPU index's bit for bit (shaders/score_histograms.comp.glsl says why), so the
// ranking is identical (tests/index_gpu_test.cpp). Needs 64-bit floats in shaders.
#include <span>
#include <vector>

#include "engine/gpu/buffer.h"
#include "engine/gpu/context.h"
#include "engine/gpu/descriptor_sets.h"
#include "engine/gpu/pipeline.h"
#include "engine/index/inverted_index.h"
#include "engine/index/tfidf.h"

namespace s2d::index {

class HistogramScorerGpu {
public:
    // Uploads the images once; image ids are their positions in `images`.
    HistogramScorerGpu(gpu::Context& context, std::span<const SparseHistogram> images);

    // <q, h_i> for every image i (0 where they share no word).
    std::vector<double> dots(const SparseHistogram& q);
    // The best `top` images by cosine similarity, as InvertedIndex::query gives them.
    std::vector<Match> query(const SparseHistogram& q, size_t top);

private:
    gpu::Context& context_;
    uint32_t images_ = 0;
    uint32_t words_ = 0;  // one past the largest word of any image
    std::vector<double> norms_;
    gpu::DescriptorSets sets_;
    gpu::Pipeline pipeline_;
    gpu::Buffer first_entry_, entry_word_, entry_weight_, query_, dots_;
    std::vector<gpu::UniqueBufferView> views_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace s2d::index
