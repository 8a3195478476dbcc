// Buffer layouts shared by GLSL and C++ (std430). Both sides include this file, so a field
// added here changes both; the C++ side pins every size with static_assert in
// engine/gpu/layouts.h.
#ifndef S2D_SHADERS_SHARED_LAYOUT_H
#define S2D_SHADERS_SHARED_LAYOUT_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace s2d::gpu_layout {
using vec4 = glm::vec4;
using uint = uint32_t;
// A buffer device address; in GLSL the field has the buffer-reference type.
#define S2D_REF(type) uint64_t
#else
#define S2D_REF(type) type
#endif

// One mesh vertex with its view-independent differential geometry (Rusinkiewicz 2004).
struct ContourVertex {
    vec4 position_k1;  // xyz position, w: first principal curvature
    vec4 normal_k2;    // xyz unit normal, w: second principal curvature
    vec4 dir1;         // xyz first principal direction (dir2 = normal x dir1), w: 1 on a sharp crease, else 0
    vec4 dcurv;        // curvature derivative tensor (a, b, c, d) in the (dir1, dir2) frame
};

// One view of the view sphere, orthographic.
struct ContourView {
    vec4 toward_camera;  // xyz unit direction from the object toward the camera
    vec4 right;          // xyz image +x in world space
    vec4 up;             // xyz image up in world space
};

// Per (view, vertex) view-dependent quantities.
struct ContourPerView {
    vec4 values;  // x: n.v, y: kr (scaled by sin^2 theta, same zero set), z: D_w kr test value, w: sin^2 theta
};

// One line segment to draw, in object space.
struct ContourSegment {
    vec4 a;  // xyz endpoint, w: view index (as float, exact for < 2^24)
    vec4 b;  // xyz endpoint, w: kind (0 silhouette, 1 suggestive contour, 2 boundary)
};

// Indirect draw arguments followed by the append counter of the segment pass.
struct ContourCounters {
    uint vertex_count;    // VkDrawIndirectCommand
    uint instance_count;
    uint first_vertex;
    uint first_instance;
    uint segments_emitted;  // every segment found, even those past the capacity
    uint capacity;          // segments the buffer holds
    uint pad0;
    uint pad1;
};

#ifdef __cplusplus
}  // namespace s2d::gpu_layout
#endif

#define S2D_SEGMENT_SILHOUETTE 0
#define S2D_SEGMENT_SUGGESTIVE 1
#define S2D_SEGMENT_BOUNDARY 2

#endif
