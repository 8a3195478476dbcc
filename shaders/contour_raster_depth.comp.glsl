#version 460
#extension GL_GOOGLE_include_directive : require
// The depth of the mesh in every view, rasterised in compute (ViewBatching::Compute): one
// invocation per (face, view) walks the pixels of its triangle and keeps the nearest depth by
// an atomic minimum of its float bits (non-negative floats order as their bits). Where the
// graphics pipeline's vertex and primitive stage runs on one thread on lavapipe, this runs on
// every core. Vertices, faces and views are read as texels (an AVX2 gather on lavapipe, where a
// device-address load is a loop over the lanes).
#include "shared/contour_raster.glsl"

#include "shared/contour_texels.glsl"

vec3 corner(uint face, uint k, ContourView view) { return to_screen(vertex_texel(face_corner(face, k), 0).xyz, view); }

layout(local_size_x = 64) in;

void main() {
    uint face = gl_GlobalInvocationID.x, view_index = gl_GlobalInvocationID.y;
    if (face >= pc.face_count || view_index >= pc.view_count) return;
    ContourView view = view_texel(view_index);
    vec3 a = corner(face, 0u, view), b = corner(face, 1u, view), c = corner(face, 2u, view);
    // Back faces of a closed mesh (counter-clockwise is front, framebuffer y down).
    float signed_area2 = -((a.x * b.y - b.x * a.y) + (b.x * c.y - c.x * b.y) + (c.x * a.y - a.x * c.y));
    if (pc.cull_back_faces != 0u && signed_area2 <= 0.0) return;
    float area = twice_area(a, b, c);
    if (area == 0.0) return;
    float inv_area = 1.0 / area;
    ivec4 box = triangle_box(a, b, c);
    uint base = view_index * pc.image_size * pc.image_size;
    for (int y = box.y; y <= box.w; ++y)
        for (int x = box.x; x <= box.z; ++x) {
            vec3 w = weights(a, b, c, inv_area, x, y);
            if (w.x < 0.0 || w.y < 0.0 || w.z < 0.0) continue;
            float z = w.x * a.z + w.y * b.z + w.z * c.z;
            if (z >= 0.0) atomicMin(pc.depth.w[base + uint(y) * pc.image_size + uint(x)], floatBitsToUint(z));
        }
}
