// What the two raster passes share: their buffers, the projection to pixels and the
// triangle walk of engine/contours/contour_cpu.cpp (pixel centres inside the triangle, the
// same edge functions in the same order), so the compute path draws the CPU reference's
// pixels.
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "shared/layout.h"

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer RasterViewRef { ContourView v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer RasterSegmentRef { ContourSegment s[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer RasterCounterRef { ContourCounters c; };
layout(buffer_reference, std430, buffer_reference_align = 4) buffer RasterWordRef { uint w[]; };

#include "shared/contour_raster_push.h"
#include "shared/contour_projection.glsl"

layout(push_constant, std430) uniform PushBlock { ContourRasterPush pc; };

// Pixel position (y down) and depth of a point in a view.
vec3 to_screen(vec3 p, ContourView view) {
    vec4 clip = project_view(p, view, pc.center_radius);
    float half_size = 0.5 * float(pc.image_size);
    return vec3((clip.x + 1.0) * half_size, (clip.y + 1.0) * half_size, clip.z);
}

// The pixel box a triangle covers, clamped to the image; empty (x0 > x1) for a degenerate one.
ivec4 triangle_box(vec3 a, vec3 b, vec3 c) {
    int last = int(pc.image_size) - 1;
    return ivec4(max(0, int(floor(min(min(a.x, b.x), c.x)))), max(0, int(floor(min(min(a.y, b.y), c.y)))),
                 min(last, int(ceil(max(max(a.x, b.x), c.x)))), min(last, int(ceil(max(max(a.y, b.y), c.y)))));
}

// Barycentric weights of the pixel centre (x, y), or a negative one when outside.
vec3 weights(vec3 a, vec3 b, vec3 c, float inv_area, int x, int y) {
    float px = float(x) + 0.5, py = float(y) + 0.5;
    float w0 = ((b.x - px) * (c.y - py) - (b.y - py) * (c.x - px)) * inv_area;
    float w1 = ((c.x - px) * (a.y - py) - (c.y - py) * (a.x - px)) * inv_area;
    return vec3(w0, w1, 1.0 - w0 - w1);
}

float twice_area(vec3 a, vec3 b, vec3 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }
