#include "engine/geometry/mesh.h"

#include <algorithm>
#include <unordered_map>

namespace s2d::geometry {

Bounds bounds(const Mesh& mesh) {
    Bounds b;
    if (mesh.positions.empty()) return b;
    b.min = b.max = mesh.positions[0];
    for (const glm::vec3& p : mesh.positions) {
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    return b;
}

float bounding_radius(const Mesh& mesh, glm::vec3 center) {
    float r2 = 0.0f;
    for (const glm::vec3& p : mesh.positions) {
        glm::vec3 d = p - center;
        r2 = std::max(r2, glm::dot(d, d));
    }
    return std::sqrt(r2);
}

double surface_area(const Mesh& mesh) {
    double area = 0.0;
    for (const glm::uvec3& f : mesh.faces) {
        glm::dvec3 a = mesh.positions[f.x], b = mesh.positions[f.y], c = mesh.positions[f.z];
        area += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
    return area;
}

float median_edge_length(const Mesh& mesh) {
    std::vector<float> lengths;
    lengths.reserve(mesh.faces.size() * 3);
    for (const glm::uvec3& f : mesh.faces)
        for (int i = 0; i < 3; ++i)
            lengths.push_back(glm::distance(mesh.positions[f[i]], mesh.positions[f[(i + 1) % 3]]));
    if (lengths.empty()) return 0.0f;
    auto mid = lengths.begin() + std::ptrdiff_t(lengths.size() / 2);
    std::nth_element(lengths.begin(), mid, lengths.end());
    return *mid;
}

std::vector<glm::uvec2> boundary_edges(const Mesh& mesh) {
    // Count undirected edges; a boundary edge is seen once.
    std::unordered_map<uint64_t, int> count;
    count.reserve(mesh.faces.size() * 3);
    auto key = [](uint32_t a, uint32_t b) { return (uint64_t(std::min(a, b)) << 32) | std::max(a, b); };
    for (const glm::uvec3& f : mesh.faces)
        for (int i = 0; i < 3; ++i) ++count[key(f[i], f[(i + 1) % 3])];
    std::vector<glm::uvec2> edges;
    for (const glm::uvec3& f : mesh.faces)
        for (int i = 0; i < 3; ++i)
            if (count[key(f[i], f[(i + 1) % 3])] == 1) edges.push_back({f[i], f[(i + 1) % 3]});
    return edges;
}

double signed_volume(const Mesh& mesh) {
    double volume = 0.0;
    for (const glm::uvec3& f : mesh.faces) {
        glm::dvec3 a = mesh.positions[f.x], b = mesh.positions[f.y], c = mesh.positions[f.z];
        volume += glm::dot(a, glm::cross(b, c));
    }
    return volume / 6.0;
}

void orient_outward(Mesh& mesh) {
    if (signed_volume(mesh) >= 0.0) return;
    for (glm::uvec3& f : mesh.faces) std::swap(f.y, f.z);
}

void append(Mesh& mesh, const Mesh& other) {
    uint32_t base = uint32_t(mesh.positions.size());
    uint32_t face_base = uint32_t(mesh.faces.size());
    mesh.positions.insert(mesh.positions.end(), other.positions.begin(), other.positions.end());
    for (const glm::uvec3& f : other.faces) mesh.faces.push_back(f + glm::uvec3(base));
    if (!other.face_groups.empty() || !mesh.face_groups.empty()) {
        mesh.face_groups.resize(face_base, 0);
        if (mesh.group_names.empty() && face_base > 0) mesh.group_names.push_back("default");
        for (size_t i = 0; i < other.faces.size(); ++i) {
            std::string name = other.face_groups.empty() ? "default" : other.group_names[other.face_groups[i]];
            auto it = std::find(mesh.group_names.begin(), mesh.group_names.end(), name);
            uint32_t g = uint32_t(it - mesh.group_names.begin());
            if (it == mesh.group_names.end()) mesh.group_names.push_back(name);
            mesh.face_groups.push_back(g);
        }
    }
}

}  // namespace s2d::geometry
