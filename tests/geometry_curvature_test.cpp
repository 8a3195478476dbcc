// Curvature estimation (Rusinkiewicz 2004) against surfaces whose curvature is known; the surface
// samples and shape distributions built on the same meshes.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/geometry/curvature.h"
#include "engine/geometry/primitives.h"

namespace s2d {
namespace {

TEST(Curvature, SphereHasBothCurvaturesOneOverRadius) {
    const float r = 2.0f;
    geometry::Mesh sphere = geometry::make_icosphere(r, 4);  // 2562 vertices
    geometry::Curvature c = geometry::estimate_curvature(sphere);
    double worst = 0.0, worst_normal = 0.0, worst_dcurv = 0.0;
    for (size_t i = 0; i < sphere.positions.size(); ++i) {
        worst = std::max({worst, std::abs(c.k1[i] - 1.0 / r), std::abs(c.k2[i] - 1.0 / r)});
        worst_normal = std::max(worst_normal, double(glm::length(c.normals[i] - sphere.positions[i] / r)));
        worst_dcurv = std::max(worst_dcurv, double(glm::length(c.dcurv[i])));
        EXPECT_NEAR(glm::dot(c.dir1[i], c.normals[i]), 0.0f, 1e-4f);
        EXPECT_NEAR(glm::length(c.dir1[i]), 1.0f, 1e-4f);
    }
    // Tolerance: 1% of 1/r for curvature; the derivative of a constant curvature is ~0.
    EXPECT_LT(worst, 0.01 / r) << "max |k - 1/r|";
    EXPECT_LT(worst_normal, 1e-4);
    EXPECT_LT(worst_dcurv, 0.02 / (r * r)) << "max |C|";
}

TEST(Curvature, CylinderHasOneOverRadiusAroundAndZeroAlong) {
    const float r = 1.0f;
    geometry::Mesh cylinder = geometry::make_cylinder(r, 4.0f, 64, 32, false);
    geometry::Curvature c = geometry::estimate_curvature(cylinder);
    int checked = 0;
    for (size_t i = 0; i < cylinder.positions.size(); ++i) {
        if (std::abs(cylinder.positions[i].y) > 1.5f) continue;  // the open rims bias their neighbours
        ++checked;
        // Tolerance: 2% of 1/r.
        EXPECT_NEAR(c.k1[i], 1.0f / r, 0.02f / r) << "vertex " << i;
        EXPECT_NEAR(c.k2[i], 0.0f, 0.02f / r) << "vertex " << i;
        // The zero-curvature direction runs along the axis.
        EXPECT_GT(std::abs(c.dir2[i].y), 0.99f) << "vertex " << i;
    }
    EXPECT_GT(checked, 1000);
}

TEST(Curvature, TorusMatchesAnalyticCurvatures) {
    const float major = 2.0f, minor = 0.5f;
    geometry::Mesh torus = geometry::make_torus(major, minor, 128, 48);  // 6144 vertices
    geometry::Curvature c = geometry::estimate_curvature(torus);
    double worst1 = 0.0, worst2 = 0.0;
    for (size_t i = 0; i < torus.positions.size(); ++i) {
        glm::vec3 p = torus.positions[i];
        float rho = std::sqrt(p.x * p.x + p.z * p.z);  // distance from the axis
        float cos_phi = (rho - major) / minor;         // position around the tube
        float k_tube = 1.0f / minor;
        float k_ring = cos_phi / (major + minor * cos_phi);  // negative on the inner side
        worst1 = std::max(worst1, double(std::abs(c.k1[i] - k_tube)));
        worst2 = std::max(worst2, double(std::abs(c.k2[i] - k_ring)));
    }
    // Tolerance: 3% of the largest curvature 1/minor.
    EXPECT_LT(worst1, 0.03 / minor) << "k1 along the tube";
    EXPECT_LT(worst2, 0.03 / minor) << "k2 around the axis";
}

TEST(Curvature, TorusCurvatureDerivativeMatchesAnalyticValue) {
    // Around the tube (angle phi, arc length s = minor * phi) the ring curvature
    // k2 = cos(phi) / (major + minor cos(phi)) changes at
    // dk2/ds = -major sin(phi) / (minor (major + minor cos(phi))^2), which is the tensor's
    // c = C(dir1, dir2, dir2) up to the orientation of dir1 along the tube.
    const float major = 2.0f, minor = 0.5f;
    geometry::Mesh torus = geometry::make_torus(major, minor, 128, 48);
    geometry::Curvature c = geometry::estimate_curvature(torus);
    double worst = 0.0;
    for (size_t i = 0; i < torus.positions.size(); ++i) {
        glm::vec3 p = torus.positions[i];
        float rho = std::sqrt(p.x * p.x + p.z * p.z);
        float cos_phi = (rho - major) / minor, sin_phi = p.y / minor;
        glm::vec3 radial(p.x / rho, 0.0f, p.z / rho);
        glm::vec3 along_tube = -sin_phi * radial + cos_phi * glm::vec3(0.0f, 1.0f, 0.0f);
        float d = major + minor * cos_phi;
        float expected = -major * sin_phi / (minor * d * d) * glm::dot(c.dir1[i], along_tube);
        worst = std::max(worst, double(std::abs(c.dcurv[i].z - expected)));
        // k1 = 1/minor is constant, so C(dir1, dir1, dir1) vanishes.
        EXPECT_NEAR(c.dcurv[i].x, 0.0f, 0.03f);
    }
    // Tolerance: 2% of the largest |dk2/ds| (1.13 here); measured 0.7%.
    EXPECT_LT(worst, 0.02 * 1.13);
}

TEST(Curvature, PointAreasSumToSurfaceArea) {
    geometry::Mesh torus = geometry::make_torus(2.0f, 0.7f, 40, 20);
    geometry::Curvature c = geometry::estimate_curvature(torus);
    double sum = 0.0;
    for (float a : c.point_areas) sum += a;
    EXPECT_NEAR(sum, geometry::surface_area(torus), 1e-3 * geometry::surface_area(torus));
}

}  // namespace
}  // namespace s2d

