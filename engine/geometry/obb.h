#pragma once
// Oriented bounding boxes by principal component analysis of surface samples.
#include <vector>

#include <glm/glm.hpp>

namespace s2d::geometry {

struct Obb {
    glm::vec3 center{0.0f};
    glm::mat3 axes{1.0f};         // columns: unit axes, longest extent first, right-handed
    glm::vec3 half_extent{0.0f};  // along each axis
};

// Eigenvalues (descending) and unit eigenvectors (columns) of a symmetric 3x3 matrix (Jacobi).
void symmetric_eigen(const glm::dmat3& m, glm::dvec3& values, glm::dmat3& vectors);

// The OBB of `points`: axes from the covariance, extents from the points' spread along them.
Obb fit_obb(const std::vector<glm::vec3>& points);

}  // namespace s2d::geometry
