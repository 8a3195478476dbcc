#include "engine/geometry/curvature.h"

#include <array>
#include <cmath>

namespace s2d::geometry {
namespace {

using glm::dvec3;

// Solves the N x N system A x = b by Gaussian elimination with partial pivoting; false when
// singular.
template <int N>
bool solve(std::array<std::array<double, N>, N> a, std::array<double, N> b, std::array<double, N>& x) {
    for (int col = 0; col < N; ++col) {
        int pivot = col;
        for (int r = col + 1; r < N; ++r)
            if (std::abs(a[r][col]) > std::abs(a[pivot][col])) pivot = r;
        if (std::abs(a[pivot][col]) < 1e-300) return false;
        std::swap(a[col], a[pivot]);
        std::swap(b[col], b[pivot]);
        for (int r = col + 1; r < N; ++r) {
            double f = a[r][col] / a[col][col];
            for (int c = col; c < N; ++c) a[r][c] -= f * a[col][c];
            b[r] -= f * b[col];
        }
    }
    for (int r = N - 1; r >= 0; --r) {
        double s = b[r];
        for (int c = r + 1; c < N; ++c) s -= a[r][c] * x[c];
        x[r] = s / a[r][r];
    }
    return true;
}

// Rotates vector x by the rotation that takes unit `from` onto unit `to` about their common
// perpendicular (Rodrigues). Used to bring one tangent frame into another's tangent plane.
dvec3 rotate_between(dvec3 x, dvec3 from, dvec3 to) {
    dvec3 axis = glm::cross(from, to);
    double s = glm::length(axis);
    double c = glm::dot(from, to);
    if (s < 1e-12) return c >= 0.0 ? x : -x;
    dvec3 k = axis / s;
    return x * c + glm::cross(k, x) * s + k * glm::dot(k, x) * (1.0 - c);
}

// Second fundamental form (e, f, g) evaluated on two tangent vectors given in its own frame.
double form2(const dvec3& efg, double x1, double x2, double y1, double y2) {
    return efg.x * x1 * y1 + efg.y * (x1 * y2 + x2 * y1) + efg.z * x2 * y2;
}

// Symmetric 3-tensor (a, b, c, d) evaluated on three tangent vectors in its own frame.
double form3(const glm::dvec4& t, const double* x, const double* y, const double* z) {
    double c[2][2][2];
    c[0][0][0] = t.x;
    c[0][0][1] = c[0][1][0] = c[1][0][0] = t.y;
    c[0][1][1] = c[1][0][1] = c[1][1][0] = t.z;
    c[1][1][1] = t.w;
    double s = 0.0;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
            for (int k = 0; k < 2; ++k) s += c[i][j][k] * x[i] * y[j] * z[k];
    return s;
}

// Voronoi-style area of each corner of each face (Meyer et al. 2003, with the obtuse-triangle
// rule), so a vertex's area is the sum of its corners'.
std::vector<glm::dvec3> corner_areas(const Mesh& mesh) {
    std::vector<glm::dvec3> areas(mesh.faces.size());
    for (size_t i = 0; i < mesh.faces.size(); ++i) {
        const glm::uvec3& f = mesh.faces[i];
        dvec3 p[3] = {mesh.positions[f.x], mesh.positions[f.y], mesh.positions[f.z]};
        dvec3 e[3] = {p[2] - p[1], p[0] - p[2], p[1] - p[0]};  // e[k] is opposite corner k
        double area = 0.5 * glm::length(glm::cross(e[0], e[1]));
        double l2[3] = {glm::dot(e[0], e[0]), glm::dot(e[1], e[1]), glm::dot(e[2], e[2])};
        double ew[3] = {l2[0] * (l2[1] + l2[2] - l2[0]), l2[1] * (l2[2] + l2[0] - l2[1]),
                        l2[2] * (l2[0] + l2[1] - l2[2])};
        glm::dvec3 ca;
        if (ew[0] <= 0.0) {  // obtuse at corner 0
            ca[1] = -0.25 * l2[2] * area / glm::dot(e[0], e[2]);
            ca[2] = -0.25 * l2[1] * area / glm::dot(e[0], e[1]);
            ca[0] = area - ca[1] - ca[2];
        } else if (ew[1] <= 0.0) {
            ca[2] = -0.25 * l2[0] * area / glm::dot(e[1], e[0]);
            ca[0] = -0.25 * l2[2] * area / glm::dot(e[1], e[2]);
            ca[1] = area - ca[2] - ca[0];
        } else if (ew[2] <= 0.0) {
            ca[0] = -0.25 * l2[1] * area / glm::dot(e[2], e[1]);
            ca[1] = -0.25 * l2[0] * area / glm::dot(e[2], e[0]);
            ca[2] = area - ca[0] - ca[1];
        } else {
            double scale = 0.5 * area / (ew[0] + ew[1] + ew[2]);
            for (int k = 0; k < 3; ++k) ca[k] = scale * (ew[(k + 1) % 3] + ew[(k + 2) % 3]);
        }
        areas[i] = ca;
    }
    return areas;
}

struct FaceFrame {
    dvec3 t, b, n;
};

FaceFrame face_frame(const dvec3 p[3]) {
    FaceFrame fr;
    fr.t = glm::normalize(p[1] - p[0]);
    fr.n = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
    fr.b = glm::cross(fr.n, fr.t);
    return fr;
}

}  // namespace

std::vector<glm::vec3> vertex_normals(const Mesh& mesh) {
    std::vector<dvec3> acc(mesh.positions.size(), dvec3(0.0));
    for (const glm::uvec3& f : mesh.faces) {
        dvec3 p[3] = {mesh.positions[f.x], mesh.positions[f.y], mesh.positions[f.z]};
        for (int k = 0; k < 3; ++k) {
            dvec3 a = p[(k + 1) % 3] - p[k];
            dvec3 b = p[(k + 2) % 3] - p[k];
            double w = glm::dot(a, a) * glm::dot(b, b);
            if (w > 0.0) acc[f[k]] += glm::cross(a, b) / w;
        }
    }
    std::vector<glm::vec3> normals(acc.size());
    for (size_t i = 0; i < acc.size(); ++i) {
        double len = glm::length(acc[i]);
        normals[i] = len > 0.0 ? glm::vec3(acc[i] / len) : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    return normals;
}

Curvature estimate_curvature(const Mesh& mesh) {
    const size_t nv = mesh.positions.size();
    const size_t nf = mesh.faces.size();
    Curvature out;
    out.normals = vertex_normals(mesh);

    std::vector<glm::dvec3> corners = corner_areas(mesh);
    std::vector<double> point_area(nv, 0.0);
    for (size_t i = 0; i < nf; ++i)
        for (int k = 0; k < 3; ++k) point_area[mesh.faces[i][k]] += corners[i][k];

    // Initial tangent frame per vertex: any edge, made perpendicular to the normal.
    std::vector<dvec3> u(nv, dvec3(0.0)), v(nv, dvec3(0.0));
    std::vector<dvec3> n(nv);
    for (size_t i = 0; i < nv; ++i) n[i] = out.normals[i];
    for (const glm::uvec3& f : mesh.faces)
        for (int k = 0; k < 3; ++k) u[f[k]] = dvec3(mesh.positions[f[(k + 1) % 3]]) - dvec3(mesh.positions[f[k]]);
    for (size_t i = 0; i < nv; ++i) {
        dvec3 t = glm::cross(u[i], n[i]);
        if (glm::length(t) < 1e-20) t = glm::cross(std::abs(n[i].x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0), n[i]);
        u[i] = glm::normalize(t);
        v[i] = glm::cross(n[i], u[i]);
    }

    // Second fundamental form per face, accumulated at vertices in their own frames.
    std::vector<dvec3> form(nv, dvec3(0.0));
    for (size_t fi = 0; fi < nf; ++fi) {
        const glm::uvec3& f = mesh.faces[fi];
        dvec3 p[3] = {mesh.positions[f.x], mesh.positions[f.y], mesh.positions[f.z]};
        FaceFrame fr = face_frame(p);
        std::array<std::array<double, 3>, 3> a{};
        std::array<double, 3> rhs{};
        for (int k = 0; k < 3; ++k) {
            int from = (k + 1) % 3, to = (k + 2) % 3;
            dvec3 e = p[to] - p[from];
            dvec3 dn = n[f[to]] - n[f[from]];
            double eu = glm::dot(e, fr.t), ev = glm::dot(e, fr.b);
            double r1[3] = {eu, ev, 0.0}, r2[3] = {0.0, eu, ev};
            double t1 = glm::dot(dn, fr.t), t2 = glm::dot(dn, fr.b);
            for (int i = 0; i < 3; ++i) {
                for (int j = 0; j < 3; ++j) a[i][j] += r1[i] * r1[j] + r2[i] * r2[j];
                rhs[i] += r1[i] * t1 + r2[i] * t2;
            }
        }
        std::array<double, 3> x{};
        if (!solve<3>(a, rhs, x)) continue;
        dvec3 efg(x[0], x[1], x[2]);
        for (int k = 0; k < 3; ++k) {
            uint32_t vi = f[k];
            if (point_area[vi] <= 0.0) continue;
            dvec3 pu = rotate_between(u[vi], n[vi], fr.n);
            dvec3 pv = rotate_between(v[vi], n[vi], fr.n);
            double u1 = glm::dot(pu, fr.t), u2 = glm::dot(pu, fr.b);
            double v1 = glm::dot(pv, fr.t), v2 = glm::dot(pv, fr.b);
            double w = corners[fi][k] / point_area[vi];
            form[vi] += w * dvec3(form2(efg, u1, u2, u1, u2), form2(efg, u1, u2, v1, v2), form2(efg, v1, v2, v1, v2));
        }
    }

    // Principal curvatures and directions: eigen-decomposition of each vertex's form.
    out.k1.resize(nv);
    out.k2.resize(nv);
    out.dir1.resize(nv);
    out.dir2.resize(nv);
    std::vector<dvec3> d1(nv), d2(nv);
    for (size_t i = 0; i < nv; ++i) {
        double e = form[i].x, f = form[i].y, g = form[i].z;
        double theta = 0.5 * std::atan2(2.0 * f, e - g);  // direction of the larger eigenvalue
        double c = std::cos(theta), s = std::sin(theta);
        double k1 = e * c * c + 2.0 * f * c * s + g * s * s;
        double k2 = e + g - k1;
        d1[i] = c * u[i] + s * v[i];
        d2[i] = glm::cross(n[i], d1[i]);
        out.k1[i] = float(k1);
        out.k2[i] = float(k2);
        out.dir1[i] = glm::vec3(d1[i]);
        out.dir2[i] = glm::vec3(d2[i]);
    }

    // Curvature derivative per face, from differences of the vertices' forms along edges.
    std::vector<glm::dvec4> dcurv(nv, glm::dvec4(0.0));
    for (size_t fi = 0; fi < nf; ++fi) {
        const glm::uvec3& f = mesh.faces[fi];
        dvec3 p[3] = {mesh.positions[f.x], mesh.positions[f.y], mesh.positions[f.z]};
        FaceFrame fr = face_frame(p);
        dvec3 face_form[3];
        for (int k = 0; k < 3; ++k) {
            uint32_t vi = f[k];
            dvec3 pd1 = rotate_between(d1[vi], n[vi], fr.n);
            dvec3 pd2 = rotate_between(d2[vi], n[vi], fr.n);
            // The vertex form diag(k1, k2) in its frame, evaluated on the face's t and b.
            double t1 = glm::dot(fr.t, pd1), t2 = glm::dot(fr.t, pd2);
            double b1 = glm::dot(fr.b, pd1), b2 = glm::dot(fr.b, pd2);
            double k1 = out.k1[vi], k2 = out.k2[vi];
            face_form[k] = dvec3(k1 * t1 * t1 + k2 * t2 * t2, k1 * t1 * b1 + k2 * t2 * b2, k1 * b1 * b1 + k2 * b2 * b2);
        }
        std::array<std::array<double, 4>, 4> a{};
        std::array<double, 4> rhs{};
        for (int k = 0; k < 3; ++k) {
            int from = (k + 1) % 3, to = (k + 2) % 3;
            dvec3 e = p[to] - p[from];
            dvec3 df = face_form[to] - face_form[from];
            double eu = glm::dot(e, fr.t), ev = glm::dot(e, fr.b);
            double rows[3][4] = {{eu, ev, 0, 0}, {0, eu, ev, 0}, {0, 0, eu, ev}};
            double targets[3] = {df.x, df.y, df.z};
            for (int r = 0; r < 3; ++r)
                for (int i = 0; i < 4; ++i) {
                    for (int j = 0; j < 4; ++j) a[i][j] += rows[r][i] * rows[r][j];
                    rhs[i] += rows[r][i] * targets[r];
                }
        }
        std::array<double, 4> x{};
        if (!solve<4>(a, rhs, x)) continue;
        glm::dvec4 tensor(x[0], x[1], x[2], x[3]);
        for (int k = 0; k < 3; ++k) {
            uint32_t vi = f[k];
            if (point_area[vi] <= 0.0) continue;
            dvec3 pd1 = rotate_between(d1[vi], n[vi], fr.n);
            dvec3 pd2 = rotate_between(d2[vi], n[vi], fr.n);
            double a1[2] = {glm::dot(pd1, fr.t), glm::dot(pd1, fr.b)};
            double a2[2] = {glm::dot(pd2, fr.t), glm::dot(pd2, fr.b)};
            double w = corners[fi][k] / point_area[vi];
            dcurv[vi] += w * glm::dvec4(form3(tensor, a1, a1, a1), form3(tensor, a1, a1, a2), form3(tensor, a1, a2, a2),
                                        form3(tensor, a2, a2, a2));
        }
    }
    out.dcurv.resize(nv);
    out.point_areas.resize(nv);
    for (size_t i = 0; i < nv; ++i) {
        out.dcurv[i] = glm::vec4(dcurv[i]);
        out.point_areas[i] = float(point_area[i]);
    }
    return out;
}

}  // namespace s2d::geometry