#include "engine/geometry/sampling.h"
#include "engine/geometry/shape_distribution.h"

namespace s2d {
namespace {

// The surface samples (and so every OBB, contact, symmetry plane and D2 of a database) depend
// on this draw matching the standard library's, bit for bit.
TEST(Sampling, UnitUniformIsTheStandardLibrarysDraw) {
    std::mt19937_64 ours(12345), theirs(12345);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    size_t differing = 0;
    for (int i = 0; i < 1000000; ++i) {
        const double a = geometry::unit_uniform(ours), b = u(theirs);
        differing += a != b;
        ASSERT_GE(a, 0.0);
        ASSERT_LT(a, 1.0);
    }
    EXPECT_EQ(differing, 0u);
}

TEST(ShapeDistribution, IgnoresScaleAndTellsShapesApart) {
    geometry::Mesh sphere = geometry::make_icosphere(1.0f, 3), big = geometry::make_icosphere(5.0f, 3);
    geometry::Mesh rod = geometry::make_cylinder(0.1f, 4.0f, 16, 8, true);
    std::vector<float> a = geometry::d2_distribution(sphere), b = geometry::d2_distribution(big),
                       c = geometry::d2_distribution(rod);
    float total = 0.0f;
    for (float v : a) total += v;
    EXPECT_NEAR(total, 1.0f, 1e-4f);
    EXPECT_LT(geometry::d2_distance(a, b), 0.1f);  // same shape, other size
    EXPECT_GT(geometry::d2_distance(a, c), 0.4f);  // another shape
    // The D2 of a sphere is linear in the distance (p(d) ~ d / 2r^2): rising, then cut at 2r.
    EXPECT_LT(a[2], a[10]);
}

}  // namespace
}  // namespace s2d
