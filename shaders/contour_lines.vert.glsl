#version 460
#extension GL_GOOGLE_include_directive : require
// Each segment becomes a screen-space quad (six vertices) of the requested width, with square
// caps so consecutive segments join without gaps, in the layer of its view.
#extension GL_ARB_shader_viewport_layer_array : require
#include "shared/contour_refs.glsl"

void main() {
    ContourSegment seg = pc.segments.s[gl_VertexIndex / 6];
    uint corner = uint(gl_VertexIndex) % 6u;
    uint view_index = uint(seg.a.w);
    ContourView view = pc.views.v[view_index];

    vec4 ca = project_to_clip(seg.a.xyz, view);
    vec4 cb = project_to_clip(seg.b.xyz, view);
    float half_size = 0.5 * float(pc.image_size);
    vec2 pa = ca.xy * half_size;
    vec2 pb = cb.xy * half_size;
    vec2 d = pb - pa;
    float len = length(d);
    vec2 t = len > 1e-6 ? d / len : vec2(1.0, 0.0);
    vec2 nrm = vec2(-t.y, t.x);
    float hw = pc.line_half_width_px;

    // corners 0..5: (a,-) (b,-) (b,+) (a,-) (b,+) (a,+)
    bool at_b = corner == 1u || corner == 2u || corner == 4u;
    bool plus = corner == 2u || corner == 4u || corner == 5u;
    vec2 pos = at_b ? pb + t * hw : pa - t * hw;
    pos += (plus ? nrm : -nrm) * hw;
    float z = (at_b ? cb.z : ca.z) - pc.depth_offset;
    gl_Position = to_atlas(vec4(pos / half_size, z, 1.0), view_index);
    gl_Layer = output_layer(view_index);
}
