// The contour compute passes read their per-lane data as texels (set 0; an AVX2 gather on
// lavapipe, where a device-address load is a loop over the lanes): engine/contours/
// contour_renderer.cpp binds views of the same buffers the push constants address.
layout(set = 0, binding = 0) uniform samplerBuffer vertex_texels;   // 4 texels a ContourVertex
layout(set = 0, binding = 1) uniform usamplerBuffer face_texels;    // 3 vertex indices a face
layout(set = 0, binding = 2) uniform samplerBuffer view_texels;     // 3 texels a ContourView
layout(set = 0, binding = 3) uniform samplerBuffer perview_texels;  // 1 texel a ContourPerView

vec4 vertex_texel(uint vertex, int field) { return texelFetch(vertex_texels, int(4u * vertex) + field); }
uint face_corner(uint face, uint k) { return texelFetch(face_texels, int(3u * face + k)).x; }
ContourView view_texel(uint view) {
    int v3 = int(3u * view);
    return ContourView(texelFetch(view_texels, v3), texelFetch(view_texels, v3 + 1), texelFetch(view_texels, v3 + 2));
}
