#include "engine/geometry/point_index.h"

#include <cstdint>
#include <limits>

#include <nanoflann.hpp>

namespace s2d::geometry {

struct PointIndex::Tree {
    struct Adaptor {
        std::vector<glm::vec3> points;
        size_t kdtree_get_point_count() const { return points.size(); }
        float kdtree_get_pt(size_t i, size_t dim) const { return points[i][int(dim)]; }
        template <class BBox>
        bool kdtree_get_bbox(BBox&) const {
            return false;
        }
    };
    using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Adaptor>, Adaptor, 3>;
    Adaptor data;
    std::unique_ptr<KdTree> index;
};

PointIndex::PointIndex(std::vector<glm::vec3> points) : tree_(std::make_unique<Tree>()) {
    tree_->data.points = std::move(points);
    tree_->index = std::make_unique<Tree::KdTree>(3, tree_->data, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    tree_->index->buildIndex();
}

PointIndex::~PointIndex() = default;
PointIndex::PointIndex(PointIndex&&) noexcept = default;
PointIndex& PointIndex::operator=(PointIndex&&) noexcept = default;

size_t PointIndex::nearest(glm::vec3 q, float* squared_distance) const {
    if (tree_->data.points.empty()) {
        if (squared_distance) *squared_distance = std::numeric_limits<float>::infinity();
        return SIZE_MAX;
    }
    size_t index = 0;
    float d2 = 0.0f;
    nanoflann::KNNResultSet<float> result(1);
    result.init(&index, &d2);
    float query[3] = {q.x, q.y, q.z};
    tree_->index->findNeighbors(result, query, nanoflann::SearchParams());
    if (squared_distance) *squared_distance = d2;
    return index;
}

const std::vector<glm::vec3>& PointIndex::points() const { return tree_->data.points; }

}  // namespace s2d::geometry
