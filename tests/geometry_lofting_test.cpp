// The modelling kit (curves, sections, lofts, sweeps, lathed shells, slabs): every surface closed
// and wound outward, and its size where geometry says it must be (volumes against their
// formulas, sections at their radius along a bent path, splines through their points).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/geometry/curves.h"
#include "engine/geometry/lofting.h"
#include "engine/geometry/primitives.h"
#include "engine/geometry/sections.h"

namespace s2d::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

void expect_closed_and_outward(const Mesh& m, const char* what) {
    EXPECT_TRUE(is_closed(m)) << what << ": " << boundary_edges(m).size() << " boundary edges";
    EXPECT_GT(signed_volume(m), 0.0) << what << " is wound inward";
}

TEST(Curves, CatmullRomPassesThroughItsPointsEvenly) {
    std::vector<glm::vec3> points = {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, 1, 0}};
    std::vector<glm::vec3> s = catmull_rom(points, 61);
    ASSERT_EQ(s.size(), 61u);
    EXPECT_EQ(s.front(), points.front());
    EXPECT_EQ(s.back(), points.back());
    // Each inner control point lies on the curve (within the sample spacing).
    float step = polyline_length(s) / 60.0f;
    for (size_t i = 1; i + 1 < points.size(); ++i) {
        float nearest = 1e9f;
        for (glm::vec3 p : s) nearest = std::min(nearest, glm::distance(p, points[i]));
        EXPECT_LT(nearest, 0.51f * step) << i;
    }
    // Evenly spaced by length.
    for (size_t i = 1; i < s.size(); ++i) EXPECT_NEAR(glm::distance(s[i - 1], s[i]), step, 0.05f * step) << i;
}

TEST(Curves, BezierEndsAtItsEndsAndFollowsItsHandles) {
    std::vector<glm::vec3> b = bezier({0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}, 11);
    EXPECT_EQ(b.front(), glm::vec3(0, 0, 0));
    EXPECT_EQ(b.back(), glm::vec3(1, 0, 0));
    EXPECT_NEAR(b[5].x, 0.5f, 1e-6f);
    EXPECT_NEAR(b[5].y, 0.75f, 1e-6f);  // B(1/2) = (p0 + 3 p1 + 3 p2 + p3) / 8
    EXPECT_GT(b[1].y, b[1].x);          // leaves p0 towards p1
}

TEST(Sections, AreCounterClockwiseAndTheirSize) {
    EXPECT_NEAR(signed_area(circle_section(1.0f, 256)), kPi, 1e-3);
    EXPECT_NEAR(signed_area(ellipse_section(2.0f, 1.0f, 256)), 2.0 * kPi, 2e-3);
    // A rounded rectangle: the rectangle less (4 - pi) r^2 at the corners.
    EXPECT_NEAR(signed_area(rounded_rect_section(2.0f, 1.0f, 0.5f, 64)), 8.0 - (4.0 - kPi) * 0.25, 2e-3);
    EXPECT_NEAR(signed_area(rounded_rect_section(2.0f, 1.0f, 0.0f, 4)), 8.0, 1e-6);
    Section squircle = superellipse_section(1.0f, 1.0f, 6.0f, 256);
    EXPECT_GT(signed_area(squircle), 3.5f);
    EXPECT_LT(signed_area(squircle), 4.0f);
    // NACA 0012: area about 0.0822 chord^2 (0.685 x thickness x chord), thickest near 30%.
    Section foil = airfoil_section(2.0f, 0.12f, 80);
    EXPECT_EQ(foil.size(), 80u);
    EXPECT_NEAR(signed_area(foil), 0.685 * 0.12 * 4.0, 0.01);
    glm::vec2 thickest{0.0f};
    for (glm::vec2 p : foil)
        if (p.y > thickest.y) thickest = p;
    EXPECT_NEAR(thickest.y, 0.12f, 0.003f);  // half of 12% of a chord of 2
    EXPECT_NEAR(thickest.x, 0.6f, 0.1f);
}

TEST(Sections, OffsetMovesEveryPointByTheDistance) {
    Section grown = offset_section(circle_section(1.0f, 64), 0.25f);
    for (glm::vec2 p : grown)
        EXPECT_NEAR(glm::length(p), 1.0 + 0.25 / std::cos(kPi / 64.0), 1e-5) << p.x;  // the miter at each vertex
    Section shrunk = offset_section(rounded_rect_section(1.0f, 0.5f, 0.0f, 1), -0.1f);
    EXPECT_NEAR(signed_area(shrunk), 1.8 * 0.8, 1e-5);
}

TEST(Loft, CylinderOfRingsIsClosedOutwardAndOfItsVolume) {
    std::vector<Ring> rings;
    for (int k = 0; k <= 4; ++k) {
        Ring r;
        for (glm::vec2 p : circle_section(0.5f, 128)) r.push_back({p.x, 0.25f * float(k), p.y});
        rings.push_back(r);
    }
    for (int caps : {1, 3}) {
        Mesh m = loft(rings, caps);
        expect_closed_and_outward(m, "cylinder");
        EXPECT_NEAR(signed_volume(m), kPi * 0.25, 1e-3);
    }
    // Rings given top down wind the same way out.
    std::reverse(rings.begin(), rings.end());
    expect_closed_and_outward(loft(rings), "reversed cylinder");
    // A cone: the last ring a point.
    rings.back() = Ring(128, glm::vec3(0, 0, 0));
    Mesh cone = loft({rings.front(), rings.back()});
    expect_closed_and_outward(cone, "cone");
    EXPECT_NEAR(signed_volume(cone), kPi * 0.25 / 3.0, 1e-3);
}

