#include "engine/assembly/stitching.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/geometry/point_index.h"

namespace s2d::assembly {

Connector connector(const geometry::Mesh& mesh, const std::vector<glm::vec3>& points, float radius) {
    Connector c{{glm::vec3(std::numeric_limits<float>::max()), glm::vec3(-std::numeric_limits<float>::max())}, 0};
    float r2 = radius * radius;
    for (const glm::vec3& v : mesh.positions)
        for (const glm::vec3& p : points)
            if (glm::dot(v - p, v - p) <= r2) {
                c.box.lo = glm::min(c.box.lo, v);
                c.box.hi = glm::max(c.box.hi, v);
                ++c.vertices;
                break;
            }
    if (c.vertices == 0) c.box = {};
    return c;
}

PartTransform smoothness_scaling(const Connector& sp, const Connector& sq, const Connector& pp, const Connector& pq,
                                 const StitchParams& params, glm::bvec3* axis_mask) {
    glm::vec3 scale(1.0f);
    glm::bvec3 mask(false);
    if (sp.vertices >= 3 && sq.vertices >= 3 && pp.vertices >= 3 && pq.vertices >= 3) {
        glm::vec3 a = sp.box.size(), b = sq.box.size(), c = pp.box.size(), d = pq.box.size();
        float floor = 1e-3f;
        for (int i = 0; i < 3; ++i) {
            if (a[i] < floor || b[i] < floor || c[i] < floor || d[i] < floor) continue;
            float source_ratio = a[i] / b[i];
            if (source_ratio > params.smooth_ratio || source_ratio < 1.0f / params.smooth_ratio) continue;
            // Keep the source's (near 1) ratio of the two connectors against the new neighbour.
            float s = source_ratio * d[i] / c[i];
            if (!std::isfinite(s)) continue;
            scale[i] = std::clamp(s, 1.0f / params.max_scale, params.max_scale);
            mask[i] = true;
        }
    }
    if (axis_mask) *axis_mask = mask;
    return scaling_about(pp.box.centre(), scale);
}

int sew_open_borders(geometry::Mesh& part, const geometry::Mesh& neighbour, float distance) {
    std::vector<glm::uvec2> theirs = geometry::boundary_edges(neighbour);
    std::vector<glm::uvec2> ours = geometry::boundary_edges(part);
    if (theirs.empty() || ours.empty()) return 0;
    std::vector<glm::vec3> border;
    for (const glm::uvec2& e : theirs) border.push_back(neighbour.positions[e.x]);
    geometry::PointIndex index(std::move(border));
    std::vector<uint32_t> vertices;
    for (const glm::uvec2& e : ours) vertices.push_back(e.x);
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    int moved = 0;
    for (uint32_t v : vertices) {
        float d2 = 0.0f;
        size_t nearest = index.nearest(part.positions[v], &d2);
        if (nearest == SIZE_MAX || d2 > distance * distance) continue;
        part.positions[v] = index.points()[nearest];
        ++moved;
    }
    return moved;
}

}  // namespace s2d::assembly
