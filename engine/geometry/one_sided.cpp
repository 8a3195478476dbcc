#include "engine/geometry/one_sided.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <vector>

namespace s2d::geometry {
namespace {

struct PositionKey {
    uint32_t x, y, z;
    bool operator==(const PositionKey&) const = default;
};
struct PositionHash {
    size_t operator()(const PositionKey& k) const {
        return (size_t(k.x) * 73856093u) ^ (size_t(k.y) * 19349663u) ^ (size_t(k.z) * 83492791u);
    }
};

// -0.0 and 0.0 are the same position.
uint32_t bits_of(float v) { return std::bit_cast<uint32_t>(v == 0.0f ? 0.0f : v); }

uint64_t edge_key(uint32_t a, uint32_t b) { return (uint64_t(std::min(a, b)) << 32) | std::max(a, b); }

// Whether face `f` runs along the edge from a to b (rather than b to a).
bool runs_along(const glm::uvec3& f, uint32_t a, uint32_t b) {
    for (int i = 0; i < 3; ++i)
        if (f[i] == a && f[(i + 1) % 3] == b) return true;
    return false;
}

}  // namespace

Mesh make_one_sided(const Mesh& mesh, OneSidedReport* report) {
    OneSidedReport local;
    OneSidedReport& r = report ? *report : local;
    r = {};

    Mesh out;
    out.group_names = mesh.group_names;
    std::vector<uint32_t> merged(mesh.positions.size());
    std::unordered_map<PositionKey, uint32_t, PositionHash> at;
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        const glm::vec3 p = mesh.positions[v];
        auto [it, fresh] =
            at.try_emplace(PositionKey{bits_of(p.x), bits_of(p.y), bits_of(p.z)}, uint32_t(out.positions.size()));
        if (fresh) out.positions.push_back(p);
        merged[v] = it->second;
    }

    std::map<std::array<uint32_t, 3>, size_t> seen;
    const bool grouped = mesh.face_groups.size() == mesh.faces.size();
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        const glm::uvec3 t(merged[mesh.faces[f].x], merged[mesh.faces[f].y], merged[mesh.faces[f].z]);
        if (t.x == t.y || t.y == t.z || t.x == t.z) continue;  // welded into a line: no face left
        std::array<uint32_t, 3> key{t.x, t.y, t.z};
        std::sort(key.begin(), key.end());
        if (!seen.emplace(key, f).second) {
            ++r.duplicate_faces;
            continue;
        }
        out.faces.push_back(t);
        if (grouped) out.face_groups.push_back(mesh.face_groups[f]);
    }

    // Faces around each edge; a manifold edge has two.
    std::unordered_map<uint64_t, std::vector<uint32_t>> around;
    for (uint32_t f = 0; f < out.faces.size(); ++f)
        for (int i = 0; i < 3; ++i) around[edge_key(out.faces[f][i], out.faces[f][(i + 1) % 3])].push_back(f);

    std::vector<int> component(out.faces.size(), -1);
    std::vector<char> turned(out.faces.size(), 0);  // against the winding the file gave
    std::vector<uint32_t> stack, members;
    for (uint32_t seed = 0; seed < out.faces.size(); ++seed) {
        if (component[seed] >= 0) continue;
        const int id = int(r.components++);
        component[seed] = id;
        stack.assign(1, seed);
        members.clear();
        while (!stack.empty()) {
            const uint32_t f = stack.back();
            stack.pop_back();
            members.push_back(f);
            for (int i = 0; i < 3; ++i) {
                const uint32_t a = out.faces[f][i], b = out.faces[f][(i + 1) % 3];
                const std::vector<uint32_t>& faces = around[edge_key(a, b)];
                if (faces.size() != 2) continue;  // a border or a non-manifold edge says nothing
                const uint32_t g = faces[0] == f ? faces[1] : faces[0];
                if (component[g] >= 0) continue;
                // f runs a -> b; a neighbour wound the same way runs b -> a.
                if (runs_along(out.faces[g], a, b)) {
                    std::swap(out.faces[g].y, out.faces[g].z);
                    turned[g] ^= 1;
                }
                component[g] = id;
                stack.push_back(g);
            }
        }
        // Signed volume about the piece's centroid, so an open piece far from the origin is
        // judged by its own shape.
        glm::dvec3 centre(0.0);
        for (uint32_t f : members)
            for (int i = 0; i < 3; ++i) centre += glm::dvec3(out.positions[out.faces[f][i]]);
        centre /= double(3 * members.size());
        double volume = 0.0;
        for (uint32_t f : members) {
            const glm::dvec3 a = glm::dvec3(out.positions[out.faces[f].x]) - centre;
            const glm::dvec3 b = glm::dvec3(out.positions[out.faces[f].y]) - centre;
            const glm::dvec3 c = glm::dvec3(out.positions[out.faces[f].z]) - centre;
            volume += glm::dot(a, glm::cross(b, c));
        }
        if (volume < 0.0) {
            for (uint32_t f : members) {
                std::swap(out.faces[f].y, out.faces[f].z);
                turned[f] ^= 1;
            }
        }
    }
    r.flipped_faces = size_t(std::count(turned.begin(), turned.end(), 1));
    return out;
}

}  // namespace s2d::geometry
