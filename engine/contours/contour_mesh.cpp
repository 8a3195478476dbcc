#include "engine/contours/contour_mesh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace s2d::contours {

namespace {

// Edges shared by exactly two faces whose normals differ by more than the crease angle.
void find_creases(const geometry::Mesh& mesh, ContourMesh& out) {
    std::unordered_map<uint64_t, std::vector<uint32_t>> faces_of_edge;
    auto key = [](uint32_t a, uint32_t b) { return (uint64_t(std::min(a, b)) << 32) | std::max(a, b); };
    for (uint32_t f = 0; f < mesh.faces.size(); ++f)
        for (int e = 0; e < 3; ++e) faces_of_edge[key(mesh.faces[f][e], mesh.faces[f][(e + 1) % 3])].push_back(f);
    auto normal = [&](uint32_t f) {
        const glm::uvec3& t = mesh.faces[f];
        glm::vec3 n = glm::cross(mesh.positions[t.y] - mesh.positions[t.x], mesh.positions[t.z] - mesh.positions[t.x]);
        float len = glm::length(n);
        return len > 0.0f ? n / len : glm::vec3(0.0f);
    };
    const float cos_limit = std::cos(glm::radians(kCreaseAngleDegrees));
    for (const auto& [k, faces] : faces_of_edge) {
        if (faces.size() != 2) continue;
        glm::vec3 na = normal(faces[0]), nb = normal(faces[1]);
        if (glm::length(na) == 0.0f || glm::length(nb) == 0.0f || glm::dot(na, nb) >= cos_limit) continue;
        uint32_t a = uint32_t(k >> 32), b = uint32_t(k & 0xffffffffu);
        out.creases.insert(out.creases.end(), {a, b, faces[0], faces[1]});
        out.vertices[a].dir1.w = 1.0f;
        out.vertices[b].dir1.w = 1.0f;
    }
}

}  // namespace

float rtsc_feature_size(const geometry::Curvature& c, float bounding_radius) {
    const size_t n = c.k1.size();
    const float cap = 0.05f * bounding_radius;
    if (n == 0) return cap;
    const size_t samples = std::min<size_t>(n, 500);
    std::vector<float> magnitudes;
    magnitudes.reserve(2 * samples);
    uint32_t state = 0;
    for (size_t i = 0; i < samples; ++i) {
        state = 1664525u * state + 1013904223u;
        size_t v = state % n;
        magnitudes.push_back(std::fabs(c.k1[v]));
        magnitudes.push_back(std::fabs(c.k2[v]));
    }
    auto tenth = magnitudes.begin() + std::ptrdiff_t(magnitudes.size() / 10);
    std::nth_element(magnitudes.begin(), tenth, magnitudes.end());
    // A 10th percentile of 0 (flat) or a non-finite curvature leaves the cap.
    float size = *tenth > 0.0f ? 0.01f / *tenth : cap;
    return std::isfinite(size) ? std::min(size, cap) : cap;
}

ContourMesh prepare_contour_mesh(const geometry::Mesh& mesh) {
    return prepare_contour_mesh(mesh, geometry::estimate_curvature(mesh));
}

ContourMesh prepare_contour_mesh(const geometry::Mesh& mesh, const geometry::Curvature& c) {
    if (mesh.faces.empty()) throw std::invalid_argument("cannot draw the contours of a mesh without faces");
    ContourMesh out;
    out.vertices.resize(mesh.positions.size());
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        gpu_layout::ContourVertex& v = out.vertices[i];
        v.position_k1 = glm::vec4(mesh.positions[i], c.k1[i]);
        v.normal_k2 = glm::vec4(c.normals[i], c.k2[i]);
        v.dir1 = glm::vec4(c.dir1[i], 0.0f);
        v.dcurv = c.dcurv[i];
    }
    out.indices.reserve(mesh.faces.size() * 3);
    for (const glm::uvec3& f : mesh.faces) out.indices.insert(out.indices.end(), {f.x, f.y, f.z});
    for (const glm::uvec2& e : geometry::boundary_edges(mesh)) out.boundary.insert(out.boundary.end(), {e.x, e.y});
    find_creases(mesh, out);
    out.center = geometry::bounds(mesh).center();
    out.radius = geometry::bounding_radius(mesh, out.center);
    if (!(out.radius > 0.0f)) out.radius = 1.0f;
    out.edge_length = geometry::median_edge_length(mesh);
    if (!(out.edge_length > 0.0f)) out.edge_length = out.radius * 0.01f;
    out.feature_size = rtsc_feature_size(c, out.radius);
    out.closed = out.boundary.empty();
    return out;
}

ContourSetup contour_setup(const ContourMesh& mesh, const ContourParams& params) {
    ContourSetup s;
    float half_extent = mesh.radius * (1.0f + params.margin);
    s.center_radius = glm::vec4(mesh.center, half_extent);
    // Depth is 0.5 - 0.5 * d / half_extent, so a distance d toward the camera is d / (2 half_extent).
    s.depth_offset = params.depth_offset * mesh.edge_length / (2.0f * half_extent);
    // A faded line binarised at half intensity is the line above threshold + fade (ContourParams).
    s.sc_threshold = (params.sc_threshold + params.sc_fade) / (mesh.feature_size * mesh.feature_size);
    s.cull_back_faces = params.cull == CullMode::Back || (params.cull == CullMode::Automatic && mesh.closed);
    return s;
}

gpu_layout::ContourView to_gpu(const ViewFrame& frame) {
    return {glm::vec4(frame.toward_camera, 0.0f), glm::vec4(frame.right, 0.0f), glm::vec4(frame.up, 0.0f)};
}

size_t LineImages::line_pixels(int i) const {
    size_t n = 0;
    for (uint8_t p : view(i)) n += p != 0;
    return n;
}

}  // namespace s2d::contours
