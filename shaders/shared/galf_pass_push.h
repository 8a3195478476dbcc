// Push constants of shaders/galf_{occupancy,compact,load,describe}.comp.glsl and
// engine/features/feature_pass_gpu.cpp: the GALF stages of the fused feature pass, which keep
// every intermediate on the device.
#ifndef S2D_SHADERS_SHARED_GALF_PASS_PUSH_H
#define S2D_SHADERS_SHARED_GALF_PASS_PUSH_H

#ifdef __cplusplus
#include <cstdint>
namespace s2d::gpu_layout {
using uint = uint32_t;
#else
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#endif

// Set 0 of these kernels: binding 0 the thinned images, bit-packed (bit_image.h) as R32_UINT
// texels; binding 1 the GALF batch's response maps as R32_SFLOAT texels; binding 2 their
// summed-area tables (doubles) as R32G32_UINT texels.
struct GalfPassPush {
    uint64_t occupied;     // images by keypoints uints: 1 where the patch holds a line pixel
    uint64_t ranks;        // images by keypoints uints: a kept keypoint's place in its image
    uint64_t counts;       // images uints: kept keypoints
    uint64_t bases;        // images uints: each image's first descriptor slot
    uint64_t total;        // 4 uints: all kept keypoints, then the assignment's indirect dispatch
    uint64_t spectrum;     // batch by size^2 complex (vec2): the transform's input
    uint64_t descriptors;  // slots by dims floats
    uint64_t dropped;      // slots uints: 1 where every response of the patch is zero
    uint64_t geometry;     // ints: GalfGeometry's patch_lo, patch_hi (grid each), cell_lo, cell_hi (grid * cells each)
    uint64_t tables;       // batch by orientations summed-area tables of (response_size + 1)^2 doubles, a row and a
                           // column of zeros in front (GalfExtractor::describe's)
    uint size;             // images are size x size pixels
    uint words_per_row;    // of a bit-packed row
    uint grid;             // grid x grid keypoints
    uint response_size;    // response maps are response_size^2
    uint images;           // in the run
    uint first;            // the GALF batch's first image
    uint batch;            // slots of the GALF batch
    uint per_group;        // features one assignment workgroup takes
    uint pass;             // galf_compact: 0 ranks per image, 1 bases and total; galf_integral: 0 rows, 1 columns
    uint orientations;     // response maps an image
};

#ifdef __cplusplus
}  // namespace s2d::gpu_layout
#endif

#endif
