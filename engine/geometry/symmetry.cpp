#include "engine/geometry/symmetry.h"

#include "engine/geometry/obb.h"

namespace s2d::geometry {

float mirror_error(const std::vector<glm::vec3>& points, const PointIndex& target, const Plane& plane) {
    if (points.empty()) return 0.0f;
    double sum = 0.0;
    for (const glm::vec3& p : points) {
        float d2 = 0.0f;
        target.nearest(plane.reflect(p), &d2);
        sum += std::sqrt(double(d2));
    }
    return float(sum / double(points.size()));
}

SymmetryResult detect_global_symmetry(const std::vector<glm::vec3>& points, float threshold) {
    SymmetryResult best;
    if (points.empty()) return best;
    glm::vec3 lo(1e30f), hi(-1e30f), mean(0.0f);
    for (const glm::vec3& p : points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
        mean += p;
    }
    mean /= float(points.size());
    float diagonal = glm::length(hi - lo);
    Obb box = fit_obb(points);
    std::vector<glm::vec3> normals = {box.axes[0], box.axes[1], box.axes[2], {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    PointIndex index(points);
    best.error = 1e30f;
    std::vector<float> errors;
    for (glm::vec3 n : normals) {
        Plane plane{glm::normalize(n), glm::dot(glm::normalize(n), mean)};
        float e = mirror_error(points, index, plane) / diagonal;
        errors.push_back(e);
        if (e < best.error) {
            best.error = e;
            best.plane = plane;
        }
    }
    // Models arrive axis-aligned: a coordinate plane nearly as good as the best principal one
    // (sampling noise tilts principal axes a little) is the truer plane; and among several
    // good planes (a round table has many) x = const, the left-right plane of the model
    // frame, is the one placement uses.
    if (errors[3] <= 1.5f * best.error && errors[3] < threshold) {
        best.plane = {normals[3], glm::dot(normals[3], mean)};
        best.error = errors[3];
    } else
        for (size_t i = 3; i < normals.size(); ++i)
            if (errors[i] <= 1.15f * best.error &&
                glm::dot(best.plane.normal, normals[i]) * glm::dot(best.plane.normal, normals[i]) > 0.5f) {
                best.plane = {normals[i], glm::dot(normals[i], mean)};
                best.error = errors[i];
                break;
            }
    best.found = best.error < threshold;
    return best;
}

}  // namespace s2d::geometry
