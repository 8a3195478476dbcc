#pragma once
// Per-vertex normals, principal curvatures and directions, and the curvature-derivative tensor,
// estimated as in Rusinkiewicz 2004, "Estimating Curvatures and Their Derivatives on Triangle
// Meshes" (3DPVT): per-face least-squares fits of the second fundamental form (from normal
// differences along edges) and of its derivative (from curvature differences along edges),
// accumulated onto vertices with Voronoi-area weights (Meyer et al. 2003).
#include <vector>

#include <glm/glm.hpp>

#include "engine/geometry/mesh.h"

namespace s2d::geometry {

struct Curvature {
    std::vector<glm::vec3> normals;  // #V unit normals (Max 1999 weights), outward for CCW faces
    std::vector<glm::vec3> dir1;     // #V unit first principal direction
    std::vector<glm::vec3> dir2;     // #V unit second principal direction, normal x dir1
    std::vector<float> k1;           // #V first principal curvature, k1 >= k2; positive where convex
    std::vector<float> k2;           // #V second principal curvature
    // #V derivative tensor C in the (dir1, dir2) frame: (a, b, c, d) with
    // C(w,w,w) = a u^3 + 3 b u^2 v + 3 c u v^2 + d v^3 for w = u dir1 + v dir2.
    std::vector<glm::vec4> dcurv;
    std::vector<float> point_areas;  // #V Voronoi area of each vertex
};

// Vertex normals only (Max 1999 weighting, which is exact for vertices on a sphere).
std::vector<glm::vec3> vertex_normals(const Mesh& mesh);

// Everything above. Vertices used by no face get a zero curvature and an arbitrary frame.
Curvature estimate_curvature(const Mesh& mesh);

}  // namespace s2d::geometry
