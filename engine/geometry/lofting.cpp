#include "engine/geometry/lofting.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "engine/geometry/primitives.h"

namespace s2d::geometry {
namespace {

bool is_point(const Ring& ring) {
    glm::vec3 c(0.0f);
    for (glm::vec3 p : ring) c += p;
    c /= float(ring.size());
    float r = 0.0f;
    for (glm::vec3 p : ring) r = std::max(r, glm::distance(p, c));
    float scale = std::max(1.0f, glm::length(c));
    return r <= 1e-6f * scale;
}

glm::vec3 centroid(const Ring& ring) {
    glm::vec3 c(0.0f);
    for (glm::vec3 p : ring) c += p;
    return c / float(ring.size());
}

}  // namespace

Mesh loft(const std::vector<Ring>& input, int cap_rings, bool loop) {
    if (input.size() < 2) throw std::invalid_argument("loft: needs two rings");
    const size_t n = input[0].size();
    if (n < 3) throw std::invalid_argument("loft: rings need three points");
    for (const Ring& r : input)
        if (r.size() != n) throw std::invalid_argument("loft: rings differ in size");
    cap_rings = std::max(cap_rings, 1);

    // The rings the surface runs through: caps become concentric rings shrinking to a centre.
    std::vector<Ring> rings;
    bool apex_first = false, apex_last = false;
    if (!loop) {
        apex_first = is_point(input.front());
        apex_last = is_point(input.back());
        if (!apex_first) {
            glm::vec3 c = centroid(input.front());
            rings.push_back(Ring(n, c));
            for (int k = 1; k < cap_rings; ++k) {
                Ring r;
                for (glm::vec3 p : input.front()) r.push_back(glm::mix(c, p, float(k) / float(cap_rings)));
                rings.push_back(r);
            }
        }
    }
    for (const Ring& r : input) rings.push_back(r);
    if (!loop && !apex_last) {
        glm::vec3 c = centroid(input.back());
        for (int k = cap_rings - 1; k >= 1; --k) {
            Ring r;
            for (glm::vec3 p : input.back()) r.push_back(glm::mix(c, p, float(k) / float(cap_rings)));
            rings.push_back(r);
        }
        rings.push_back(Ring(n, c));
    }
    // The first and last rings are now points unless the surface loops.
    Mesh m;
    const size_t count = rings.size();
    std::vector<uint32_t> first(count);
    for (size_t r = 0; r < count; ++r) {
        first[r] = uint32_t(m.positions.size());
        bool point = !loop && (r == 0 || r == count - 1);
        if (point)
            m.positions.push_back(centroid(rings[r]));
        else
            m.positions.insert(m.positions.end(), rings[r].begin(), rings[r].end());
    }
    auto at = [&](size_t r, size_t s) {
        r %= count;
        bool point = !loop && (r == 0 || r == count - 1);
        return point ? first[r] : first[r] + uint32_t(s % n);
    };
    const size_t strips = loop ? count : count - 1;
    for (size_t r = 0; r < strips; ++r) {
        bool top_point = !loop && r + 1 == count - 1, bottom_point = !loop && r == 0;
        for (size_t s = 0; s < n; ++s) {
            uint32_t a = at(r, s), b = at(r, s + 1), c = at(r + 1, s + 1), d = at(r + 1, s);
            if (!bottom_point) m.faces.push_back({a, b, c});  // a == b at a point below
            if (!top_point) m.faces.push_back({a, c, d});     // c == d at a point above
            if (top_point && bottom_point) throw std::invalid_argument("loft: a surface of two points");
        }
    }
    orient_outward(m);
    return m;
}

Mesh sweep(const std::vector<glm::vec3>& path, const Section& section, const SweepShape& shape, glm::vec3 up,
           int cap_rings) {
    if (path.size() < 2) throw std::invalid_argument("sweep: needs two path points");
    const size_t count = path.size();
    std::vector<glm::vec3> tangent(count);
    for (size_t i = 0; i < count; ++i) {
        glm::vec3 d = path[std::min(i + 1, count - 1)] - path[i > 0 ? i - 1 : 0];
        tangent[i] = glm::normalize(d);
    }
    // First normal: `up` with its component along the tangent taken out (another axis when
    // the path runs along `up`).
    glm::vec3 normal = up - glm::dot(up, tangent[0]) * tangent[0];
    if (glm::length(normal) < 1e-4f) {
        glm::vec3 other = std::abs(tangent[0].x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
        normal = other - glm::dot(other, tangent[0]) * tangent[0];
    }
    normal = glm::normalize(normal);
    float length = 0.0f;
    std::vector<float> at(count, 0.0f);
    for (size_t i = 1; i < count; ++i) at[i] = length += glm::distance(path[i - 1], path[i]);
    std::vector<Ring> rings;
    for (size_t i = 0; i < count; ++i) {
        if (i > 0) {
            // Double reflection: reflect the frame across the bisecting plane of the step, then
            // across the plane that maps the reflected tangent onto the new one.
            glm::vec3 v1 = path[i] - path[i - 1];
            float c1 = glm::dot(v1, v1);
            if (c1 > 0.0f) {
                glm::vec3 rn = normal - (2.0f / c1) * glm::dot(v1, normal) * v1;
                glm::vec3 rt = tangent[i - 1] - (2.0f / c1) * glm::dot(v1, tangent[i - 1]) * v1;
                glm::vec3 v2 = tangent[i] - rt;
                float c2 = glm::dot(v2, v2);
                normal = c2 > 0.0f ? rn - (2.0f / c2) * glm::dot(v2, rn) * v2 : rn;
            }
            normal = glm::normalize(normal - glm::dot(normal, tangent[i]) * tangent[i]);
        }
        glm::vec3 binormal = glm::cross(tangent[i], normal);
        float t = length > 0.0f ? at[i] / length : 0.0f;
        glm::vec2 scale = shape.scale ? shape.scale(t) : glm::vec2(1.0f);
        float twist = shape.twist ? shape.twist(t) : 0.0f;
        float ct = std::cos(twist), st = std::sin(twist);
        Ring ring;
        for (glm::vec2 q : section) {
            glm::vec2 s = scale * q;
            glm::vec2 r(ct * s.x - st * s.y, st * s.x + ct * s.y);
            ring.push_back(path[i] + r.x * normal + r.y * binormal);
        }
        rings.push_back(std::move(ring));
    }
    return loft(rings, cap_rings);
}

Mesh tube(const std::vector<glm::vec3>& path, float radius, int sides) {
    return sweep(path, circle_section(radius, sides));
}

Mesh make_revolution_loop(const std::vector<glm::vec2>& profile, int segments) {
    // One ring per angle; the loop runs round the profile, so loft across angles with the
    // profile as the ring: a ring per meridian, joined in a loop.
    if (profile.size() < 3) throw std::invalid_argument("make_revolution_loop: needs three profile points");
    std::vector<Ring> meridians;
    const float two_pi = 2.0f * std::numbers::pi_v<float>;
    for (int s = 0; s < segments; ++s) {
        float a = two_pi * float(s) / float(segments);
        Ring ring;
        for (glm::vec2 p : profile) ring.push_back({p.x * std::cos(a), p.y, p.x * std::sin(a)});
        meridians.push_back(std::move(ring));
    }
    return loft(meridians, 1, true);
}

namespace {

// Points of a half circle from `from` round to `from - 2 r n` (r = |thickness|/2), bulging along
// `bulge`: the rounded rim of a wall whose outward normal is `n`.
void add_rim(std::vector<glm::vec2>& out, glm::vec2 from, glm::vec2 n, glm::vec2 bulge, float thickness, int steps) {
    glm::vec2 centre = from - 0.5f * thickness * n;
    for (int k = 1; k < steps; ++k) {
        float a = std::numbers::pi_v<float> * float(k) / float(steps);
        out.push_back(centre + 0.5f * thickness * (std::cos(a) * n + std::sin(a) * bulge));
    }
}

}  // namespace

Mesh make_shell_of_revolution(const std::vector<glm::vec2>& outer, float thickness, int segments) {
    if (outer.size() < 2) throw std::invalid_argument("make_shell_of_revolution: needs two profile points");
    const size_t n = outer.size();
    // Outward normal of the profile traced upward: to the right of its direction (dy, -dr).
    std::vector<glm::vec2> normal(n);
    for (size_t i = 0; i < n; ++i) {
        glm::vec2 d = outer[std::min(i + 1, n - 1)] - outer[i > 0 ? i - 1 : 0];
        normal[i] = glm::normalize(glm::vec2(d.y, -d.x));
    }
    std::vector<glm::vec2> inner(n);
    for (size_t i = 0; i < n; ++i) {
        inner[i] = outer[i] - thickness * normal[i];
        inner[i].x = std::max(inner[i].x, 0.0f);
    }
    const bool closed_bottom = outer.front().x <= 0.0f;
    std::vector<glm::vec2> profile(outer.begin(), outer.end());
    glm::vec2 up_top = glm::normalize(outer[n - 1] - outer[n - 2]);
    add_rim(profile, outer.back(), normal.back(), up_top, thickness, 6);
    // The inside, top down; a closed bottom ends where the inside first reaches the axis.
    for (size_t i = n; i-- > 0;) {
        if (closed_bottom && (inner[i].x <= 0.0f || i == 0)) {
            profile.push_back({0.0f, inner[i].y});
            Mesh m = make_revolution(profile, segments);
            orient_outward(m);
            return m;
        }
        profile.push_back(inner[i]);
    }
    glm::vec2 down_bottom = glm::normalize(outer[0] - outer[1]);
    add_rim(profile, inner.front(), -normal.front(), down_bottom, thickness, 6);
    return make_revolution_loop(profile, segments);
}

Mesh make_slab(const Section& outline, float y0, float y1, float bevel, int bevel_steps, int cap_rings) {
    if (outline.size() < 3) throw std::invalid_argument("make_slab: needs three outline points");
    Section ccw = outline;
    if (signed_area(ccw) < 0.0f) std::reverse(ccw.begin(), ccw.end());
    bevel = std::clamp(bevel, 0.0f, 0.5f * (y1 - y0));
    if (bevel <= 0.0f) bevel_steps = 0;
    std::vector<std::pair<float, float>> levels;  // (height, inset)
    const float half_pi = 0.5f * std::numbers::pi_v<float>;
    // Round the quarter circle from the bottom face's edge (angle pi/2: inset by the bevel) to
    // the side (angle 0), up the side, and round to the top face's edge.
    for (int k = bevel_steps; k >= 0; --k) {
        float a = bevel_steps ? half_pi * float(k) / float(bevel_steps) : 0.0f;
        levels.push_back({y0 + bevel * (1.0f - std::sin(a)), bevel * (1.0f - std::cos(a))});
    }
    for (int k = 0; k <= bevel_steps; ++k) {
        float a = bevel_steps ? half_pi * float(k) / float(bevel_steps) : 0.0f;
        levels.push_back({y1 - bevel * (1.0f - std::sin(a)), bevel * (1.0f - std::cos(a))});
    }
    std::vector<Ring> rings;
    for (auto [y, inset] : levels) {
        Section s = inset > 0.0f ? offset_section(ccw, -inset) : ccw;
        Ring r;
        for (glm::vec2 p : s) r.push_back({p.x, y, p.y});
        rings.push_back(std::move(r));
    }
    return loft(rings, cap_rings);
}

Mesh make_rounded_box(glm::vec3 lo, glm::vec3 hi, float radius, int steps) {
    glm::vec3 half = 0.5f * (hi - lo), centre = 0.5f * (hi + lo);
    radius = std::clamp(radius, 0.0f, std::min({half.x, half.y, half.z}));
    Section outline = rounded_rect_section(half.x, half.z, radius, steps + 1);
    for (glm::vec2& p : outline) p += glm::vec2(centre.x, centre.z);
    return make_slab(outline, lo.y, hi.y, radius, steps, 2);
}

void displace(Mesh& mesh, const std::function<glm::vec3(glm::vec3)>& displace) {
    for (glm::vec3& p : mesh.positions) p += displace(p);
    orient_outward(mesh);
}

}  // namespace s2d::geometry
