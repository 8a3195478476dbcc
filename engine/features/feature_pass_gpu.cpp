#include "engine/features/feature_pass_gpu.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "engine/features/bit_image.h"
#include "engine/features/galf_gpu.h"
#include "engine/features/skeleton_gpu.h"
#include "engine/gpu/buffer.h"
#include "engine/gpu/descriptor_sets.h"
#include "engine/gpu/image.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/timer.h"
#include "engine/index/assign_gpu.h"
#include "shaders/shared/galf_pass_push.h"

namespace s2d::features {
namespace {

static_assert(sizeof(gpu_layout::GalfPassPush) == 120);
static_assert(sizeof(double) == 8);

// Drawings per run: the packed descriptors of a run are allocated for every keypoint kept
// (256 KiB a drawing with GALF's 1024 keypoints of 64 floats), so a run stays near 64 MiB.
constexpr size_t kMostDrawingsPerRun = 256;

uint32_t groups(size_t invocations) { return uint32_t((invocations + 63) / 64); }

// Timestamps of the fused submission: its start, after selecting the keypoints, after each GALF
// batch's load, transform, tables and descriptors, and at its end.
enum Stamp : uint32_t { kStart, kSelected, kFirstBatch };
constexpr uint32_t kStampsPerBatch = 4;

std::string milliseconds(const char* name, double ms) {
    char text[64];
    std::snprintf(text, sizeof text, "%s %.0f ms", name, ms);
    return text;
}

}  // namespace

struct FeaturePassGpu::Kernels {
    gpu::DescriptorSets images_layout;   // set 0 of the GALF pass kernels
    gpu::DescriptorSets feature_layout;  // the assignment's set 1: the packed descriptors
    VkDescriptorSet images_set, feature_set;
    gpu::Pipeline occupancy, compact, load, integral, describe;
    gpu::Buffer geometry;  // GalfGeometry's four tables, one after another
    gpu::Buffer tables;    // the GALF batch's summed-area tables
    gpu::UniqueBufferView maps_view, tables_view;

