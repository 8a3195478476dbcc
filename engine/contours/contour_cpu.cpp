#include "engine/contours/contour_cpu.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace s2d::contours {
namespace {

struct PerVertex {
    float ndotv, kr, num;
};

// The view-dependent quantities of shaders/contour_perview.comp.glsl.
PerVertex per_vertex(const gpu_layout::ContourVertex& cv, glm::vec3 v) {
    glm::vec3 n(cv.normal_k2), e1(cv.dir1);
    glm::vec3 e2 = glm::cross(n, e1);
    float k1 = cv.position_k1.w, k2 = cv.normal_k2.w;
    PerVertex out;
    out.ndotv = glm::dot(n, v);
    float u = glm::dot(v, e1), w = glm::dot(v, e2);
    float u2 = u * u, w2 = w * w, sin2 = u2 + w2;
    out.kr = k1 * u2 + k2 * w2;
    out.num = 0.0f;
    if (sin2 > 1e-12f) {
        glm::vec4 c = cv.dcurv;
        float cwww = u2 * (u * c.x + 3.0f * w * c.y) + w2 * (3.0f * u * c.z + w * c.w);
        float csc2 = 1.0f / sin2;
        float tau = (k2 - k1) * u * w * csc2;
        out.num = cwww * csc2 - 2.0f * out.ndotv * tau * tau;
    }
    return out;
}

struct Crossing {
    int a0, a1;
    float ta;
    int b0, b1;
    float tb;
};

bool zero_crossing(const float f[3], Crossing& c) {
    bool p0 = f[0] >= 0.0f, p1 = f[1] >= 0.0f, p2 = f[2] >= 0.0f;
    if (p0 == p1 && p1 == p2) return false;
    int lone = p1 == p2 ? 0 : (p0 == p2 ? 1 : 2);
    int j = (lone + 1) % 3, k = (lone + 2) % 3;
    c = {lone, j, f[lone] / (f[lone] - f[j]), lone, k, f[lone] / (f[lone] - f[k])};
    return true;
}

glm::vec3 mix(glm::vec3 a, glm::vec3 b, float t) { return a + (b - a) * t; }
float mixf(float a, float b, float t) { return a + (b - a) * t; }

// Screen position (pixels, y down) and depth of a point in one view; mirrors project_to_clip.
glm::vec3 to_screen(glm::vec3 p, const ViewFrame& view, const ContourSetup& s, int size) {
    glm::vec3 q = p - glm::vec3(s.center_radius);
    float inv_r = 1.0f / s.center_radius.w;
    float x = glm::dot(q, view.right) * inv_r;
    float y = -glm::dot(q, view.up) * inv_r;
    float z = 0.5f - 0.5f * glm::dot(q, view.toward_camera) * inv_r;
    float half = 0.5f * float(size);
    return {(x + 1.0f) * half, (y + 1.0f) * half, z};
}

// Twice the signed area of a screen triangle, positive when counter-clockwise in Vulkan's
// sense (framebuffer y down).
float signed_area2(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    return -((a.x * b.y - b.x * a.y) + (b.x * c.y - c.x * b.y) + (c.x * a.y - a.x * c.y));
}

// Visits the pixels whose centres lie inside the triangle, with the interpolated depth.
template <typename Visit>
void rasterize(glm::vec3 a, glm::vec3 b, glm::vec3 c, int size, Visit&& visit) {
    float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    // A degenerate facet's NaN normal can make its corners NaN; a NaN has no pixel.
    if (area == 0.0f || !std::isfinite(area)) return;
    int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x}))));
    int x1 = std::min(size - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
    int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y}))));
    int y1 = std::min(size - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
    float inv = 1.0f / area;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            float px = float(x) + 0.5f, py = float(y) + 0.5f;
            float w0 = ((b.x - px) * (c.y - py) - (b.y - py) * (c.x - px)) * inv;
            float w1 = ((c.x - px) * (a.y - py) - (c.y - py) * (a.x - px)) * inv;
            float w2 = 1.0f - w0 - w1;
            if (w0 < 0.0f || w1 < 0.0f || w2 < 0.0f) continue;
            float z = w0 * a.z + w1 * b.z + w2 * c.z;
            visit(x, y, z);
        }
}

