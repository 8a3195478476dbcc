#include "engine/index/score_gpu.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "engine/gpu/image.h"
#include "shaders/shared/score_push.h"

namespace s2d::index {
namespace {

static_assert(sizeof(gpu_layout::ScorePush) == 16);

// A buffer of `count` 4-byte values (at least one, so its texel view is never empty) filled
// from the host.
template <typename T>
gpu::Buffer upload(gpu::Context& context, const std::vector<T>& values, VkBufferUsageFlags usage) {
    static_assert(sizeof(T) == 4);
    gpu::Buffer buffer(context, VkDeviceSize(std::max<size_t>(values.size(), 1)) * 4, usage, gpu::MemoryKind::Upload);
    if (!values.empty()) std::memcpy(buffer.mapped(), values.data(), values.size() * 4);
    return buffer;
}

}  // namespace

HistogramScorerGpu::HistogramScorerGpu(gpu::Context& context, std::span<const SparseHistogram> images)
    : context_(context),
      images_(uint32_t(images.size())),
      sets_(context, std::vector<VkDescriptorType>(4, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER), 1) {
    if (!context.has_float64())
        throw std::invalid_argument("GPU histogram scoring needs 64-bit floats in shaders (shaderFloat64)");
    std::vector<uint32_t> first{0}, words;
    std::vector<float> weights;
    for (const SparseHistogram& h : images) {
        words.insert(words.end(), h.words.begin(), h.words.end());
        weights.insert(weights.end(), h.weights.begin(), h.weights.end());
        first.push_back(uint32_t(words.size()));
        norms_.push_back(h.norm);
        if (!h.words.empty()) words_ = std::max(words_, h.words.back() + 1);
    }
    const size_t limit = gpu::descriptor_limits(context).texel_elements;
    if (words.size() > limit || first.size() > limit)
        throw std::invalid_argument("GPU histogram scoring: " + std::to_string(words.size()) +
                                    " entries exceed the device's texel buffers");
    gpu::ComputeOptions options;
    options.set_layouts = {sets_.layout()};
    pipeline_ = gpu::create_compute_pipeline(context, "score_histograms.comp", sizeof(gpu_layout::ScorePush), options);
    const VkBufferUsageFlags texels = VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT;
    first_entry_ = upload(context, first, texels);
    entry_word_ = upload(context, words, texels);
    entry_weight_ = upload(context, weights, texels);
    query_ = upload(context, std::vector<float>(std::max<uint32_t>(words_, 1), 0.0f), texels);
    dots_ = gpu::Buffer(context, VkDeviceSize(std::max<uint32_t>(images_, 1)) * 8, 0, gpu::MemoryKind::Readback);
    set_ = sets_.allocate();
    const gpu::Buffer* buffers[4] = {&first_entry_, &entry_word_, &entry_weight_, &query_};
    const VkFormat formats[4] = {VK_FORMAT_R32_UINT, VK_FORMAT_R32_UINT, VK_FORMAT_R32_SFLOAT, VK_FORMAT_R32_SFLOAT};
    for (uint32_t b = 0; b < 4; ++b) {
        views_.push_back(gpu::create_texel_view(context, *buffers[b], formats[b], 0, buffers[b]->size()));
        sets_.write(set_, b, views_.back().get());
    }
}

std::vector<double> HistogramScorerGpu::dots(const SparseHistogram& q) {
    if (images_ == 0) return {};
    // The query as a dense row of weights; words no image has cannot score and are left out.
    auto* dense = static_cast<float*>(query_.mapped());
    std::fill_n(dense, std::max<uint32_t>(words_, 1), 0.0f);
    for (size_t i = 0; i < q.words.size(); ++i)
        if (q.words[i] < words_) dense[q.words[i]] = q.weights[i];
    gpu_layout::ScorePush push{dots_.address(), images_, 0};
    context_.submit_and_wait([&](VkCommandBuffer cmd) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline.get());
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.layout.get(), 0, 1, &set_, 0, nullptr);
        vkCmdPushConstants(cmd, pipeline_.layout.get(), VK_SHADER_STAGE_ALL, 0, sizeof(push), &push);
        vkCmdDispatch(cmd, (images_ + 63) / 64, 1, 1);
        gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    dots_.invalidate();
    const auto* d = static_cast<const double*>(dots_.mapped());
    return std::vector<double>(d, d + images_);
}

std::vector<Match> HistogramScorerGpu::query(const SparseHistogram& q, size_t top) {
    if (q.norm <= 0.0) return {};
    std::vector<double> dot = dots(q);
    // As InvertedIndex::query: a zero sum means "shares no word"; the best kept while scanning.
    std::vector<Match> matches;
    matches.reserve(std::min(top, dot.size()) * 2 + 16);
    for (uint32_t i = 0; i < dot.size(); ++i) {
        if (dot[i] == 0.0) continue;
        matches.push_back({i, dot[i] / (q.norm * norms_[i])});
        if (matches.size() >= 2 * top + 16) rank(matches, top);
    }
    rank(matches, top);
    return matches;
}

}  // namespace s2d::index