    explicit Kernels(gpu::Context& context)
        : images_layout(context,
                        {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER,
                         VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER},
                        1),
          feature_layout(context, {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER}, 1),
          images_set(images_layout.allocate()),
          feature_set(feature_layout.allocate()) {}
};

FeaturePassGpu::FeaturePassGpu(gpu::Context& context, SkeletonGpu& thin, GalfGpu& gabor)
    : context_(context), thin_(thin), gabor_(gabor), kernels_(std::make_unique<Kernels>(context)) {
    const GalfExtractor& galf = gabor.cpu();
    const GalfParams& params = galf.params();
    const int n = galf.image_size();
    const size_t keypoints = size_t(params.grid) * size_t(params.grid);
    const gpu::DescriptorLimits limits = gpu::descriptor_limits(context);
    const size_t m = size_t(galf.response_size());
    const size_t maps = size_t(gabor.batch()) * size_t(params.orientations);
    if (!context.has_float64())
        throw std::invalid_argument(
            "the fused feature pass needs shaderFloat64 (its descriptors are summed in double)");
    if (n % 2 != 0) throw std::invalid_argument("the fused feature pass needs an even image size");
    if (params.dims() % 4 != 0 || maps * (m + 1) * (m + 1) > limits.texel_elements)
        throw std::invalid_argument(
            "the fused feature pass needs descriptors of a multiple of 4 values and a GALF batch that fits one texel "
            "buffer");
    per_run_ = std::min({kMostDrawingsPerRun, thin.images_per_run(n, n),
                         std::max<size_t>(1, limits.texel_elements / (keypoints * size_t(params.dims() / 4)))});

    Kernels& k = *kernels_;
    gpu::ComputeOptions options;
    options.set_layouts = {k.images_layout.layout()};
    const uint32_t push = sizeof(gpu_layout::GalfPassPush);
    k.occupancy = gpu::create_compute_pipeline(context, "galf_occupancy.comp", push, options);
    k.compact = gpu::create_compute_pipeline(context, "galf_compact.comp", push, options);
    k.load = gpu::create_compute_pipeline(context, "galf_load.comp", push, options);
    k.integral = gpu::create_compute_pipeline(context, "galf_integral.comp", push, options);
    options.specialization = {uint32_t(params.cells), uint32_t(params.orientations)};
    k.describe = gpu::create_compute_pipeline(context, "galf_describe.comp", push, options);

    const GalfGeometry& g = galf.geometry();
    std::vector<int> table;
    for (const std::vector<int>* part : {&g.patch_lo, &g.patch_hi, &g.cell_lo, &g.cell_hi})
        table.insert(table.end(), part->begin(), part->end());
    k.geometry = gpu::Buffer(context, table.size() * sizeof(int), 0, gpu::MemoryKind::Upload);
    std::memcpy(k.geometry.mapped(), table.data(), table.size() * sizeof(int));

    // The tables' first row and column are zero and never written: cleared once here.
    const VkDeviceSize table_bytes = VkDeviceSize(maps * (m + 1) * (m + 1) * sizeof(double));
    k.tables =
        gpu::Buffer(context, table_bytes, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, gpu::MemoryKind::DeviceLocal);
    context.submit_and_wait([&](VkCommandBuffer cmd) { vkCmdFillBuffer(cmd, k.tables.handle(), 0, VK_WHOLE_SIZE, 0); });
    const gpu::Buffer& responses = gabor.response_maps();
    k.maps_view = gpu::create_texel_view(context, responses, VK_FORMAT_R32_SFLOAT, 0, responses.size());
    k.tables_view = gpu::create_texel_view(context, k.tables, VK_FORMAT_R32G32_UINT, 0, table_bytes);
}

FeaturePassGpu::~FeaturePassGpu() = default;

std::string FeaturePassTimes::summary() const {
    std::string s;
    for (auto [name, ms] : {std::pair{"thin", thin_ms},
                            {"select", select_ms},
                            {"load", load_ms},
                            {"transform", transform_ms},
                            {"tables", tables_ms},
                            {"describe", describe_ms},
                            {"assign", assign_ms}})
        s += (s.empty() ? "" : ", ") + milliseconds(name, ms);
    return s;
}

FeaturePassResult FeaturePassGpu::run(const std::vector<LineImage>& drawings, const index::WordAssignerGpu& assign,
                                      bool with_features) {
    const int n = gabor_.cpu().image_size();
    for (size_t i = 0; i < drawings.size(); ++i)
        if (drawings[i].width != n || drawings[i].height != n)
            throw std::invalid_argument("feature pass: drawing " + std::to_string(i) + " is " +
                                        std::to_string(drawings[i].width) + "x" + std::to_string(drawings[i].height) +
                                        ", not " + std::to_string(n) + "x" + std::to_string(n));
    if (assign.vocabulary().dims != gabor_.cpu().params().dims())
        throw std::invalid_argument("feature pass: the vocabulary's dimensions are not GALF's");
    FeaturePassResult out;
    times_ = {};
    for (size_t first = 0; first < drawings.size(); first += per_run_)
        run_chunk(drawings.data() + first, std::min(per_run_, drawings.size() - first), assign, with_features, out);
    return out;
}

void FeaturePassGpu::run_chunk(const LineImage* drawings, size_t count, const index::WordAssignerGpu& assign,
                               bool with_features, FeaturePassResult& out) {
    Kernels& k = *kernels_;
    const GalfExtractor& galf = gabor_.cpu();
    const GalfParams& params = galf.params();
    const int n = galf.image_size();
    const uint32_t per_row = words_per_row(n), images = uint32_t(count);
    const uint32_t keypoints = uint32_t(params.grid * params.grid), dims = uint32_t(params.dims());
    const size_t words_per_image = size_t(per_row) * size_t(n);
    const size_t slots = size_t(images) * keypoints;  // every keypoint could be kept
    const VkDeviceSize bit_bytes = VkDeviceSize(words_per_image) * images * 4;
    const gpu::MemoryKind inspect = with_features ? gpu::MemoryKind::Readback : gpu::MemoryKind::DeviceLocal;

    gpu::Buffer staging(context_, bit_bytes, 0, gpu::MemoryKind::Upload);
    gpu::Buffer bits(context_, bit_bytes, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, gpu::MemoryKind::DeviceLocal);
    gpu::Buffer scratch(context_, bit_bytes, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, gpu::MemoryKind::DeviceLocal);
    gpu::Buffer occupied(context_, slots * 4, 0, inspect);
    gpu::Buffer ranks(context_, slots * 4, 0, gpu::MemoryKind::DeviceLocal);
    gpu::Buffer counts(context_, VkDeviceSize(images) * 4, 0, gpu::MemoryKind::Readback);
    gpu::Buffer bases(context_, VkDeviceSize(images) * 4, 0, gpu::MemoryKind::DeviceLocal);
    gpu::Buffer total(context_, 16, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, gpu::MemoryKind::DeviceLocal);
    gpu::Buffer descriptors(context_, slots * dims * 4, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, inspect);
    gpu::Buffer dropped(context_, slots * 4, 0, gpu::MemoryKind::Readback);
    gpu::Buffer words(context_, slots * 4, 0, gpu::MemoryKind::Readback);
    gpu::Buffer scores(context_, slots * 4, 0, gpu::MemoryKind::DeviceLocal);
    auto* up = static_cast<uint32_t*>(staging.mapped());
    for (uint32_t i = 0; i < images; ++i) pack_bits(drawings[i], up + size_t(i) * words_per_image);

    gpu::UniqueBufferView bits_view = gpu::create_texel_view(context_, bits, VK_FORMAT_R32_UINT, 0, bit_bytes);
    gpu::UniqueBufferView features_view =
        gpu::create_texel_view(context_, descriptors, VK_FORMAT_R32G32B32A32_SFLOAT, 0, descriptors.size());
    k.images_layout.write(k.images_set, 0, bits_view.get());
    k.images_layout.write(k.images_set, 1, k.maps_view.get());
    k.images_layout.write(k.images_set, 2, k.tables_view.get());
    k.feature_layout.write(k.feature_set, 0, features_view.get());

    const auto thin_start = std::chrono::steady_clock::now();
    thin_.thin_resident(bits, scratch, images, n, n, [&](VkCommandBuffer cmd) {
        VkBufferCopy region{0, 0, bit_bytes};
        vkCmdCopyBuffer(cmd, staging.handle(), bits.handle(), 1, &region);
    });
    times_.thin_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - thin_start).count();

