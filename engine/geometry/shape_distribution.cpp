#include "engine/geometry/shape_distribution.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include "engine/geometry/sampling.h"

namespace s2d::geometry {

std::vector<float> d2_distribution(const Mesh& mesh, const D2Params& params) {
    std::vector<float> hist(size_t(params.bins), 0.0f);
    std::vector<glm::vec3> points = sample_surface(mesh, 2 * params.pairs, params.seed);
    if (points.size() < 2) return hist;
    std::vector<float> d(params.pairs);
    double sum = 0.0;
    for (size_t i = 0; i < params.pairs; ++i) {
        d[i] = glm::distance(points[2 * i], points[2 * i + 1]);
        sum += d[i];
    }
    double mean = sum / double(params.pairs);
    // No distribution of a surface with no extent, or with coordinates that are not finite
    // (the readers refuse those; this keeps the cast below defined whatever it is given).
    if (!(mean > 0.0) || !std::isfinite(mean)) return hist;
    for (float x : d) {
        int b = int(double(x) / mean / double(params.max_ratio) * params.bins);
        if (b >= 0 && b < params.bins) hist[size_t(b)] += 1.0f;
    }
    float total = 0.0f;
    for (float h : hist) total += h;
    if (total > 0.0f)
        for (float& h : hist) h /= total;
    return hist;
}

float d2_distance(const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) throw std::invalid_argument("D2 distributions differ in length");
    float s = 0.0f;
    for (size_t i = 0; i < a.size(); ++i) s += std::abs(a[i] - b[i]);
    return s;
}

}  // namespace s2d::geometry
