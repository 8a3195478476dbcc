#pragma once
// Zhang-Suen thinning of a batch of line images on the GPU: the sub-iterations of
// skeleton.h as compute passes over every image at once, repeated until a whole iteration
// removes nothing from any image. Equal to skeletonize() bit for bit.
#include <span>
#include <vector>

#include "engine/features/line_image.h"
#include "engine/gpu/buffer.h"
#include "engine/gpu/context.h"
#include "engine/gpu/pipeline.h"

namespace s2d::features {

class SkeletonGpu {
public:
    explicit SkeletonGpu(gpu::Context& context);
    // All images must have the same size.
    std::vector<LineImage> skeletonize(std::span<const LineImage> images, int* iterations = nullptr);

private:
    gpu::Context& context_;
    gpu::Pipeline pipeline_;
};

}  // namespace s2d::features
