// Push constants of shaders/shaded_mesh.{vert,frag}.glsl and engine/render/shaded_gpu.cpp.
#ifndef S2D_SHADERS_SHARED_SHADED_PUSH_H
#define S2D_SHADERS_SHARED_SHADED_PUSH_H

#ifdef __cplusplus
#include <glm/glm.hpp>
namespace s2d::gpu_layout {
using vec4 = glm::vec4;
#endif

struct ShadedPush {
    vec4 centre_radius;  // xyz: the picture's centre; w: object-space distance from it to the picture's edge
    vec4 right, up, toward;  // the view frame (xyz)
    vec4 light;          // xyz: toward the light, unit
    vec4 color;          // rgb: the mesh's colour (one draw per mesh)
};

#ifdef __cplusplus
}  // namespace s2d::gpu_layout
#else
layout(push_constant, std430) uniform PushBlock { ShadedPush pc; };
#endif

#endif
