#pragma once
// Nearest-neighbour queries over a point set (nanoflann's k-d tree).
#include <memory>
#include <vector>

#include <glm/glm.hpp>

namespace s2d::geometry {

class PointIndex {
public:
    explicit PointIndex(std::vector<glm::vec3> points);
    ~PointIndex();
    PointIndex(PointIndex&&) noexcept;
    PointIndex& operator=(PointIndex&&) noexcept;

    // Index of and squared distance to the nearest point; index SIZE_MAX when empty.
    size_t nearest(glm::vec3 q, float* squared_distance = nullptr) const;
    const std::vector<glm::vec3>& points() const;

private:
    struct Tree;
    std::unique_ptr<Tree> tree_;
};

}  // namespace s2d::geometry