// dot(unit face normal, v): how a face itself faces the camera.
float face_facing(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 toward_camera) {
    glm::vec3 n = glm::cross(b - a, c - a);
    float len = glm::length(n);
    return len > 0.0f ? glm::dot(n / len, toward_camera) : 0.0f;
}

}  // namespace

std::vector<Segment> extract_segments(const ContourMesh& mesh, const ViewFrame& view, const ContourParams& params) {
    ContourSetup setup = contour_setup(mesh, params);
    std::vector<PerVertex> pv(mesh.vertices.size());
    for (size_t i = 0; i < mesh.vertices.size(); ++i) pv[i] = per_vertex(mesh.vertices[i], view.toward_camera);

    std::vector<Segment> segments;
    for (uint32_t fi = 0; fi < mesh.face_count(); ++fi) {
        const uint32_t* idx = &mesh.indices[3 * size_t(fi)];
        glm::vec3 p[3];
        PerVertex q[3];
        for (int c = 0; c < 3; ++c) {
            p[c] = glm::vec3(mesh.vertices[idx[c]].position_k1);
            q[c] = pv[idx[c]];
        }
        Crossing x;
        // At a vertex on a sharp crease the face tests its own normal (contour_mesh.h).
        float ndotv[3] = {q[0].ndotv, q[1].ndotv, q[2].ndotv};
        bool crease[3];
        for (int c = 0; c < 3; ++c) crease[c] = mesh.vertices[idx[c]].dir1.w > 0.5f;
        if (crease[0] || crease[1] || crease[2]) {
            float own = face_facing(p[0], p[1], p[2], view.toward_camera);
            for (int c = 0; c < 3; ++c)
                if (crease[c]) ndotv[c] = own;
        }
        if (params.silhouettes && zero_crossing(ndotv, x))
            segments.push_back({mix(p[x.a0], p[x.a1], x.ta), mix(p[x.b0], p[x.b1], x.tb), S2D_SEGMENT_SILHOUETTE});

        if (!params.suggestive) continue;
        if (q[0].ndotv <= 0.0f || q[1].ndotv <= 0.0f || q[2].ndotv <= 0.0f) continue;
        float kr[3] = {q[0].kr, q[1].kr, q[2].kr};
        if (!zero_crossing(kr, x)) continue;
        float g[3];
        for (int c = 0; c < 3; ++c) g[c] = q[c].num - setup.sc_threshold * q[c].ndotv;
        float ga = mixf(g[x.a0], g[x.a1], x.ta);
        float gb = mixf(g[x.b0], g[x.b1], x.tb);
        if (ga <= 0.0f && gb <= 0.0f) continue;
        glm::vec3 a = mix(p[x.a0], p[x.a1], x.ta);
        glm::vec3 b = mix(p[x.b0], p[x.b1], x.tb);
        if (ga <= 0.0f)
            a = mix(a, b, ga / (ga - gb));
        else if (gb <= 0.0f)
            b = mix(b, a, gb / (gb - ga));
        segments.push_back({a, b, S2D_SEGMENT_SUGGESTIVE});
    }
    // Crease edges between a front- and a back-facing face are silhouettes.
    if (params.silhouettes)
        for (uint32_t c = 0; c < mesh.crease_count(); ++c) {
            const uint32_t* e = &mesh.creases[4 * size_t(c)];
            auto corner = [&](uint32_t f, int k) {
                return glm::vec3(mesh.vertices[mesh.indices[3 * size_t(f) + size_t(k)]].position_k1);
            };
            bool front_a = face_facing(corner(e[2], 0), corner(e[2], 1), corner(e[2], 2), view.toward_camera) >= 0.0f;
            bool front_b = face_facing(corner(e[3], 0), corner(e[3], 1), corner(e[3], 2), view.toward_camera) >= 0.0f;
            if (front_a != front_b)
                segments.push_back({glm::vec3(mesh.vertices[e[0]].position_k1),
                                    glm::vec3(mesh.vertices[e[1]].position_k1), S2D_SEGMENT_SILHOUETTE});
        }
    if (params.boundaries)
        for (uint32_t e = 0; e < mesh.boundary_count(); ++e)
            segments.push_back({glm::vec3(mesh.vertices[mesh.boundary[2 * e]].position_k1),
                                glm::vec3(mesh.vertices[mesh.boundary[2 * e + 1]].position_k1), S2D_SEGMENT_BOUNDARY});
    return segments;
}

