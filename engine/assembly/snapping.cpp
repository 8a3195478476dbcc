#include "engine/assembly/snapping.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "engine/assembly/part_transform.h"

namespace s2d::assembly {
namespace {

glm::vec3 closest_on_triangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    // Ericson, "Real-Time Collision Detection", 5.1.5: by Voronoi regions of the triangle.
    glm::vec3 ab = b - a, ac = c - a, ap = p - a;
    float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0f && d2 <= 0.0f) return a;
    glm::vec3 bp = p - b;
    float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0f && d4 <= d3) return b;
    float vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) return a + ab * (d1 / (d1 - d3));
    glm::vec3 cp = p - c;
    float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0f && d5 <= d6) return c;
    float vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) return a + ac * (d2 / (d2 - d6));
    float va = d3 * d6 - d5 * d4;
    if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f)
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    float denom = 1.0f / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

// Rotation of the polar decomposition A = R S (Higham's iteration R <- (R + R^-T) / 2).
glm::dmat3 polar_rotation(const glm::dmat3& a, const glm::dmat3& fallback) {
    double det = glm::determinant(a);
    if (!(std::abs(det) > 1e-18)) return fallback;
    glm::dmat3 r = a;
    for (int i = 0; i < 20; ++i) {
        glm::dmat3 next = 0.5 * (r + glm::transpose(glm::inverse(r)));
        double change = 0.0;
        for (int c = 0; c < 3; ++c) change += glm::length(next[c] - r[c]);
        r = next;
        if (change < 1e-12) break;
    }
    if (glm::determinant(r) < 0.0) return fallback;  // a reflection is no rotation
    return r;
}

struct ClusterGrid {
    glm::vec3 origin;
    float cell = 1.0f;
    glm::ivec3 cells{1};
    int corner_index(glm::ivec3 c) const { return (c.z * (cells.y + 1) + c.y) * (cells.x + 1) + c.x; }
    int corners() const { return (cells.x + 1) * (cells.y + 1) * (cells.z + 1); }
    // The eight clusters of a point and their trilinear weights.
    void weights(glm::vec3 p, int idx[8], float w[8]) const {
        glm::vec3 g = (p - origin) / cell;
        glm::ivec3 c = glm::clamp(glm::ivec3(glm::floor(g)), glm::ivec3(0), cells - 1);
        glm::vec3 f = glm::clamp(g - glm::vec3(c), 0.0f, 1.0f);
        for (int k = 0; k < 8; ++k) {
            glm::ivec3 o(k & 1, (k >> 1) & 1, (k >> 2) & 1);
            idx[k] = corner_index(c + o);
            w[k] = (o.x ? f.x : 1 - f.x) * (o.y ? f.y : 1 - f.y) * (o.z ? f.z : 1 - f.z);
        }
    }
};

struct ClusterFit {
    glm::dvec3 rest_centre{0.0}, centre{0.0};
    glm::dmat3 rotation{1.0};
    double weight = 0.0;
};

// Solves K c = r for the coefficients of radial basis functions at `centres` (Gaussian
// elimination with partial pivoting; a small ridge keeps coincident centres solvable).
template <class Kernel>
std::vector<glm::dvec3> solve_kernel_system(const std::vector<glm::dvec3>& centres, const std::vector<glm::dvec3>& r,
                                            Kernel kernel) {
    const size_t n = centres.size();
    std::vector<double> k(n * n);
    std::vector<glm::dvec3> c = r;
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n; ++j) k[i * n + j] = kernel(centres[i], centres[j]) + (i == j ? 1e-6 : 0.0);
    for (size_t col = 0; col < n; ++col) {
        size_t pivot = col;
        for (size_t i = col + 1; i < n; ++i)
            if (std::abs(k[i * n + col]) > std::abs(k[pivot * n + col])) pivot = i;
        if (std::abs(k[pivot * n + col]) < 1e-12) continue;
        if (pivot != col) {
            for (size_t j = 0; j < n; ++j) std::swap(k[col * n + j], k[pivot * n + j]);
            std::swap(c[col], c[pivot]);
        }
        for (size_t i = col + 1; i < n; ++i) {
            double f = k[i * n + col] / k[col * n + col];
            if (f == 0.0) continue;
            for (size_t j = col; j < n; ++j) k[i * n + j] -= f * k[col * n + j];
            c[i] -= f * c[col];
        }
    }
    for (size_t i = n; i-- > 0;) {
        if (std::abs(k[i * n + i]) < 1e-12) {
            c[i] = glm::dvec3(0.0);
            continue;
        }
        for (size_t j = i + 1; j < n; ++j) c[i] -= k[i * n + j] * c[j];
        c[i] /= k[i * n + i];
    }
    return c;
}

}  // namespace

