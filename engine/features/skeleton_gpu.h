#pragma once
// Zhang-Suen thinning of a batch of line images on the GPU: the sub-iterations of
// skeleton.h as compute passes over every image at once, on bit-packed rows (an invocation
// walks a 32-pixel column of a 32-row strip), two iterations to a submission, repeated until a
// whole iteration removes nothing from any image. Equal to skeletonize() bit for bit.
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

private:
    // One run over images that fit one texel buffer; returns its iteration count.
    int thin_chunk(std::span<const LineImage> images, std::vector<LineImage>& out);

    gpu::Context& context_;
    gpu::DescriptorSets source_layout_;  // set 0: the source texel buffer
    gpu::Pipeline pipeline_;
};

}  // namespace s2d::features
