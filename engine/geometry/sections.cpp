#include "engine/geometry/sections.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace s2d::geometry {
namespace {
constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
}

Section circle_section(float radius, int points) { return ellipse_section(radius, radius, points); }

Section ellipse_section(float rx, float ry, int points) {
    if (points < 3) throw std::invalid_argument("ellipse_section: needs three points");
    Section s;
    for (int i = 0; i < points; ++i) {
        float a = kTwoPi * float(i) / float(points);
        s.push_back({rx * std::cos(a), ry * std::sin(a)});
    }
    return s;
}

Section rounded_rect_section(float hx, float hy, float corner, int corner_points) {
    corner = std::clamp(corner, 0.0f, std::min(hx, hy));
    corner_points = std::max(corner_points, 1);
    const glm::vec2 centres[4] = {{hx - corner, hy - corner},
                                  {-hx + corner, hy - corner},
                                  {-hx + corner, -hy + corner},
                                  {hx - corner, -hy + corner}};
    Section s;
    for (int c = 0; c < 4; ++c) {
        // Each corner's arc sweeps a quarter turn, starting where the previous side ends.
        for (int i = 0; i < corner_points; ++i) {
            float a = kTwoPi * 0.25f * (float(c) + (corner_points == 1 ? 0.5f : float(i) / float(corner_points - 1)));
            s.push_back(centres[c] + corner * glm::vec2(std::cos(a), std::sin(a)));
        }
    }
    if (corner <= 0.0f) {  // sharp corners: one point each
        s = {{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}};
    }
    return s;
}

Section superellipse_section(float hx, float hy, float exponent, int points) {
    if (points < 3) throw std::invalid_argument("superellipse_section: needs three points");
    Section s;
    for (int i = 0; i < points; ++i) {
        float a = kTwoPi * float(i) / float(points);
        float c = std::cos(a), d = std::sin(a);
        float x = std::copysign(std::pow(std::abs(c), 2.0f / exponent), c);
        float y = std::copysign(std::pow(std::abs(d), 2.0f / exponent), d);
        s.push_back({hx * x, hy * y});
    }
    return s;
}

Section airfoil_section(float chord, float thickness, int points) {
    if (points < 8 || points % 2)
        throw std::invalid_argument("airfoil_section: needs an even count of at least eight points");
    // NACA 00xx half thickness, with the closed-trailing-edge coefficient (-0.1036).
    auto half = [&](float x) {
        return 5.0f * thickness *
               (0.2969f * std::sqrt(x) - 0.1260f * x - 0.3516f * x * x + 0.2843f * x * x * x - 0.1036f * x * x * x * x);
    };
    const int n = points / 2;
    Section s;
    // The upper surface from the trailing edge to the nose, then the lower one back: with x
    // along the chord and y up this runs counter-clockwise. Cosine spacing clusters points
    // where the curvature is, at the nose; the closed trailing edge appears once.
    for (int i = 0; i < n; ++i) {
        float x = 0.5f * (1.0f + std::cos(std::numbers::pi_v<float> * float(i) / float(n)));
        s.push_back({chord * x, chord * half(x)});
    }
    for (int i = 0; i < n; ++i) {
        float x = 0.5f * (1.0f - std::cos(std::numbers::pi_v<float> * float(i) / float(n)));
        s.push_back({chord * x, -chord * half(x)});
    }
    return s;
}

float signed_area(const Section& ring) {
    float a = 0.0f;
    for (size_t i = 0; i < ring.size(); ++i) {
        glm::vec2 p = ring[i], q = ring[(i + 1) % ring.size()];
        a += p.x * q.y - q.x * p.y;
    }
    return 0.5f * a;
}

Section offset_section(const Section& ring, float distance) {
    Section out;
    const size_t n = ring.size();
    for (size_t i = 0; i < n; ++i) {
        glm::vec2 prev = ring[(i + n - 1) % n], here = ring[i], next = ring[(i + 1) % n];
        glm::vec2 e0 = here - prev, e1 = next - here;
        // Outward normals of a counter-clockwise ring point to the right of each edge.
        glm::vec2 n0 = glm::length(e0) > 0.0f ? glm::normalize(glm::vec2(e0.y, -e0.x)) : glm::vec2(0.0f);
        glm::vec2 n1 = glm::length(e1) > 0.0f ? glm::normalize(glm::vec2(e1.y, -e1.x)) : glm::vec2(0.0f);
        glm::vec2 bisector = n0 + n1;
        float len = glm::length(bisector);
        if (len < 1e-6f) {
            out.push_back(here + distance * n1);
            continue;
        }
        bisector /= len;
        // Keep the offset lines parallel to the edges: the miter grows as 1/cos(half angle),
        // bounded so a sharp spike does not shoot out.
        float cos_half = std::max(glm::dot(bisector, n1), 0.35f);
        out.push_back(here + bisector * (distance / cos_half));
    }
    return out;
}

}  // namespace s2d::geometry
