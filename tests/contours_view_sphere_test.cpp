// The 169-direction view sphere: distinct, spread evenly, nearest-view lookup, image frames.
#include <random>

#include <gtest/gtest.h>

#include "engine/contours/view_sphere.h"

namespace s2d {
namespace {

using contours::ViewSphere;

TEST(ViewSphere, HasDistinctUnitDirectionsWithOrthonormalFrames) {
    ViewSphere sphere(169);
    ASSERT_EQ(sphere.size(), 169);
    for (int i = 0; i < sphere.size(); ++i) {
        const auto& f = sphere[i];
        EXPECT_NEAR(glm::length(f.toward_camera), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::length(f.up), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(f.up, f.toward_camera), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(f.right, f.toward_camera), 0.0f, 1e-5f);
        // right x up = toward camera: a right-handed image frame.
        EXPECT_GT(glm::dot(glm::cross(f.right, f.up), f.toward_camera), 0.999f);
        // Image up never points below the horizon away from the poles.
        if (std::abs(f.toward_camera.y) < 0.99f) {
            EXPECT_GT(f.up.y, 0.0f);
        }
        for (int j = 0; j < i; ++j)
            EXPECT_LT(glm::dot(f.toward_camera, sphere[j].toward_camera), 0.995f) << i << " vs " << j;
    }
}

TEST(ViewSphere, MaxAngularGapIsSmall) {
    ViewSphere sphere(169);
    float gap = sphere.max_angular_gap_deg(50000);
    // Measured: 11.95 degrees. An ideal covering of the sphere by 169 caps has radius ~9.5;
    // the Fibonacci lattice is within 2.5 degrees of that. Any camera direction is thus within
    // 12 degrees of a precomputed view.
    std::printf("max angular gap of 169 views: %.2f degrees\n", gap);
    EXPECT_LT(gap, 12.5f);
    EXPECT_GT(gap, 8.0f);
}

TEST(ViewSphere, NearestViewMatchesBruteForceAndFindsItself) {
    ViewSphere sphere(169);
    for (int i = 0; i < sphere.size(); ++i) EXPECT_EQ(sphere.nearest(sphere[i].toward_camera * 3.0f), i);
    std::mt19937 rng(7);
    std::normal_distribution<float> n;
    for (int k = 0; k < 2000; ++k) {
        glm::vec3 d(n(rng), n(rng), n(rng));
        int best = sphere.nearest(d);
        float best_angle = std::acos(std::clamp(glm::dot(glm::normalize(d), sphere[best].toward_camera), -1.0f, 1.0f));
        for (int i = 0; i < sphere.size(); ++i)
            EXPECT_GE(std::acos(std::clamp(glm::dot(glm::normalize(d), sphere[i].toward_camera), -1.0f, 1.0f)) + 1e-6f,
                      best_angle);
    }
}

TEST(ViewSphere, PoleFramesKeepTheFrontAtTheBottom) {
    auto top = contours::view_frame({0.0f, 1.0f, 0.0f});
    EXPECT_NEAR(top.up.z, -1.0f, 1e-6f);
    auto bottom = contours::view_frame({0.0f, -1.0f, 0.0f});
    EXPECT_NEAR(bottom.up.z, 1.0f, 1e-6f);
    auto front = contours::view_frame(contours::direction_from_angles(0.0f, 0.0f));
    EXPECT_NEAR(front.toward_camera.z, 1.0f, 1e-6f);
    EXPECT_NEAR(front.right.x, 1.0f, 1e-6f);
    EXPECT_THROW(contours::view_frame(glm::vec3(0.0f)), std::invalid_argument);
}

}  // namespace
}  // namespace s2d
