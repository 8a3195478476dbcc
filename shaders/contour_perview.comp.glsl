#version 460
#extension GL_GOOGLE_include_directive : require
// Per (vertex, view): n.v, radial curvature kr and the numerator of the D_w kr test
// (DeCarlo et al. 2003, "Suggestive contours for conveying shape"; the form of the test
// follows DeCarlo et al. 2004). Views are orthographic, so v is the same at every vertex.
#include "shared/contour_refs.glsl"
#include "shared/contour_texels.glsl"

layout(local_size_x = 64) in;

void main() {
    uint vi = gl_GlobalInvocationID.x;
    uint view = gl_GlobalInvocationID.y;
    if (vi >= pc.vertex_count || view >= pc.view_count) return;

    ContourVertex cv = ContourVertex(vertex_texel(vi, 0), vertex_texel(vi, 1), vertex_texel(vi, 2), vertex_texel(vi, 3));
    vec3 v = view_texel(view).toward_camera.xyz;
    vec3 n = cv.normal_k2.xyz;
    vec3 e1 = cv.dir1.xyz;
    vec3 e2 = cross(n, e1);
    float k1 = cv.position_k1.w;
    float k2 = cv.normal_k2.w;

    float ndotv = dot(n, v);
    // (u, w): the projection of v onto the tangent plane, in the principal frame; |.|^2 = sin^2 theta.
    float u = dot(v, e1);
    float w = dot(v, e2);
    float u2 = u * u;
    float w2 = w * w;
    float sin2 = u2 + w2;
    // sin^2(theta) * kr: same zero set as kr, and no division where v is along n.
    float kr = k1 * u2 + k2 * w2;

    // D_w kr * (n.v): C(w,w,w)/|w|^2 - 2 (n.v) tau_r^2, with tau_r the geodesic torsion along w.
    float num = 0.0;
    if (sin2 > 1e-12) {
        vec4 c = cv.dcurv;
        float cwww = u2 * (u * c.x + 3.0 * w * c.y) + w2 * (3.0 * u * c.z + w * c.w);
        float csc2 = 1.0 / sin2;
        float tau = (k2 - k1) * u * w * csc2;
        num = cwww * csc2 - 2.0 * ndotv * tau * tau;
    }
    pc.perview.v[view * pc.vertex_count + vi].values = vec4(ndotv, kr, num, sin2);
}
