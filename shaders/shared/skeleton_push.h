// Push constants of shaders/skeleton_zhang_suen.comp.glsl and engine/features/skeleton_gpu.cpp.
#ifndef S2D_SHADERS_SHARED_SKELETON_PUSH_H
#define S2D_SHADERS_SHARED_SKELETON_PUSH_H

#ifdef __cplusplus
#include <cstdint>
namespace s2d::gpu_layout {
using uint = uint32_t;
using uint64_ref = uint64_t;
#else
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#define uint64_ref uint64_t
#endif

// Images are bit-packed: row y of image i is words_per_row uints, pixel x in bit x % 32 of
// word x / 32. The source is the texel buffer bound at set 0, binding 0. An invocation
// thins one word column of a strip of S2D_SKELETON_STRIP_ROWS rows.
#define S2D_SKELETON_STRIP_ROWS 32
struct SkeletonPush {
    uint64_ref dst;      // count by height by words_per_row uints
    uint64_ref flags;    // iterations of the submission by count uints: 1 where the image lost a pixel
    uint64_ref live;     // count uints: 0 for an image already thinned (both buffers hold it)
    uint words_per_row;
    uint height;
    uint count;          // images
    uint pass;           // 0: first sub-iteration, 1: second
    uint iteration;      // which row of flags a removal sets
};

#ifdef __cplusplus
}  // namespace s2d::gpu_layout
#endif

#endif
