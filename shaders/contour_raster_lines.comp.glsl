#version 460
#extension GL_GOOGLE_include_directive : require
// The contour lines, rasterised in compute (ViewBatching::Compute): one invocation per stored
// segment draws its quad (the width of the line, square caps, moved toward the camera by the
// depth offset) as two triangles, keeping the pixels no nearer surface hides.
#include "shared/contour_raster.glsl"

layout(local_size_x = 64) in;

void plot_triangle(vec3 a, vec3 b, vec3 c, uint base) {
    float area = twice_area(a, b, c);
    if (area == 0.0) return;
    float inv_area = 1.0 / area;
    ivec4 box = triangle_box(a, b, c);
    for (int y = box.y; y <= box.w; ++y)
        for (int x = box.x; x <= box.z; ++x) {
            vec3 w = weights(a, b, c, inv_area, x, y);
            if (w.x < 0.0 || w.y < 0.0 || w.z < 0.0) continue;
            float z = w.x * a.z + w.y * b.z + w.z * c.z;
            uint at = base + uint(y) * pc.image_size + uint(x);
            if (z >= 0.0 && z <= uintBitsToFloat(pc.depth.w[at])) atomicOr(pc.pixels.w[at >> 2u], 0xffu << (8u * (at & 3u)));
        }
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= min(pc.counters.c.segments_emitted, pc.counters.c.capacity)) return;
    ContourSegment seg = pc.segments.s[i];
    uint view_index = uint(seg.a.w);
    ContourView view = pc.views.v[view_index];
    vec3 pa = to_screen(seg.a.xyz, view), pb = to_screen(seg.b.xyz, view);
    vec2 d = pb.xy - pa.xy;
    float len = length(d);
    vec2 t = len > 1e-6 ? d / len : vec2(1.0, 0.0);
    vec2 n = vec2(-t.y, t.x);
    float hw = pc.line_half_width_px;
    vec2 a0 = pa.xy - t * hw, b0 = pb.xy + t * hw;
    float za = pa.z - pc.depth_offset, zb = pb.z - pc.depth_offset;
    vec3 c0 = vec3(a0 - n * hw, za), c1 = vec3(b0 - n * hw, zb), c2 = vec3(b0 + n * hw, zb), c3 = vec3(a0 + n * hw, za);
    uint base = view_index * pc.image_size * pc.image_size;
    plot_triangle(c0, c1, c2, base);
    plot_triangle(c0, c2, c3, base);
}
