#pragma once
// Closed cross-sections for lofts and sweeps: counter-clockwise rings of 2D points (no point
// repeated at the end), centred on the origin. In a sweep, x runs along the path's normal and
// y along its binormal; in a wing, x is the chord (leading edge at x = 0, trailing edge at
// x = chord) and y the thickness.
#include <vector>

#include <glm/glm.hpp>

namespace s2d::geometry {

using Section = std::vector<glm::vec2>;

// A circle of `radius` with `points` (>= 3) points.
Section circle_section(float radius, int points);

// An ellipse of semi-axes (rx, ry).
Section ellipse_section(float rx, float ry, int points);

// A rectangle of half extents (hx, hy) whose corners are quarter circles of `corner` radius
// (clamped to the smaller half extent; 0 gives sharp corners), `corner_points` points each.
Section rounded_rect_section(float hx, float hy, float corner, int corner_points);

// A superellipse |x/hx|^e + |y/hy|^e = 1: e = 2 an ellipse, larger e squarer (a cushion's
// outline), with `points` points.
Section superellipse_section(float hx, float hy, float exponent, int points);

// A symmetric NACA four-digit airfoil (00xx) of `chord` and thickness ratio `thickness` (0.12
// for NACA 0012), its trailing edge closed, `points` points (even, >= 8) clustered at the
// leading edge.
Section airfoil_section(float chord, float thickness, int points);

// The signed area of a ring (positive when counter-clockwise).
float signed_area(const Section& ring);

// The ring offset by `distance` along its outward normals (negative: inward). Meant for convex
// or gently concave rings and distances small against their features.
Section offset_section(const Section& ring, float distance);

}  // namespace s2d::geometry
