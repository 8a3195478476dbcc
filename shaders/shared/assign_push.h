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

// The vocabulary is cut into chunks that fit one uniform buffer each (set 0: binding 0 the
// chunk's centroids, binding 1 their squared norms); the features are a texel buffer (set 1).
// One dispatch scans a group of S2D_ASSIGN_GROUP_WORDS words of the bound chunk and carries
// each feature's best word and score so far in `words` and `scores` to the next dispatch.
#define S2D_ASSIGN_GROUP_WORDS 16
// Features each invocation scans at once.
#define S2D_ASSIGN_PER_LANE 8
struct AssignPush {
    uint64_t words;      // count uints: the nearest word so far, then the nearest word
    uint64_t scores;     // count floats: the best score so far (read when first_word > 0)
    uint64_t count_ref;  // when not 0: a uint on the device that holds the count (a pass that
                         // computes it there), and `count` is only the buffers' capacity
    uint count;          // features in the bound texel buffer
    uint first_word;     // the group's first word in the vocabulary
    uint chunk_word;     // the group's first word within the bound chunk
    uint pad;
};

#ifdef __cplusplus
}  // namespace s2d::gpu_layout
#endif

#endif