    gpu_layout::GalfPassPush push{occupied.address(),
                                  ranks.address(),
                                  counts.address(),
                                  bases.address(),
                                  total.address(),
                                  gabor_.spectrum().address(),
                                  descriptors.address(),
                                  dropped.address(),
                                  k.geometry.address(),
                                  k.tables.address(),
                                  uint32_t(n),
                                  per_row,
                                  uint32_t(params.grid),
                                  uint32_t(galf.response_size()),
                                  images,
                                  0,
                                  gabor_.batch(),
                                  index::WordAssignerGpu::kFeaturesPerGroup,
                                  0,
                                  uint32_t(params.orientations)};
    const uint32_t m = uint32_t(galf.response_size()), maps = gabor_.batch() * uint32_t(params.orientations);
    const uint32_t batch = gabor_.batch();
    // GalfGpu's and VkFFT's kernels bind their own layouts, so set 0 is bound before each dispatch.
    auto dispatch = [&](VkCommandBuffer cmd, const gpu::Pipeline& p, uint32_t x, uint32_t y = 1, uint32_t z = 1) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline.get());
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout.get(), 0, 1, &k.images_set, 0, nullptr);
        vkCmdPushConstants(cmd, p.layout.get(), VK_SHADER_STAGE_ALL, 0, sizeof(push), &push);
        vkCmdDispatch(cmd, x, y, z);
        gpu::compute_to_compute_barrier(cmd);
    };
    const uint32_t batches = (images + batch - 1) / batch;
    const uint32_t stamps = kFirstBatch + batches * kStampsPerBatch + 1;
    gpu::GpuTimer timer(context_, stamps);
    auto stamp = [&](VkCommandBuffer cmd, uint32_t index) {
        timer.stamp(cmd, index, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT);
    };
    context_.submit_and_wait([&](VkCommandBuffer cmd) {
        timer.reset(cmd);
        stamp(cmd, kStart);
        dispatch(cmd, k.occupancy, groups(keypoints), images);
        push.pass = 0;
        dispatch(cmd, k.compact, groups(images));
        push.pass = 1;
        dispatch(cmd, k.compact, 1);
        stamp(cmd, kSelected);
        for (uint32_t b = 0; b < batches; ++b) {
            const uint32_t at = kFirstBatch + b * kStampsPerBatch;
            push.first = b * batch;
            dispatch(cmd, k.load, uint32_t(n / 2 + 31) / 32, uint32_t(n), batch);
            stamp(cmd, at);
            gabor_.record_transform(cmd);
            gpu::compute_to_compute_barrier(cmd);
            stamp(cmd, at + 1);
            push.pass = 0;
            dispatch(cmd, k.integral, groups(m), maps);
            push.pass = 1;
            dispatch(cmd, k.integral, groups(m), maps);
            stamp(cmd, at + 2);
            dispatch(cmd, k.describe, groups(keypoints), batch);
            stamp(cmd, at + 3);
        }
        // The assignment's dispatch size is the total the compaction wrote.
        gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                            VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_READ_BIT);
        assign.record(cmd, {k.feature_set, words.address(), scores.address(), uint32_t(slots), total.address(),
                            total.handle(), 4});
        gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
        stamp(cmd, stamps - 1);
    });
    {
        const std::vector<double> ms = timer.read_ms(stamps);
        auto at = [&](uint32_t index) { return ms[index]; };  // ms[kStart] is 0
        times_.select_ms += at(kSelected);
        uint32_t previous = kSelected;
        for (uint32_t b = 0; b < batches; ++b) {
            const uint32_t first = kFirstBatch + b * kStampsPerBatch;
            times_.load_ms += at(first) - at(previous);
            times_.transform_ms += at(first + 1) - at(first);
            times_.tables_ms += at(first + 2) - at(first + 1);
            times_.describe_ms += at(first + 3) - at(first + 2);
            previous = first + 3;
        }
        times_.assign_ms += at(stamps - 1) - at(previous);
    }

    for (const gpu::Buffer* b : {&counts, &dropped, &words, &occupied, &descriptors})
        if (b->mapped()) b->invalidate();
    const auto* kept = static_cast<const uint32_t*>(counts.mapped());
    const auto* is_dropped = static_cast<const uint32_t*>(dropped.mapped());
    const auto* word = static_cast<const uint32_t*>(words.mapped());
    size_t base = 0;
    for (uint32_t i = 0; i < images; ++i) {
        std::vector<uint16_t> w;
        w.reserve(kept[i]);
        for (uint32_t r = 0; r < kept[i]; ++r)
            if (!is_dropped[base + r]) w.push_back(uint16_t(word[base + r]));
        out.words.push_back(std::move(w));
        if (with_features) {
            const auto* flag = static_cast<const uint32_t*>(occupied.mapped()) + size_t(i) * keypoints;
            const auto* values = static_cast<const float*>(descriptors.mapped());
            GalfFeatures f;
            f.dims = int(dims);
            uint32_t r = 0;
            for (uint32_t kp = 0; kp < keypoints; ++kp) {
                if (!flag[kp]) continue;
                const size_t slot = base + r++;
                if (is_dropped[slot]) continue;
                f.keypoints.push_back(kp);
                f.values.insert(f.values.end(), values + slot * dims, values + (slot + 1) * dims);
            }
            f.empty_patches = int(keypoints - f.keypoints.size());
            out.features.push_back(std::move(f));
        }
        base += kept[i];
    }
}

}  // namespace s2d::features
