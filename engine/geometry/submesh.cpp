#include "engine/geometry/submesh.h"

#include <numeric>

namespace s2d::geometry {

Mesh extract_faces(const Mesh& mesh, const std::vector<uint32_t>& faces, std::vector<uint32_t>* original_vertex) {
    Mesh out;
    std::vector<uint32_t> remap(mesh.positions.size(), UINT32_MAX);
    if (original_vertex) original_vertex->clear();
    for (uint32_t f : faces) {
        glm::uvec3 t = mesh.faces[f];
        for (int k = 0; k < 3; ++k) {
            uint32_t& r = remap[t[k]];
            if (r == UINT32_MAX) {
                r = uint32_t(out.positions.size());
                out.positions.push_back(mesh.positions[t[k]]);
                if (original_vertex) original_vertex->push_back(t[k]);
            }
            t[k] = r;
        }
        out.faces.push_back(t);
    }
    return out;
}

std::vector<std::vector<uint32_t>> connected_components(const Mesh& mesh) {
    // Union-find over vertices, then faces grouped by their first vertex's root.
    std::vector<uint32_t> parent(mesh.positions.size());
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    for (const glm::uvec3& f : mesh.faces) {
        uint32_t a = find(f.x), b = find(f.y), c = find(f.z);
        parent[b] = a;
        parent[find(c)] = find(a);
    }
    std::vector<int> component_of_root(mesh.positions.size(), -1);
    std::vector<std::vector<uint32_t>> components;
    for (uint32_t i = 0; i < mesh.faces.size(); ++i) {
        uint32_t r = find(mesh.faces[i].x);
        if (component_of_root[r] < 0) {
            component_of_root[r] = int(components.size());
            components.emplace_back();
        }
        components[size_t(component_of_root[r])].push_back(i);
    }
    return components;
}

void transform(Mesh& mesh, const glm::mat3& rotation, glm::vec3 translation) {
    for (glm::vec3& p : mesh.positions) p = rotation * p + translation;
}

}  // namespace s2d::geometry