TEST(Loft, BadRingsAreRefused) {
    Ring a(4, glm::vec3(0)), b(5, glm::vec3(1));
    EXPECT_THROW(loft({a}), std::invalid_argument);
    EXPECT_THROW(loft({a, b}), std::invalid_argument);
}

TEST(Sweep, SectionStaysPerpendicularAndAtItsRadiusAlongABend) {
    // A quarter circle of radius 1 in the xy plane, swept with a circle of 0.1.
    std::vector<glm::vec3> path;
    for (int i = 0; i <= 40; ++i) {
        double a = 0.5 * kPi * i / 40.0;
        path.push_back({float(std::cos(a)), float(std::sin(a)), 0.0f});
    }
    Mesh m = tube(path, 0.1f, 24);
    expect_closed_and_outward(m, "bent tube");
    // Volume of a bent tube is its length times the section's area (Pappus).
    EXPECT_NEAR(signed_volume(m), 0.5 * kPi * (kPi * 0.01) * std::cos(kPi / 24.0) * 0.99, 4e-4);
    // Every vertex of the wall lies 0.1 from the centre circle of radius 1.
    for (glm::vec3 p : m.positions) {
        if (p.z == 0.0f && std::abs(glm::length(glm::vec2(p)) - 1.0f) < 1e-5f) continue;  // cap centres
        float to_circle = std::hypot(glm::length(glm::vec2(p.x, p.y)) - 1.0f, p.z);
        EXPECT_LT(to_circle, 0.1001f);
    }
    // A taper to a point, and a twist: still closed.
    Mesh spike =
        sweep(path, rounded_rect_section(0.1f, 0.05f, 0.02f, 4),
              {.scale = [](float t) { return glm::vec2(1.0f - t); }, .twist = [](float t) { return 2.0f * t; }});
    expect_closed_and_outward(spike, "tapered twisted sweep");
}

TEST(Revolution, ShellsAreClosedOutwardAndHollow) {
    // A bowl: a hemisphere of radius 1 as the outside, 0.05 thick.
    std::vector<glm::vec2> outer;
    for (int i = 0; i <= 32; ++i) {
        double a = 0.5 * kPi * i / 32.0;
        outer.push_back({float(std::sin(a)), float(1.0 - std::cos(a))});
    }
    Mesh bowl = make_shell_of_revolution(outer, 0.05f, 96);
    expect_closed_and_outward(bowl, "bowl");
    // Volume of a hemispherical shell: 2/3 pi (1 - 0.95^3), within the rim's share.
    EXPECT_NEAR(signed_volume(bowl), 2.0 / 3.0 * kPi * (1.0 - std::pow(0.95, 3)), 0.02);
    // A drum shade open at both ends: a tube wall, with a hole through it.
    Mesh drum = make_shell_of_revolution({{0.3f, 0.0f}, {0.3f, 0.25f}}, 0.01f, 64);
    expect_closed_and_outward(drum, "drum");
    EXPECT_NEAR(signed_volume(drum), kPi * (0.09 - 0.29 * 0.29) * 0.25, 5e-4);
    Bounds b = bounds(drum);
    EXPECT_NEAR(b.max.x, 0.3f, 1e-3f);
}

TEST(Slab, BevelledSlabHasItsOutlineThicknessAndVolume) {
    Section outline = rounded_rect_section(0.6f, 0.4f, 0.05f, 6);
    Mesh top = make_slab(outline, 0.72f, 0.75f, 0.01f, 4);
    expect_closed_and_outward(top, "top");
    Bounds b = bounds(top);
    EXPECT_NEAR(b.min.y, 0.72f, 1e-6f);
    EXPECT_NEAR(b.max.y, 0.75f, 1e-6f);
    EXPECT_NEAR(b.max.x, 0.6f, 1e-5f);
    EXPECT_NEAR(b.max.z, 0.4f, 1e-5f);
    // Its volume: the outline's area times the thickness, less what the bevel rounds off.
    double full = signed_area(outline) * 0.03;
    EXPECT_LT(signed_volume(top), full);
    EXPECT_GT(signed_volume(top), full * 0.97);
    // A sharp-edged slab is the prism; clockwise outlines are taken as well.
    Section cw = outline;
    std::reverse(cw.begin(), cw.end());
    Mesh prism = make_slab(cw, 0.0f, 0.1f, 0.0f, 0);
    expect_closed_and_outward(prism, "prism");
    EXPECT_NEAR(signed_volume(prism), signed_area(outline) * 0.1, 1e-5);
}

TEST(Slab, RoundedBoxFitsItsBox) {
    Mesh m = make_rounded_box({-1, 0, -0.5f}, {1, 0.4f, 0.5f}, 0.1f);
    expect_closed_and_outward(m, "rounded box");
    Bounds b = bounds(m);
    EXPECT_NEAR(b.min.x, -1.0f, 1e-5f);
    EXPECT_NEAR(b.max.y, 0.4f, 1e-5f);
    EXPECT_LT(signed_volume(m), 0.8);
    EXPECT_GT(signed_volume(m), 0.8 * 0.95);
    // Bending it keeps it closed and outward.
    displace(m, [](glm::vec3 p) { return glm::vec3(0, 0, 0.2f * p.x * p.x); });
    expect_closed_and_outward(m, "bent rounded box");
}

}  // namespace
}  // namespace s2d::geometry
