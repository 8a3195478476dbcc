#pragma once
// Thinning to one-pixel-wide lines: Zhang & Suen 1984, "A fast parallel algorithm for thinning
// digital patterns" (CACM 27(3)). Two sub-iterations, each deciding every pixel from the
// previous state alone, repeated until nothing changes; pixels outside the image count as
// background. The GPU version (skeleton_gpu.h) runs the same sub-iterations and gives the
// same result bit for bit.
#include "engine/features/line_image.h"

namespace s2d::features {

struct SkeletonReport {
    int iterations = 0;  // full iterations (two sub-iterations each), the last changing nothing
};

LineImage skeletonize(const LineImage& image, SkeletonReport* report = nullptr);

}  // namespace s2d::features