glm::vec3 closest_point_on_mesh(const geometry::Mesh& mesh, glm::vec3 q) {
    glm::vec3 best = q;
    float best_d = std::numeric_limits<float>::max();
    for (const glm::uvec3& f : mesh.faces) {
        glm::vec3 c = closest_on_triangle(q, mesh.positions[f.x], mesh.positions[f.y], mesh.positions[f.z]);
        float d = glm::dot(c - q, c - q);
        if (d < best_d) best_d = d, best = c;
    }
    return best;
}

float mesh_gap(const geometry::Mesh& a, const geometry::Mesh& b, float beyond) {
    float gap = beyond;
    auto one_way = [&](const geometry::Mesh& from, const geometry::Mesh& to) {
        const Box box = box_of(to);
        for (const glm::vec3& v : from.positions) {
            glm::vec3 outside = glm::max(glm::max(box.lo - v, v - box.hi), glm::vec3(0.0f));
            if (glm::length(outside) >= gap) continue;  // no nearer than the box: cannot beat the best
            gap = std::min(gap, glm::distance(v, closest_point_on_mesh(to, v)));
        }
    };
    one_way(a, b);
    one_way(b, a);
    return gap;
}

SnapResult snap_by_shape_matching(geometry::Mesh& mesh, const std::vector<SnapTarget>& targets,
                                  const SnapParams& params) {
    SnapResult result;
    if (targets.empty() || mesh.positions.empty()) {
        for (const SnapTarget& t : targets) result.moved_points.push_back(t.point);
        return result;
    }
    const Box box = box_of(mesh);
    const float diag = std::max(glm::length(box.size()), 1e-6f);

    glm::vec3 mean(0.0f);
    for (const SnapTarget& t : targets) mean += t.target - t.point;
    mean /= float(targets.size());
    float spread = 0.0f;
    for (const SnapTarget& t : targets) spread = std::max(spread, glm::length(t.target - t.point - mean));
    if (spread < 1e-4f * diag) {
        for (glm::vec3& p : mesh.positions) p += mean;
        for (const SnapTarget& t : targets) result.moved_points.push_back(t.point + mean);
        result.rigid = true;
        return result;
    }

    const std::vector<glm::vec3> rest = mesh.positions;
    const size_t nv = rest.size();
    // Dragged vertices: those near a contact point take its displacement (averaged where two overlap).
    const float radius = params.handle_radius * diag;
    std::vector<glm::vec3> drag(nv, glm::vec3(0.0f));
    std::vector<int> dragged_by(nv, 0);
    for (const SnapTarget& t : targets) {
        size_t nearest = 0;
        float nearest_d = std::numeric_limits<float>::max();
        bool any = false;
        for (size_t i = 0; i < nv; ++i) {
            float d = glm::distance(rest[i], t.point);
            if (d < nearest_d) nearest_d = d, nearest = i;
            if (d <= radius) drag[i] += t.target - t.point, ++dragged_by[i], any = true;
        }
        if (!any) drag[nearest] += t.target - t.point, ++dragged_by[nearest];
    }

    // Particles: every dragged vertex, and an even subset of the others.
    std::vector<uint32_t> particles;
    size_t free_count = 0;
    for (size_t i = 0; i < nv; ++i) free_count += dragged_by[i] == 0;
    size_t stride = std::max<size_t>(1, free_count / size_t(std::max(1, params.max_particles)));
    for (size_t i = 0, k = 0; i < nv; ++i) {
        if (dragged_by[i])
            particles.push_back(uint32_t(i));
        else if (k++ % stride == 0)
            particles.push_back(uint32_t(i));
    }

    ClusterGrid grid;
    float longest = std::max({box.size().x, box.size().y, box.size().z, 1e-6f});
    grid.cell = longest / float(std::max(1, params.cells));
    grid.cells = glm::max(glm::ivec3(glm::ceil(box.size() / grid.cell - 1e-4f)), glm::ivec3(1));
    grid.origin = box.centre() - 0.5f * grid.cell * glm::vec3(grid.cells);

    const size_t np = particles.size();
    std::vector<std::array<int, 8>> idx(np);
    std::vector<std::array<float, 8>> w(np);
    std::vector<glm::dvec3> x(np), x0(np);
    std::vector<bool> pinned(np);
    // Start from the displacements spread by inverse squared distance: fewer iterations.
    for (size_t k = 0; k < np; ++k) {
        uint32_t i = particles[k];
        grid.weights(rest[i], idx[k].data(), w[k].data());
        x0[k] = glm::dvec3(rest[i]);
        pinned[k] = dragged_by[i] > 0;
        if (pinned[k]) {
            x[k] = x0[k] + glm::dvec3(drag[i] / float(dragged_by[i]));
        } else {
            glm::dvec3 sum(0.0);
            double wsum = 0.0;
            for (const SnapTarget& t : targets) {
                double d2 = glm::dot(glm::dvec3(rest[i] - t.point), glm::dvec3(rest[i] - t.point)) + 1e-6 * diag * diag;
                sum += glm::dvec3(t.target - t.point) / d2;
                wsum += 1.0 / d2;
            }
            x[k] = x0[k] + sum / wsum;
        }
    }

    std::vector<ClusterFit> clusters(size_t(grid.corners()));
    for (size_t k = 0; k < np; ++k)
        for (int j = 0; j < 8; ++j) {
            clusters[size_t(idx[k][j])].rest_centre += double(w[k][j]) * x0[k];
            clusters[size_t(idx[k][j])].weight += double(w[k][j]);
        }
    for (ClusterFit& c : clusters)
        if (c.weight > 0.0) c.rest_centre /= c.weight;

    auto goal_of = [&](const std::array<int, 8>& id, const std::array<float, 8>& wt, glm::dvec3 p0) {
        glm::dvec3 g(0.0);
        double ws = 0.0;
        for (int j = 0; j < 8; ++j) {
            const ClusterFit& c = clusters[size_t(id[j])];
            if (c.weight <= 0.0 || wt[j] <= 0.0f) continue;
            g += double(wt[j]) * (c.rotation * (p0 - c.rest_centre) + c.centre);
            ws += double(wt[j]);
        }
        return ws > 0.0 ? g / ws : p0;
    };

    std::vector<glm::dmat3> apq(clusters.size());
    double tol = double(params.tolerance) * diag;
    std::vector<glm::dvec3> goals(np);
    for (int it = 0; it < params.max_iterations; ++it) {
        result.iterations = it + 1;
        for (ClusterFit& c : clusters) c.centre = glm::dvec3(0.0);
        for (size_t k = 0; k < np; ++k)
            for (int j = 0; j < 8; ++j) clusters[size_t(idx[k][j])].centre += double(w[k][j]) * x[k];
        for (size_t c = 0; c < clusters.size(); ++c) {
            if (clusters[c].weight > 0.0) clusters[c].centre /= clusters[c].weight;
            apq[c] = glm::dmat3(0.0);
        }
        for (size_t k = 0; k < np; ++k)
            for (int j = 0; j < 8; ++j) {
                size_t c = size_t(idx[k][j]);
                apq[c] +=
                    double(w[k][j]) * glm::outerProduct(x[k] - clusters[c].centre, x0[k] - clusters[c].rest_centre);
            }
        for (size_t c = 0; c < clusters.size(); ++c)
            if (clusters[c].weight > 0.0) clusters[c].rotation = polar_rotation(apq[c], clusters[c].rotation);
        double moved = 0.0;
        for (size_t k = 0; k < np; ++k) {
            goals[k] = goal_of(idx[k], w[k], x0[k]);
            if (pinned[k]) continue;
            moved = std::max(moved, glm::length(goals[k] - x[k]));
            x[k] = goals[k];
        }
        if (moved < tol) break;
    }
    double err = 0.0;
    for (size_t k = 0; k < np; ++k) err += glm::dot(x[k] - goals[k], x[k] - goals[k]);
    result.rigidity_error = float(std::sqrt(err / double(np)) / diag);

    // Every vertex follows the clusters' smooth field. What the field leaves between a contact
    // point and its target is closed by a smooth correction: compactly supported radial basis
    // functions (Wendland's C2 kernel) centred on the contact points, interpolating the
    // residuals exactly there and fading to nothing a few cells away. Moving the dragged
    // vertices one by one instead would fold thin, coarse parts.
    auto field = [&](glm::vec3 p) {
        std::array<int, 8> id;
        std::array<float, 8> wt;
        grid.weights(p, id.data(), wt.data());
        return goal_of(id, wt, glm::dvec3(p));
    };
    const size_t nt = targets.size();
    const double support = 0.35 * double(diag);
    auto kernel = [&](glm::dvec3 a, glm::dvec3 b) {
        double r = glm::length(a - b) / support;
        if (r >= 1.0) return 0.0;
        double t = 1.0 - r;
        return t * t * t * t * (4.0 * r + 1.0);
    };
    std::vector<glm::dvec3> residual(nt), centres(nt);
    for (size_t k = 0; k < nt; ++k) {
        centres[k] = glm::dvec3(targets[k].point);
        residual[k] = glm::dvec3(targets[k].target) - field(targets[k].point);
    }
    std::vector<glm::dvec3> coeff = solve_kernel_system(centres, residual, kernel);
    auto corrected = [&](glm::vec3 p) {
        glm::dvec3 q = field(p);
        for (size_t k = 0; k < nt; ++k) q += kernel(glm::dvec3(p), centres[k]) * coeff[k];
        return glm::vec3(q);
    };
    for (size_t i = 0; i < nv; ++i) mesh.positions[i] = corrected(rest[i]);
    for (const SnapTarget& t : targets) result.moved_points.push_back(corrected(t.point));

    // Quality: edge strain and faces turned over.
    double strain = 0.0;
    size_t edges = 0;
    for (const glm::uvec3& f : mesh.faces) {
        for (int e = 0; e < 3; ++e) {
            uint32_t a = f[e], b = f[(e + 1) % 3];
            float l0 = glm::distance(rest[a], rest[b]);
            if (l0 <= 0.0f) continue;
            strain += std::abs(glm::distance(mesh.positions[a], mesh.positions[b]) / l0 - 1.0f);
            ++edges;
        }
        glm::vec3 n0 = glm::cross(rest[f.y] - rest[f.x], rest[f.z] - rest[f.x]);
        glm::vec3 n1 = glm::cross(mesh.positions[f.y] - mesh.positions[f.x], mesh.positions[f.z] - mesh.positions[f.x]);
        if (glm::dot(n0, n1) < 0.0f) ++result.inverted_faces;
    }
    result.edge_strain = edges ? float(strain / double(edges)) : 0.0f;
    return result;
}

}  // namespace s2d::assembly
