#pragma once
// Contact-driven snapping (paper, "Contact-driven part snapping"): the contact points a part
// recorded with its neighbours in its source model are dragged to the nearest points of the
// neighbours now placed, and the part deforms by shape matching (Mueller et al. 2005,
// "Meshless deformations based on shape matching"), as rigid as the constraints allow.
//
// Method. The part is a set of particles (its vertices, or an even subset of them for large
// parts, always including the vertices near the contact points). Overlapping clusters sit on
// the corners of a coarse grid over the part; a particle belongs to the eight corners of its
// cell with trilinear weights. Each iteration finds every cluster's best rotation and
// translation from rest to current positions (polar decomposition of A_pq, Mueller's Eq. 7),
// moves the free particles to the weighted goal positions and holds the dragged ones at their
// targets, until nothing moves. Every vertex is then carried by the same weighted cluster
// transforms, so the mesh follows the particles smoothly, and a compactly supported radial
// correction around the contact points closes what the clusters left, so each contact point
// ends on its target. When every contact wants the same displacement the part is only
// translated.
#include <vector>

#include <glm/glm.hpp>

#include "engine/geometry/mesh.h"

namespace s2d::assembly {

struct SnapTarget {
    glm::vec3 point;   // a contact point of the part, in the design
    glm::vec3 target;  // where it must go (on the neighbour's surface)
};

struct SnapParams {
    float handle_radius = 0.03f;  // vertices this close to a contact point are dragged with it (x part diagonal)
    int cells = 3;                // cluster grid cells along the part's longest side
    int max_particles = 500;
    int max_iterations = 30;
    float tolerance = 1e-5f;  // stop when no particle moves more than this (x part diagonal)
};

struct SnapResult {
    float rigidity_error = 0.0f;  // RMS distance of particles from their goals / part diagonal
    float edge_strain = 0.0f;     // mean |relative edge-length change|
    int inverted_faces = 0;       // faces whose normal turned by more than 90 degrees
    int iterations = 0;
    bool rigid = false;                   // the contacts agreed: a translation was enough
    std::vector<glm::vec3> moved_points;  // where each SnapTarget's point went
};

SnapResult snap_by_shape_matching(geometry::Mesh& mesh, const std::vector<SnapTarget>& targets,
                                  const SnapParams& params = {});

// The nearest point of a mesh's surface to `q` (every triangle tested).
glm::vec3 closest_point_on_mesh(const geometry::Mesh& mesh, glm::vec3 q);

// How far apart two meshes are: the least distance from a vertex of either to the other's
// surface (0 where they touch at a vertex, as snapped contacts do; meshes that cross without a
// vertex inside the other read as apart by up to their edge length). Vertices farther than
// `beyond` from the other's bounding box are skipped, and a gap above `beyond` is reported
// as `beyond`.
float mesh_gap(const geometry::Mesh& a, const geometry::Mesh& b, float beyond);

}  // namespace s2d::assembly
