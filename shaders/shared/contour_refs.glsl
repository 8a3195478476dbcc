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

#include "shared/contour_projection.glsl"

vec4 project_to_clip(vec3 p, ContourView view) { return project_view(p, view, pc.center_radius); }

// Places a view's clip-space position into its tile of the atlas (when atlas_columns > 0).
// Every drawing lies inside its tile, since the image half extent exceeds the bounding radius,
// so tiles need no clipping of their own.
vec4 to_atlas(vec4 clip, uint view) {
    if (pc.atlas_columns == 0u) return clip;
    uint cols = pc.atlas_columns;
    uint rows = (pc.view_count + cols - 1u) / cols;
    vec2 tile = vec2(float(view % cols), float(view / cols));
    vec2 uv = (clip.xy * 0.5 + 0.5 + tile) / vec2(float(cols), float(rows));
    return vec4(uv * 2.0 - 1.0, clip.zw);
}

int output_layer(uint view) { return pc.atlas_columns == 0u ? int(view) : 0; }
