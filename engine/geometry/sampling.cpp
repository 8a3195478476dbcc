#include "engine/geometry/sampling.h"

#include <algorithm>
#include <cmath>

namespace s2d::geometry {

double unit_uniform(std::mt19937_64& rng) {
    const double r = double(rng()) * 0x1p-64;
    return r >= 1.0 ? std::nextafter(1.0, 0.0) : r;
}

std::vector<glm::vec3> sample_surface(const Mesh& mesh, size_t count, uint64_t seed,
                                      const std::vector<uint32_t>& faces) {
    std::vector<uint32_t> all;
    const std::vector<uint32_t>* list = &faces;
    if (faces.empty()) {
        all.resize(mesh.faces.size());
        for (uint32_t i = 0; i < all.size(); ++i) all[i] = i;
        list = &all;
    }
    std::vector<double> cumulative;
    cumulative.reserve(list->size());
    double total = 0.0;
    for (uint32_t f : *list) {
        const glm::uvec3& t = mesh.faces[f];
        glm::dvec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
        total += 0.5 * glm::length(glm::cross(b - a, c - a));
        cumulative.push_back(total);
    }
    std::vector<glm::vec3> points;
    if (list->empty() || total <= 0.0) return points;
    std::mt19937_64 rng(seed);
    points.reserve(count);
    for (size_t i = 0; i < count; ++i) {
        double r = unit_uniform(rng) * total;
        size_t k = size_t(std::lower_bound(cumulative.begin(), cumulative.end(), r) - cumulative.begin());
        k = std::min(k, list->size() - 1);
        const glm::uvec3& t = mesh.faces[(*list)[k]];
        double s = std::sqrt(unit_uniform(rng)), v = unit_uniform(rng);
        glm::dvec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
        points.push_back(glm::vec3(a * (1.0 - s) + b * (s * (1.0 - v)) + c * (s * v)));
    }
    return points;
}

}  // namespace s2d::geometry
