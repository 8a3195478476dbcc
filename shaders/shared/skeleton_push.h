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

struct SkeletonPush {
    uint64_ref src;    // count by height by width uints, 0 or 1
    uint64_ref dst;
    uint64_ref flags;  // one uint, set to 1 by any removal
    uint width;
    uint height;
    uint count;
    uint pass;         // 0: first sub-iteration, 1: second
};

#ifdef __cplusplus
}  // namespace s2d::gpu_layout
#endif

#endif