LineImages render_contours_cpu(const ContourMesh& mesh, const std::vector<ViewFrame>& views,
                               const ContourParams& params) {
    const int size = params.image_size;
    ContourSetup setup = contour_setup(mesh, params);
    LineImages out;
    out.size = size;
    out.views = int(views.size());
    out.pixels.assign(size_t(size) * size_t(size) * views.size(), 0);

#pragma omp parallel for schedule(dynamic)
    for (int vi = 0; vi < int(views.size()); ++vi) {
        const ViewFrame& view = views[size_t(vi)];
        // Per-thread buffers, reused from view to view and part to part (a build draws 200,000
        // views; a fresh 400 KB depth buffer each time cost page faults).
        thread_local std::vector<float> depth;
        thread_local std::vector<glm::vec3> screen;
        depth.assign(size_t(size) * size_t(size), 1.0f);
        screen.resize(mesh.vertices.size());
        for (size_t i = 0; i < mesh.vertices.size(); ++i)
            screen[i] = to_screen(glm::vec3(mesh.vertices[i].position_k1), view, setup, size);
        for (uint32_t fi = 0; fi < mesh.face_count(); ++fi) {
            glm::vec3 a = screen[mesh.indices[3 * size_t(fi)]];
            glm::vec3 b = screen[mesh.indices[3 * size_t(fi) + 1]];
            glm::vec3 c = screen[mesh.indices[3 * size_t(fi) + 2]];
            if (setup.cull_back_faces && signed_area2(a, b, c) <= 0.0f) continue;
            rasterize(a, b, c, size, [&](int x, int y, float z) {
                float& d = depth[size_t(y) * size_t(size) + size_t(x)];
                if (z >= 0.0f && z < d) d = z;
            });
        }

        std::span<uint8_t> image = out.view(vi);
        float hw = 0.5f * params.line_width_px;
        for (const Segment& s : extract_segments(mesh, view, params)) {
            glm::vec3 pa = to_screen(s.a, view, setup, size);
            glm::vec3 pb = to_screen(s.b, view, setup, size);
            glm::vec2 d = glm::vec2(pb) - glm::vec2(pa);
            float len = glm::length(d);
            glm::vec2 t = len > 1e-6f ? d / len : glm::vec2(1.0f, 0.0f);
            glm::vec2 n(-t.y, t.x);
            glm::vec2 a0 = glm::vec2(pa) - t * hw, b0 = glm::vec2(pb) + t * hw;
            float za = pa.z - setup.depth_offset, zb = pb.z - setup.depth_offset;
            glm::vec3 corner[4] = {{a0 - n * hw, za}, {b0 - n * hw, zb}, {b0 + n * hw, zb}, {a0 + n * hw, za}};
            auto plot = [&](int x, int y, float z) {
                size_t at = size_t(y) * size_t(size) + size_t(x);
                if (z >= 0.0f && z <= depth[at]) image[at] = 255;
            };
            rasterize(corner[0], corner[1], corner[2], size, plot);
            rasterize(corner[0], corner[2], corner[3], size, plot);
        }
    }
    return out;
}

}  // namespace s2d::contours
