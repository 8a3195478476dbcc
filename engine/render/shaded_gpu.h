#pragma once
// The shaded pictures of render/shaded_cpu drawn with Vulkan: the same framing, label colours
// and two-sided Lambert light per face, rasterised with a depth buffer, optionally with
// multisampling (4 samples: anti-aliased edges). shaded_cpu stays the reference
// (tests/render_shaded_gpu_test: single-sampled, the two agree pixel for pixel but for the
// edges of triangles, where the rasterisation rules differ; multisampled, it agrees with the
// reference's supersampled picture).
//
// Outlines (a picture's `outlines`) are a second pass over its tile that reads the depth
// buffer, sample by sample, and blends a dark line where it steps: render/shaded_cpu's rule.
//
// Two ways out: `record` draws into a ShadedTarget inside a command buffer the caller submits
// (the studio draws its design panel and its thumbnail atlas in its frame and samples them
// where they are, with nothing read back); `render*` draw, wait and read back (pictures of
// `s2d design`, exports, tests). Several pictures can share one target as tiles, drawn in one
// pass. Meshes stay on the device between pictures (render/device_meshes). Not thread-safe:
// one renderer per thread.
#include <vector>

#include <memory>

#include "engine/gpu/buffer.h"
#include "engine/gpu/descriptor_sets.h"
#include "engine/gpu/image.h"
#include "engine/gpu/pipeline.h"
#include "engine/render/device_meshes.h"
#include "engine/render/shaded_painter.h"

namespace s2d::render {

// Where pictures are drawn: a colour image (multisampled, with a single-sampled image it is
// averaged into, when samples > 1) and a depth buffer, `tile` x `tile` pixels per picture,
// `columns` x `rows` tiles.
class ShadedTarget {
public:
    ShadedTarget() = default;
    ShadedTarget(gpu::Context& context, int tile, int columns, int rows, VkSampleCountFlagBits samples);
    int tile() const { return tile_; }
    int columns() const { return columns_; }
    int rows() const { return rows_; }
    uint32_t width() const { return uint32_t(tile_ * columns_); }
    uint32_t height() const { return uint32_t(tile_ * rows_); }
    VkSampleCountFlagBits samples() const { return samples_; }
    // The finished picture (sampled by the studio, copied by render*).
    const gpu::Image& picture() const { return samples_ == VK_SAMPLE_COUNT_1_BIT ? color_ : resolved_; }

private:
    friend class ShadedRendererGpu;
    int tile_ = 0, columns_ = 0, rows_ = 0;
    VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
    gpu::Image color_, resolved_, depth_;
    // The outline pass reads the depth buffer through this set.
    gpu::UniqueSampler sampler_;
    std::unique_ptr<gpu::DescriptorSets> depth_sets_;
    VkDescriptorSet depth_set_ = VK_NULL_HANDLE;
};

// What the picture image is left ready for after `record`.
enum class ShadedUse { Sampled, Copied };

class ShadedRendererGpu final : public ShadedPainter {
public:
    // `samples`: 1 (the reference's rasterisation) or 4 (anti-aliased).
    explicit ShadedRendererGpu(gpu::Context& context, VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);
    VkSampleCountFlagBits samples() const { return samples_; }

    // Records the pictures into `commands`, picture i in tile i (row by row) of `target`, the
    // rest of the target white. Meshes not on the device yet are uploaded first, in a
    // submission of their own that has finished when this returns.
    void record(VkCommandBuffer commands, ShadedTarget& target, const std::vector<ShadedPicture>& pictures,
                ShadedUse use);

    // render_shaded_framed's picture: size x size RGB on white.
    image::Image8 render_framed(const std::vector<ColoredMesh>& meshes, const contours::ViewFrame& view, int size,
                                glm::vec3 centre, float radius);
    // render_shaded's: framing the meshes' joint bounding sphere.
    image::Image8 render(const std::vector<ColoredMesh>& meshes, const contours::ViewFrame& view, int size);
    // Several size x size pictures drawn in one pass and read back together.
    std::vector<image::Image8> render_many(const std::vector<ShadedPicture>& pictures, int size);
    std::vector<image::Image8> paint(const std::vector<ShadedPicture>& pictures, int size) override {
        return render_many(pictures, size);
    }

    const DeviceMeshes& meshes() const { return meshes_; }

private:
    void record_outlines(VkCommandBuffer commands, ShadedTarget& target, const std::vector<ShadedPicture>& pictures);

    gpu::Context& context_;
    VkSampleCountFlagBits samples_;
    gpu::Pipeline pipeline_;
    gpu::DescriptorSets outline_layout_;  // the layout of ShadedTarget's depth set (no sets allocated)
    gpu::Pipeline outline_pipeline_;
    DeviceMeshes meshes_;
    ShadedTarget target_;  // render*'s
    gpu::Buffer readback_;
};

}  // namespace s2d::render
