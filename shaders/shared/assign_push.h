// Push constants of shaders/assign_words.comp.glsl and engine/index/assign_gpu.cpp.
#ifndef S2D_SHADERS_SHARED_ASSIGN_PUSH_H
#define S2D_SHADERS_SHARED_ASSIGN_PUSH_H

#ifdef __cplusplus
#include <cstdint>
namespace s2d::gpu_layout {
using uint = uint32_t;
#endif

// The most feature dimensions the shader holds in registers (GALF's 4 x 4 cells x 4).
#define S2D_ASSIGN_MAX_DIMS 64

struct AssignPush {
    uint64_t features;   // count by dims floats
    uint64_t centroids;  // words by dims floats
    uint64_t norms;      // words floats: |c|^2, summed in dimension order as the CPU does
    uint64_t words;      // count uints: the nearest word of each feature
    uint count;
    uint word_count;
    uint dims;           // a multiple of 4, at most S2D_ASSIGN_MAX_DIMS
    uint pad;
};

#ifdef __cplusplus
}  // namespace s2d::gpu_layout
#endif

#endif
