#pragma once
// Zhang-Suen thinning of a batch of line images on the GPU: the sub-iterations of
// skeleton.h as compute passes over every image at once, on bit-packed rows (an invocation
// walks a 32-pixel column of a 32-row strip), two iterations to a submission, repeated until a
// whole iteration removes nothing from any image. Equal to skeletonize() bit for bit.
#include <functional>
#include <span>
#include <vector>

#include "engine/features/line_image.h"
#include "engine/gpu/buffer.h"
#include "engine/gpu/context.h"
#include "engine/gpu/descriptor_sets.h"
#include "engine/gpu/pipeline.h"

namespace s2d::features {

class SkeletonGpu {
public:
    explicit SkeletonGpu(gpu::Context& context);
    // All images must have the same size. `iterations`: as SkeletonReport's, the most any
    // image of the batch took.
    std::vector<LineImage> skeletonize(std::span<const LineImage> images, int* iterations = nullptr);

    // For passes that keep their data on the device (feature_pass_gpu.h). The most images of
    // width x height one thin_resident() may take (one texel buffer, one dispatch's grid):
    size_t images_per_run(int width, int height) const;
    // Thins `count` bit-packed images (bit_image.h's layout, one after another) in place in
    // `images`, with `scratch` of the same size; both need uniform-texel-buffer usage. `first`
    // records into the first submission, before the passes (e.g. the upload into `images`);
    // the passes end with a barrier that makes their writes visible to compute shaders and
    // copies. Returns the iterations (the most any image took).
    int thin_resident(const gpu::Buffer& images, const gpu::Buffer& scratch, uint32_t count, int width, int height,
                      const std::function<void(VkCommandBuffer)>& first = {});

private:
    // One run over images that fit one texel buffer; returns its iteration count.
    int thin_chunk(std::span<const LineImage> images, std::vector<LineImage>& out);

    gpu::Context& context_;
    gpu::DescriptorSets source_layout_;  // set 0: the source texel buffer
    gpu::Pipeline pipeline_;
};

}  // namespace s2d::features
