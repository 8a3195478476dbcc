// Buffer-reference types of the contour shaders. Included before shared/contour_push.h.
#extension GL_EXT_buffer_reference : require
#include "shared/layout.h"

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer VertexRef { ContourVertex v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer ViewRef { ContourView v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) buffer PerViewRef { ContourPerView v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer IndexRef { uint i[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) buffer SegmentRef { ContourSegment s[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) buffer CounterRef { ContourCounters c; };

#include "shared/contour_push.h"

layout(push_constant, std430) uniform PushBlock { ContourPush pc; };

// Orthographic projection of an object-space point into Vulkan clip space for one view.
// x right, y down (so images come out upright), z in [0,1] with 0 nearest the camera.
vec4 project_to_clip(vec3 p, ContourView view) {
    vec3 q = p - pc.center_radius.xyz;
    float inv_r = 1.0 / pc.center_radius.w;
    return vec4(dot(q, view.right.xyz) * inv_r, -dot(q, view.up.xyz) * inv_r,
                0.5 - 0.5 * dot(q, view.toward_camera.xyz) * inv_r, 1.0);
}
