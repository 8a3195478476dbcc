#include "engine/geometry/curves.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace s2d::geometry {
namespace {

// One centripetal Catmull-Rom segment from p1 to p2, at parameter u in [0,1] (Barry-Goldman's
// pyramid form).
glm::vec3 centripetal(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, float u) {
    auto knot = [](float t, glm::vec3 a, glm::vec3 b) { return t + std::max(std::sqrt(glm::distance(a, b)), 1e-6f); };
    float t0 = 0.0f, t1 = knot(t0, p0, p1), t2 = knot(t1, p1, p2), t3 = knot(t2, p2, p3);
    float t = t1 + u * (t2 - t1);
    glm::vec3 a1 = ((t1 - t) * p0 + (t - t0) * p1) / (t1 - t0);
    glm::vec3 a2 = ((t2 - t) * p1 + (t - t1) * p2) / (t2 - t1);
    glm::vec3 a3 = ((t3 - t) * p2 + (t - t2) * p3) / (t3 - t2);
    glm::vec3 b1 = ((t2 - t) * a1 + (t - t0) * a2) / (t2 - t0);
    glm::vec3 b2 = ((t3 - t) * a2 + (t - t1) * a3) / (t3 - t1);
    return ((t2 - t) * b1 + (t - t1) * b2) / (t2 - t1);
}

}  // namespace

float polyline_length(const std::vector<glm::vec3>& points) {
    float length = 0.0f;
    for (size_t i = 1; i < points.size(); ++i) length += glm::distance(points[i - 1], points[i]);
    return length;
}

std::vector<glm::vec3> resample_by_length(const std::vector<glm::vec3>& points, int samples) {
    if (points.size() < 2 || samples < 2)
        throw std::invalid_argument("resample_by_length: needs two points and two samples");
    std::vector<float> at(points.size(), 0.0f);
    for (size_t i = 1; i < points.size(); ++i) at[i] = at[i - 1] + glm::distance(points[i - 1], points[i]);
    std::vector<glm::vec3> out;
    out.reserve(size_t(samples));
    size_t segment = 1;
    for (int s = 0; s < samples; ++s) {
        float want = at.back() * float(s) / float(samples - 1);
        while (segment + 1 < points.size() && at[segment] < want) ++segment;
        float span = at[segment] - at[segment - 1];
        float u = span > 0.0f ? std::clamp((want - at[segment - 1]) / span, 0.0f, 1.0f) : 0.0f;
        out.push_back(glm::mix(points[segment - 1], points[segment], u));
    }
    out.front() = points.front();
    out.back() = points.back();
    return out;
}

std::vector<glm::vec3> catmull_rom(const std::vector<glm::vec3>& points, int samples) {
    if (points.size() < 2 || samples < 2)
        throw std::invalid_argument("catmull_rom: needs two control points and two samples");
    // Dense sampling of each segment first, then even spacing by length.
    const int per_segment = 32;
    std::vector<glm::vec3> dense;
    for (size_t i = 0; i + 1 < points.size(); ++i) {
        glm::vec3 p1 = points[i], p2 = points[i + 1];
        glm::vec3 p0 = i > 0 ? points[i - 1] : 2.0f * p1 - p2;  // mirrored end tangents
        glm::vec3 p3 = i + 2 < points.size() ? points[i + 2] : 2.0f * p2 - p1;
        for (int k = 0; k < per_segment; ++k)
            dense.push_back(centripetal(p0, p1, p2, p3, float(k) / float(per_segment)));
    }
    dense.push_back(points.back());
    return resample_by_length(dense, samples);
}

std::vector<glm::vec2> catmull_rom(const std::vector<glm::vec2>& points, int samples) {
    std::vector<glm::vec3> lifted;
    for (glm::vec2 p : points) lifted.push_back({p, 0.0f});
    std::vector<glm::vec2> out;
    for (glm::vec3 p : catmull_rom(lifted, samples)) out.push_back({p.x, p.y});
    return out;
}

std::vector<glm::vec3> bezier(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, int samples) {
    if (samples < 2) throw std::invalid_argument("bezier: needs two samples");
    std::vector<glm::vec3> out;
    for (int s = 0; s < samples; ++s) {
        float t = float(s) / float(samples - 1), u = 1.0f - t;
        out.push_back(u * u * u * p0 + 3.0f * u * u * t * p1 + 3.0f * u * t * t * p2 + t * t * t * p3);
    }
    return out;
}

}  // namespace s2d::geometry
