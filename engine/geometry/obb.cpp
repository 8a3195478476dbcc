#include "engine/geometry/obb.h"

#include <algorithm>
#include <cmath>

namespace s2d::geometry {

void symmetric_eigen(const glm::dmat3& input, glm::dvec3& values, glm::dmat3& vectors) {
    double a[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a[i][j] = input[j][i];
    double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int sweep = 0; sweep < 50; ++sweep) {
        double off = std::abs(a[0][1]) + std::abs(a[0][2]) + std::abs(a[1][2]);
        if (off < 1e-15) break;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (std::abs(a[p][q]) < 1e-300) continue;
                double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
                double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
                for (int k = 0; k < 3; ++k) {  // A = J^T A J
                    double akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for (int k = 0; k < 3; ++k) {
                    double apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for (int k = 0; k < 3; ++k) {
                    double vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c * vkp - s * vkq;
                    v[k][q] = s * vkp + c * vkq;
                }
            }
    }
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int x, int y) { return a[x][x] > a[y][y]; });
    for (int i = 0; i < 3; ++i) {
        values[i] = a[order[i]][order[i]];
        vectors[i] = glm::dvec3(v[0][order[i]], v[1][order[i]], v[2][order[i]]);
    }
}

Obb fit_obb(const std::vector<glm::vec3>& points) {
    Obb box;
    if (points.empty()) return box;
    glm::dvec3 mean(0.0);
    for (const glm::vec3& p : points) mean += glm::dvec3(p);
    mean /= double(points.size());
    glm::dmat3 cov(0.0);
    for (const glm::vec3& p : points) {
        glm::dvec3 d = glm::dvec3(p) - mean;
        cov += glm::outerProduct(d, d);
    }
    glm::dvec3 values;
    glm::dmat3 vectors;
    symmetric_eigen(cov, values, vectors);
    vectors[2] = glm::cross(vectors[0], vectors[1]);  // right-handed
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const glm::vec3& p : points) {
        glm::dvec3 d = glm::dvec3(p) - mean;
        glm::dvec3 c(glm::dot(d, vectors[0]), glm::dot(d, vectors[1]), glm::dot(d, vectors[2]));
        lo = glm::min(lo, c);
        hi = glm::max(hi, c);
    }
    glm::dvec3 mid = 0.5 * (lo + hi);
    box.center = glm::vec3(mean + vectors * mid);
    box.axes = glm::mat3(vectors);
    box.half_extent = glm::vec3(0.5 * (hi - lo));
    return box;
}

}  // namespace s2d::geometry
