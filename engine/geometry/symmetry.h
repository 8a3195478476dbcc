#pragma once
// Reflectional symmetry of point sets (a simpler stand-in for Mitra et al. 2006's detector,
// measured on the test set): a plane is scored by how far the mirror images of one point set
// fall from another (or the same) set, relative to the set's size.
#include <vector>

#include <glm/glm.hpp>

#include "engine/geometry/point_index.h"

namespace s2d::geometry {

struct Plane {
    glm::vec3 normal{1.0f, 0.0f, 0.0f};  // unit
    float offset = 0.0f;                 // plane: dot(normal, x) = offset
    glm::vec3 reflect(glm::vec3 p) const { return p - 2.0f * (glm::dot(normal, p) - offset) * normal; }
};

// Mean distance from the mirror images of `points` to their nearest neighbour in `target`.
float mirror_error(const std::vector<glm::vec3>& points, const PointIndex& target, const Plane& plane);

struct SymmetryResult {
    Plane plane;
    float error = 0.0f;  // mirror_error / bounding diagonal
    bool found = false;  // error below the threshold
};

// The best global reflection plane of `points` among planes through their centroid with the
// principal axes and the coordinate axes as normals. `threshold`: largest error, as a
// fraction of the bounding-box diagonal, that still counts as symmetric.
SymmetryResult detect_global_symmetry(const std::vector<glm::vec3>& points, float threshold = 0.02f);

}  // namespace s2d::geometry
