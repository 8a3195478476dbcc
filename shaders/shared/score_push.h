// Push constants of shaders/score_histograms.comp.glsl and engine/index/score_gpu.cpp.
#ifndef S2D_SHADERS_SHARED_SCORE_PUSH_H
#define S2D_SHADERS_SHARED_SCORE_PUSH_H

#ifdef __cplusplus
#include <cstdint>
namespace s2d::gpu_layout {
using uint = uint32_t;
#endif

// Set 0: binding 0 each image's first entry (images + 1 uints), binding 1 the entries' words,
// binding 2 their weights, binding 3 the query's weight of every word (0 for words it lacks);
// all texel buffers.
struct ScorePush {
    uint64_t dots;  // images doubles: <query, image>
    uint images;
    uint pad;
};

#ifdef __cplusplus
}  // namespace s2d::gpu_layout
#endif

#endif
