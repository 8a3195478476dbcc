#pragma once
// A mesh made ready for contour rendering: its vertices with their differential geometry in
// the GPU layout, its faces, its open borders, and the normalisation every view shares.
#include <vector>

#include <glm/glm.hpp>

#include "engine/contours/contour_params.h"
#include "engine/contours/view_sphere.h"
#include "engine/geometry/curvature.h"
#include "engine/geometry/mesh.h"
#include "engine/gpu/layouts.h"

namespace s2d::contours {

struct ContourMesh {
    std::vector<gpu_layout::ContourVertex> vertices;  // #V
    std::vector<uint32_t> indices;                    // #F by 3
    std::vector<uint32_t> boundary;                   // #B by 2, open-border edges
    // Sharp edges (faces meeting at more than kCreaseAngleDegrees): #C by 4, the edge's two
    // vertices and its two faces. Their vertices carry dir1.w = 1 (ContourVertex).
    std::vector<uint32_t> creases;
    glm::vec3 center{0.0f};     // centre of the bounding box
    float radius = 1.0f;        // bounding radius about `center`
    float edge_length = 1.0f;   // median edge length (depth offset)
    float feature_size = 1.0f;  // rtsc's feature size (suggestive threshold)
    bool closed = false;

    uint32_t vertex_count() const { return uint32_t(vertices.size()); }
    uint32_t face_count() const { return uint32_t(indices.size() / 3); }
    uint32_t boundary_count() const { return uint32_t(boundary.size() / 2); }
    uint32_t crease_count() const { return uint32_t(creases.size() / 4); }
};

// Silhouettes at sharp creases. Smoothed vertex normals turn round a crease, so the zero of n.v
// they interpolate falls inside the faces beside it, not on it: a box's outline drawn a few
// pixels inside, a disc's rim seen from above missed. So at a vertex on a crease each face
// tests its own normal, and a crease edge between a front- and a back-facing face is a
// silhouette itself.
inline constexpr float kCreaseAngleDegrees = 60.0f;

// The length scale of DeCarlo and Rusinkiewicz's rtsc, which makes the suggestive-contour
// threshold dimensionless: 1% of the reciprocal of the 10th percentile of |k1| and |k2| over
// up to 500 vertices (picked by rtsc's linear congruential sequence from 0), at most 5% of the
// bounding radius. It measures the shape, not the tessellation: the same surface meshed finer
// keeps its threshold, and a mostly flat part (a box: most curvatures 0) gets the cap, so its
// facet noise draws no suggestive lines. (rtsc caps by its minimal bounding sphere; this uses
// the bounding radius about the box centre, at most 1.7x larger.)
float rtsc_feature_size(const geometry::Curvature& curvature, float bounding_radius);

// Computes curvature (Rusinkiewicz 2004) and packs everything. Throws on an empty mesh.
ContourMesh prepare_contour_mesh(const geometry::Mesh& mesh);
ContourMesh prepare_contour_mesh(const geometry::Mesh& mesh, const geometry::Curvature& curvature);

// What every view of one mesh shares: where the image is, how far lines move forward, and
// the suggestive-contour threshold in object units.
struct ContourSetup {
    glm::vec4 center_radius;  // xyz centre, w: object-space half extent of the image
    float depth_offset;       // in [0,1] depth units
    float sc_threshold;       // object units (1/length^2)
    bool cull_back_faces;
};
ContourSetup contour_setup(const ContourMesh& mesh, const ContourParams& params);

// The GPU layout of a view frame.
gpu_layout::ContourView to_gpu(const ViewFrame& frame);

}  // namespace s2d::contours
