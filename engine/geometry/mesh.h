#pragma once
// An indexed triangle mesh: the geometry every stage of s2d works on.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace s2d::geometry {

struct Mesh {
    std::vector<glm::vec3> positions;  // #V
    std::vector<glm::uvec3> faces;     // #F, counter-clockwise seen from outside
    // Optional per-face group (OBJ g/o names, labels); empty or #F entries indexing group_names.
    std::vector<uint32_t> face_groups;
    std::vector<std::string> group_names;
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 center() const { return 0.5f * (min + max); }
    glm::vec3 extent() const { return max - min; }
};

// Axis-aligned bounds of the positions (zero bounds for an empty mesh).
Bounds bounds(const Mesh& mesh);

// Radius of the smallest sphere about `center` holding every vertex.
float bounding_radius(const Mesh& mesh, glm::vec3 center);

// Total surface area.
double surface_area(const Mesh& mesh);

// Median edge length: the tessellation's length scale (how far a line drawn on the surface
// must move forward to clear the surface's own facets).
float median_edge_length(const Mesh& mesh);

// Edges used by exactly one face, as (a, b) in the face's winding order.
std::vector<glm::uvec2> boundary_edges(const Mesh& mesh);

// True when every edge has exactly two faces (a closed 2-manifold surface).
inline bool is_closed(const Mesh& mesh) { return boundary_edges(mesh).empty() && !mesh.faces.empty(); }

// Volume enclosed by a closed mesh: positive when its faces wind outward.
double signed_volume(const Mesh& mesh);

// Flips every face when the mesh's signed volume is negative, so that a closed, consistently
// wound mesh ends wound outward.
void orient_outward(Mesh& mesh);

// Appends `other` to `mesh` (groups are merged by name).
void append(Mesh& mesh, const Mesh& other);

}  // namespace s2d::geometry
