#version 460
#extension GL_GOOGLE_include_directive : require
// Per (face, boundary edge or crease edge, view): the line segments of one view.
// Silhouettes: zero crossings of n.v, where at a vertex on a sharp crease each face uses its
// own normal; and crease edges between a front- and a back-facing face
// (engine/contours/contour_mesh.h says why). Suggestive contours: zero crossings of kr on front-facing
// faces, kept where D_w kr > threshold and trimmed at the point where the test fails
// (DeCarlo et al. 2004). Boundary edges of open meshes are drawn as they are.
#include "shared/contour_refs.glsl"
#include "shared/contour_texels.glsl"

layout(local_size_x = 64) in;

void emit(vec3 a, vec3 b, uint view, uint kind) {
    uint slot = atomicAdd(pc.counters.c.segments_emitted, 1u);
    if (slot < pc.counters.c.capacity) {
        pc.segments.s[slot] = ContourSegment(vec4(a, float(view)), vec4(b, float(kind)));
    }
}

// Where f crosses zero inside a triangle with vertex values f0, f1, f2: returns false when it
// does not; otherwise the two crossing points as (edge start, edge end, fraction) triples.
// A value of exactly zero counts as positive, so a crossing is never found twice.
bool zero_crossing(float f0, float f1, float f2, out uvec2 ea, out float ta, out uvec2 eb, out float tb) {
    bool p0 = f0 >= 0.0, p1 = f1 >= 0.0, p2 = f2 >= 0.0;
    float f[3] = float[3](f0, f1, f2);
    uint lone;
    if (p0 == p1 && p1 == p2) return false;
    if (p1 == p2) lone = 0u; else if (p0 == p2) lone = 1u; else lone = 2u;
    uint j = (lone + 1u) % 3u, k = (lone + 2u) % 3u;
    ea = uvec2(lone, j);
    ta = f[lone] / (f[lone] - f[j]);
    eb = uvec2(lone, k);
    tb = f[lone] / (f[lone] - f[k]);
    return true;
}

vec3 face_normal(uint f) {
    vec3 a = pc.vertices.v[pc.faces.i[3u * f]].position_k1.xyz;
    vec3 b = pc.vertices.v[pc.faces.i[3u * f + 1u]].position_k1.xyz;
    vec3 c = pc.vertices.v[pc.faces.i[3u * f + 2u]].position_k1.xyz;
    vec3 n = cross(b - a, c - a);
    float len = length(n);
    return len > 0.0 ? n / len : vec3(0.0);
}

void main() {
    uint item = gl_GlobalInvocationID.x;
    uint view = gl_GlobalInvocationID.y;
    uint crease_count = pc.creases.i[0];
    if (view >= pc.view_count || item >= pc.face_count + pc.boundary_count + crease_count) return;
    vec3 toward_camera = view_texel(view).toward_camera.xyz;

    if (item >= pc.face_count + pc.boundary_count) {
        if (pc.draw_silhouettes == 0u) return;
        uint c = 1u + 4u * (item - pc.face_count - pc.boundary_count);
        bool front_a = dot(face_normal(pc.creases.i[c + 2u]), toward_camera) >= 0.0;
        bool front_b = dot(face_normal(pc.creases.i[c + 3u]), toward_camera) >= 0.0;
        if (front_a == front_b) return;
        emit(pc.vertices.v[pc.creases.i[c]].position_k1.xyz, pc.vertices.v[pc.creases.i[c + 1u]].position_k1.xyz, view,
             S2D_SEGMENT_SILHOUETTE);
        return;
    }

    if (item >= pc.face_count) {
        if (pc.draw_boundaries == 0u) return;
        uint e = item - pc.face_count;
        vec3 a = pc.vertices.v[pc.boundary.i[2u * e]].position_k1.xyz;
        vec3 b = pc.vertices.v[pc.boundary.i[2u * e + 1u]].position_k1.xyz;
        emit(a, b, view, S2D_SEGMENT_BOUNDARY);
        return;
    }

    uint idx[3] = uint[3](face_corner(item, 0u), face_corner(item, 1u), face_corner(item, 2u));
    vec3 p[3];
    vec4 q[3];
    float s[3];  // n.v for the silhouette test: the face's own normal at crease vertices
    bool on_crease[3];
    for (int c = 0; c < 3; ++c) {
        p[c] = vertex_texel(idx[c], 0).xyz;
        q[c] = texelFetch(perview_texels, int(view * pc.vertex_count + idx[c]));
        on_crease[c] = vertex_texel(idx[c], 2).w > 0.5;
        s[c] = q[c].x;
    }
    if (on_crease[0] || on_crease[1] || on_crease[2]) {
        vec3 n = cross(p[1] - p[0], p[2] - p[0]);
        float own = length(n) > 0.0 ? dot(normalize(n), toward_camera) : 0.0;
        for (int c = 0; c < 3; ++c)
            if (on_crease[c]) s[c] = own;
    }

    uvec2 ea, eb;
    float ta, tb;
    if (pc.draw_silhouettes != 0u && zero_crossing(s[0], s[1], s[2], ea, ta, eb, tb)) {
        emit(mix(p[ea.x], p[ea.y], ta), mix(p[eb.x], p[eb.y], tb), view, S2D_SEGMENT_SILHOUETTE);
    }

    if (pc.draw_suggestive == 0u) return;
    if (q[0].x <= 0.0 || q[1].x <= 0.0 || q[2].x <= 0.0) return;
    if (!zero_crossing(q[0].y, q[1].y, q[2].y, ea, ta, eb, tb)) return;
    // g = num - threshold * (n.v) > 0  <=>  D_w kr > threshold, since n.v > 0 here.
    float g[3];
    for (int c = 0; c < 3; ++c) g[c] = q[c].z - pc.sc_threshold * q[c].x;
    float ga = mix(g[ea.x], g[ea.y], ta);
    float gb = mix(g[eb.x], g[eb.y], tb);
    if (ga <= 0.0 && gb <= 0.0) return;
    vec3 a = mix(p[ea.x], p[ea.y], ta);
    vec3 b = mix(p[eb.x], p[eb.y], tb);
    if (ga <= 0.0) a = mix(a, b, ga / (ga - gb));
    else if (gb <= 0.0) b = mix(b, a, gb / (gb - ga));
    emit(a, b, view, S2D_SEGMENT_SUGGESTIVE);
}
