#include "engine/geometry/primitives.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

namespace s2d::geometry {

Mesh make_icosphere(float radius, int subdivisions) {
    const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
    Mesh m;
    m.positions = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                   {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    m.faces = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
               {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
               {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int s = 0; s < subdivisions; ++s) {
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoint;
        auto mid = [&](uint32_t a, uint32_t b) {
            auto key = std::minmax(a, b);
            auto it = midpoint.find(key);
            if (it != midpoint.end()) return it->second;
            uint32_t index = uint32_t(m.positions.size());
            m.positions.push_back(0.5f * (m.positions[a] + m.positions[b]));
            midpoint.emplace(key, index);
            return index;
        };
        std::vector<glm::uvec3> faces;
        for (const glm::uvec3& f : m.faces) {
            uint32_t ab = mid(f.x, f.y), bc = mid(f.y, f.z), ca = mid(f.z, f.x);
            faces.push_back({f.x, ab, ca});
            faces.push_back({f.y, bc, ab});
            faces.push_back({f.z, ca, bc});
            faces.push_back({ab, bc, ca});
        }
        m.faces = std::move(faces);
    }
    for (glm::vec3& p : m.positions) p = radius * glm::normalize(p);
    return m;
}

Mesh make_torus(float major, float minor, int major_segments, int minor_segments) {
    Mesh m;
    const float two_pi = 2.0f * std::numbers::pi_v<float>;
    for (int i = 0; i < major_segments; ++i) {
        float theta = two_pi * float(i) / float(major_segments);
        for (int j = 0; j < minor_segments; ++j) {
            float phi = two_pi * float(j) / float(minor_segments);
            float r = major + minor * std::cos(phi);
            m.positions.push_back({r * std::cos(theta), minor * std::sin(phi), r * std::sin(theta)});
        }
    }
    auto at = [&](int i, int j) {
        return uint32_t(((i + major_segments) % major_segments) * minor_segments +
                        (j + minor_segments) % minor_segments);
    };
    for (int i = 0; i < major_segments; ++i)
        for (int j = 0; j < minor_segments; ++j) {
            uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            m.faces.push_back({a, d, c});
            m.faces.push_back({a, c, b});
        }
    return m;
}

Mesh make_revolution(const std::vector<glm::vec2>& profile, int segments) {
    // Rings of `segments` vertices; an end of radius zero is one apex vertex instead (a pointed
    // nose), and an end of positive radius is closed by a flat cap around a centre vertex.
    Mesh m;
    const float two_pi = 2.0f * std::numbers::pi_v<float>;
    const int rows = int(profile.size());
    std::vector<int> first(size_t(rows), -1);
    std::vector<bool> apex(size_t(rows), false);
    for (int r = 0; r < rows; ++r) {
        first[size_t(r)] = int(m.positions.size());
        bool is_end = r == 0 || r == rows - 1;
        if (is_end && profile[size_t(r)].x <= 0.0f) {
            apex[size_t(r)] = true;
            m.positions.push_back({0.0f, profile[size_t(r)].y, 0.0f});
            continue;
        }
        for (int s = 0; s < segments; ++s) {
            float a = two_pi * float(s) / float(segments);
            m.positions.push_back(
                {profile[size_t(r)].x * std::cos(a), profile[size_t(r)].y, profile[size_t(r)].x * std::sin(a)});
        }
    }
    auto at = [&](int r, int s) {
        return apex[size_t(r)] ? uint32_t(first[size_t(r)]) : uint32_t(first[size_t(r)] + s % segments);
    };
    for (int r = 0; r + 1 < rows; ++r)
        for (int s = 0; s < segments; ++s) {
            uint32_t a = at(r, s), b = at(r, s + 1), c = at(r + 1, s + 1), d = at(r + 1, s);
            if (!apex[size_t(r + 1)]) m.faces.push_back({a, d, c});
            if (!apex[size_t(r)]) m.faces.push_back({a, c, b});
        }
    if (!apex[0]) {
        uint32_t centre = uint32_t(m.positions.size());
        m.positions.push_back({0.0f, profile.front().y, 0.0f});
        for (int s = 0; s < segments; ++s) m.faces.push_back({centre, at(0, s), at(0, s + 1)});
    }
    if (!apex[size_t(rows - 1)]) {
        uint32_t centre = uint32_t(m.positions.size());
        m.positions.push_back({0.0f, profile.back().y, 0.0f});
        for (int s = 0; s < segments; ++s) m.faces.push_back({centre, at(rows - 1, s + 1), at(rows - 1, s)});
    }
    return m;
}

Mesh make_cylinder(float radius, float height, int segments, int rings, bool capped) {
    std::vector<glm::vec2> profile;
    for (int r = 0; r <= rings; ++r) profile.push_back({radius, -0.5f * height + height * float(r) / float(rings)});
    if (capped) return make_revolution(profile, segments);
    Mesh m;
    const float two_pi = 2.0f * std::numbers::pi_v<float>;
    for (size_t r = 0; r < profile.size(); ++r)
        for (int s = 0; s < segments; ++s) {
            float a = two_pi * float(s) / float(segments);
            m.positions.push_back({radius * std::cos(a), profile[r].y, radius * std::sin(a)});
        }
    auto at = [&](int r, int s) { return uint32_t(r * segments + (s % segments)); };
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            uint32_t a = at(r, s), b = at(r, s + 1), c = at(r + 1, s + 1), d = at(r + 1, s);
            m.faces.push_back({a, d, c});
            m.faces.push_back({a, c, b});
        }
    return m;
}

Mesh make_box(glm::vec3 lo, glm::vec3 hi, int n) {
    glm::vec3 c[8];
    for (int i = 0; i < 8; ++i) c[i] = glm::vec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
    return make_hexahedron(c, n);
}

Mesh make_hexahedron(const glm::vec3 corners[8], int n) {
    // Trilinear map of the unit cube: the box code below on (0,0,0)-(1,1,1), then mapped.
    glm::vec3 lo(0.0f), hi(1.0f);
    Mesh m;
    // Each face: origin corner, two spanning axes chosen so that (u x v) points outward.
    struct Side {
        glm::vec3 origin, u, v;
    };
    glm::vec3 d = hi - lo;
    Side sides[6] = {
        {{hi.x, lo.y, lo.z}, {0, d.y, 0}, {0, 0, d.z}},  // +x
        {{lo.x, lo.y, lo.z}, {0, 0, d.z}, {0, d.y, 0}},  // -x
        {{lo.x, hi.y, lo.z}, {0, 0, d.z}, {d.x, 0, 0}},  // +y
        {{lo.x, lo.y, lo.z}, {d.x, 0, 0}, {0, 0, d.z}},  // -y
        {{lo.x, lo.y, hi.z}, {d.x, 0, 0}, {0, d.y, 0}},  // +z
        {{lo.x, lo.y, lo.z}, {0, d.y, 0}, {d.x, 0, 0}},  // -z
    };
    // Shared vertices along box edges keep the mesh closed: weld by position.
    std::map<std::tuple<int, int, int>, uint32_t> welded;
    auto vertex = [&](glm::vec3 p) {
        auto key =
            std::make_tuple(int(std::lround(p.x * 1e5f)), int(std::lround(p.y * 1e5f)), int(std::lround(p.z * 1e5f)));
        auto it = welded.find(key);
        if (it != welded.end()) return it->second;
        uint32_t index = uint32_t(m.positions.size());
        m.positions.push_back(p);
        welded.emplace(key, index);
        return index;
    };
    for (const Side& s : sides)
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                auto p = [&](int a, int b) {
                    return vertex(s.origin + s.u * (float(a) / float(n)) + s.v * (float(b) / float(n)));
                };
                uint32_t a = p(i, j), b = p(i + 1, j), c = p(i + 1, j + 1), e = p(i, j + 1);
                m.faces.push_back({a, b, c});
                m.faces.push_back({a, c, e});
            }
    for (glm::vec3& q : m.positions) {
        glm::vec3 x00 = glm::mix(corners[0], corners[1], q.x), x10 = glm::mix(corners[2], corners[3], q.x);
        glm::vec3 x01 = glm::mix(corners[4], corners[5], q.x), x11 = glm::mix(corners[6], corners[7], q.x);
        q = glm::mix(glm::mix(x00, x10, q.y), glm::mix(x01, x11, q.y), q.z);
    }
    return m;
}

Mesh make_cylinder_between(glm::vec3 a, glm::vec3 b, float radius, int segments, int rings) {
    glm::vec3 axis = b - a;
    float length = glm::length(axis);
    Mesh m = make_cylinder(radius, length, segments, rings, true);
    glm::vec3 y = axis / length;
    glm::vec3 x = std::abs(y.x) < 0.9f ? glm::normalize(glm::cross(y, glm::vec3(1, 0, 0)))
                                       : glm::normalize(glm::cross(y, glm::vec3(0, 0, 1)));
    glm::vec3 z = glm::cross(x, y);
    glm::vec3 mid = 0.5f * (a + b);
    for (glm::vec3& p : m.positions) p = mid + p.x * x + p.y * y + p.z * z;
    // (x, y, z) is right-handed, so the winding stays outward.
    return m;
}

Mesh make_ellipsoid(glm::vec3 center, glm::vec3 radii, int subdivisions) {
    Mesh m = make_icosphere(1.0f, subdivisions);
    for (glm::vec3& p : m.positions) p = center + p * radii;
    return m;
}

void apply(Mesh& mesh, const glm::mat4& transform) {
    for (glm::vec3& p : mesh.positions) p = glm::vec3(transform * glm::vec4(p, 1.0f));
    if (glm::determinant(glm::mat3(transform)) < 0.0f)
        for (glm::uvec3& f : mesh.faces) std::swap(f.y, f.z);
}

}  // namespace s2d::geometry
