// Push constants of shaders/galf_*.comp.glsl and engine/features/galf_gpu.cpp.
#ifndef S2D_SHADERS_SHARED_GALF_PUSH_H
#define S2D_SHADERS_SHARED_GALF_PUSH_H

#ifdef __cplusplus
#include <cstdint>
namespace s2d::gpu_layout {
using uint = uint32_t;
#endif

struct GalfPush {
#ifdef __cplusplus
    uint64_t spectrum;   // images by n^2 complex (vec2): the forward transforms
    uint64_t filtered;   // images by orientations by m^2 complex
    uint64_t filters;    // orientations by m^2 float, FFT order of the m-grid
    uint64_t responses;  // images by orientations by m^2 float
#else
    uint64_t spectrum;
    uint64_t filtered;
    uint64_t filters;
    uint64_t responses;
#endif
    uint size;           // n: images are n x n
    uint response_size;  // m: responses are m x m (n / response_step)
    uint orientations;
    uint images;
    float scale;         // 1 / n^2: FFTs are unnormalised
    uint pad0;
    uint pad1;
    uint pad2;
};

#ifdef __cplusplus
}  // namespace s2d::gpu_layout
#endif

#endif
