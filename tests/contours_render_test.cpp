// Silhouettes and suggestive contours: what they must show on analytic surfaces, and the GPU
// renderer against its CPU reference on real meshes.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/gpu/backend.h"
#include "engine/contours/contour_cpu.h"
#include "engine/contours/contour_renderer.h"
#include "engine/geometry/primitives.h"
#include "tests/support/gpu_test.h"
#include "tests/support/image_compare.h"
#include "tests/support/test_meshes.h"

namespace s2d {
namespace {

using contours::ContourMesh;
using contours::ContourParams;
using contours::ViewFrame;
using contours::ViewSphere;

std::vector<ViewFrame> every_nth_view(int n) {
    ViewSphere sphere(169);
    std::vector<ViewFrame> views;
    for (int i = 0; i < sphere.size(); i += n) views.push_back(sphere[i]);
    return views;
}

geometry::Mesh wavy_vase() {
    std::vector<glm::vec2> profile;
    for (int i = 0; i <= 64; ++i) {
        float t = float(i) / 64.0f;
        profile.push_back({0.35f + 0.25f * std::sin(3.0f * t + 0.4f) + 0.06f * std::sin(14.0f * t), -1.0f + 2.0f * t});
    }
    return geometry::make_revolution(profile, 64);
}

TEST(ContourLines, SphereHasOnlyItsSilhouette) {
    ContourMesh sphere = contours::prepare_contour_mesh(geometry::make_icosphere(1.0f, 4));
    ContourParams params;
    ViewSphere views(169);
    for (int i = 0; i < views.size(); ++i) {
        std::vector<contours::Segment> segments = contours::extract_segments(sphere, views[i], params);
        int silhouettes = 0;
        for (const auto& s : segments) {
            ASSERT_NE(s.kind, S2D_SEGMENT_SUGGESTIVE) << "view " << i;
            ++silhouettes;
            // Silhouette points of a unit sphere lie on the great circle perpendicular to the view.
            EXPECT_NEAR(glm::dot(s.a, views[i].toward_camera), 0.0f, 0.01f);
        }
        EXPECT_GT(silhouettes, 50) << "view " << i;
    }
}

TEST(ContourLines, TorusFromAboveShowsSuggestiveContoursOnItsInnerSide) {
    const float major = 1.0f;
    ContourMesh torus = contours::prepare_contour_mesh(geometry::make_torus(major, 0.4f, 96, 48));
    ViewFrame view = contours::view_frame(contours::direction_from_angles(0.0f, 30.0f));
    int suggestive = 0, inner = 0;
    for (const auto& s : contours::extract_segments(torus, view, ContourParams{})) {
        if (s.kind != S2D_SEGMENT_SUGGESTIVE) continue;
        ++suggestive;
        glm::vec3 mid = 0.5f * (s.a + s.b);
        inner += std::sqrt(mid.x * mid.x + mid.z * mid.z) < major;
    }
    // 17 segments under rtsc's feature size (0.035 here: a threshold 3.4x the one of the median
    // edge, 0.065, that drawing rules 2 used, which kept 34).
    EXPECT_GT(suggestive, 12);
    EXPECT_GE(inner, suggestive * 95 / 100) << "suggestive contours belong to the saddle-shaped inner half";
}

// rtsc's feature size follows the surface, not its tessellation: a sphere of radius 2 has
// |k| = 1/2 everywhere, so 0.01 / (1/2) = 0.02 at any subdivision, while the median edge
// shrinks 4x from 3 to 5 subdivisions. A box is flat almost everywhere and gets the cap.
TEST(ContourLines, RtscFeatureSizeMeasuresTheShapeNotTheMesh) {
    ContourMesh coarse = contours::prepare_contour_mesh(geometry::make_icosphere(2.0f, 3));
    ContourMesh fine = contours::prepare_contour_mesh(geometry::make_icosphere(2.0f, 5));
    EXPECT_NEAR(coarse.feature_size, 0.02f, 0.002f);
    EXPECT_NEAR(fine.feature_size, 0.02f, 0.001f);
    EXPECT_GT(coarse.edge_length, 3.5f * fine.edge_length);
    ContourMesh box = contours::prepare_contour_mesh(geometry::make_box({-1, -0.5f, -0.25f}, {1, 0.5f, 0.25f}, 6));
    EXPECT_FLOAT_EQ(box.feature_size, 0.05f * box.radius);
}

// Fading binarised at half opacity keeps exactly the lines above threshold + fade: the torus
// seen from above loses its weakest suggestive contours and keeps the rest unchanged.
TEST(ContourLines, FadingDropsTheWeakestSuggestiveContours) {
    ContourMesh torus = contours::prepare_contour_mesh(geometry::make_torus(1.0f, 0.4f, 96, 48));
    ViewFrame view = contours::view_frame(contours::direction_from_angles(0.0f, 30.0f));
    auto suggestive = [&](float threshold, float fade) {
        ContourParams p;
        p.sc_threshold = threshold;
        p.sc_fade = fade;
        std::vector<contours::Segment> kept;
        for (const auto& s : contours::extract_segments(torus, view, p))
            if (s.kind == S2D_SEGMENT_SUGGESTIVE) kept.push_back(s);
        return kept;
    };
    std::vector<contours::Segment> all = suggestive(0.01f, 0.0f), faded = suggestive(0.01f, 0.03f),
                                   raised = suggestive(0.04f, 0.0f);
    EXPECT_GT(all.size(), faded.size());
    EXPECT_GT(faded.size(), 0u);
    ASSERT_EQ(faded.size(), raised.size());
    for (size_t i = 0; i < faded.size(); ++i) {
        EXPECT_EQ(faded[i].a, raised[i].a);
        EXPECT_EQ(faded[i].b, raised[i].b);
    }
}

class ContourGpu : public testing::GpuTest {};

TEST_F(ContourGpu, SphereImageIsACircle) {
    ContourParams params;
    params.image_size = 128;
    ContourMesh sphere = contours::prepare_contour_mesh(geometry::make_icosphere(1.0f, 4));
    contours::ContourRenderer renderer(context(), params);
    std::vector<ViewFrame> views = every_nth_view(8);
    contours::LineImages images = renderer.render(sphere, views);
    ASSERT_EQ(images.views, int(views.size()));
    const float expected = 0.5f * 128.0f / (sphere.radius * (1.0f + params.margin));
    for (int v = 0; v < images.views; ++v) {
        auto px = images.view(v);
        size_t lines = 0;
        for (int y = 0; y < 128; ++y)
            for (int x = 0; x < 128; ++x) {
                if (!px[size_t(y) * 128 + x]) continue;
                ++lines;
                float r = std::hypot(float(x) + 0.5f - 64.0f, float(y) + 0.5f - 64.0f);
                EXPECT_NEAR(r, expected, 2.5f) << "view " << v << " pixel " << x << "," << y;
            }
        EXPECT_GT(lines, size_t(2.0f * 3.14f * expected)) << "the circle is closed";
    }
}

// The GPU renderer agrees with the CPU reference: for every view, at least 95% of each image's
// line pixels lie within one pixel of a line pixel of the other.
void expect_gpu_matches_cpu(gpu::Context& context, const geometry::Mesh& mesh, const std::vector<ViewFrame>& views,
                            const char* name, contours::ViewBatching batching = contours::ViewBatching::Layers) {
    ContourParams params;
    ContourMesh prepared = contours::prepare_contour_mesh(mesh);
    contours::ContourRenderer renderer(context, params, batching);
    contours::LineImages gpu_images = renderer.render(prepared, views);
    contours::LineImages cpu_images = contours::render_contours_cpu(prepared, views, params);
    ASSERT_EQ(gpu_images.pixels.size(), cpu_images.pixels.size());
    double worst = 1.0;
    size_t gpu_total = 0, cpu_total = 0, cpu_segments = 0;
    for (int v = 0; v < gpu_images.views; ++v) {
        testing::LineAgreement a = testing::line_agreement(gpu_images.view(v), cpu_images.view(v), params.image_size);
        worst = std::min(worst, a.worst());
        gpu_total += a.a_pixels;
        cpu_total += a.b_pixels;
        cpu_segments += contours::extract_segments(prepared, views[size_t(v)], params).size();
        EXPECT_GE(a.worst(), 0.95) << name << " view " << v << ": gpu " << a.a_pixels << " px, cpu " << a.b_pixels
                                   << " px";
    }
    std::printf("%s: %d views, worst agreement %.4f, line pixels gpu %zu cpu %zu, segments gpu %u cpu %zu\n", name,
                gpu_images.views, worst, gpu_total, cpu_total, renderer.last_timings().segments, cpu_segments);
    EXPECT_GT(gpu_total, size_t(gpu_images.views) * 100) << "drawings must not be empty";
    // Zero crossings are found by the same arithmetic; float rounding may flip a rare one.
    EXPECT_NEAR(double(renderer.last_timings().segments), double(cpu_segments), 0.002 * double(cpu_segments) + 2.0);
}

TEST_F(ContourGpu, MatchesCpuReferenceOnTorusAndVase) {
    expect_gpu_matches_cpu(context(), geometry::make_torus(1.0f, 0.4f, 96, 48), every_nth_view(1), "torus");
    expect_gpu_matches_cpu(context(), wavy_vase(), every_nth_view(4), "vase");
    expect_gpu_matches_cpu(context(), geometry::make_cylinder(0.5f, 1.5f, 48, 12, false), every_nth_view(9),
                           "open cylinder");
}

TEST_F(ContourGpu, AtlasBatchingMatchesCpuReference) {
    expect_gpu_matches_cpu(context(), wavy_vase(), every_nth_view(3), "vase (atlas)", contours::ViewBatching::Atlas);
}

TEST_F(ContourGpu, ComputeRasterMatchesCpuReference) {
    expect_gpu_matches_cpu(context(), geometry::make_torus(1.0f, 0.4f, 96, 48), every_nth_view(2), "torus (compute)",
                           contours::ViewBatching::Compute);
    expect_gpu_matches_cpu(context(), wavy_vase(), every_nth_view(3), "vase (compute)",
                           contours::ViewBatching::Compute);
    expect_gpu_matches_cpu(context(), geometry::make_cylinder(0.5f, 1.5f, 48, 12, false), every_nth_view(9),
                           "open cylinder (compute)", contours::ViewBatching::Compute);
    if (testing::datasets_dir())
        for (auto [category, id] : {std::pair{"Chair", 101}, {"Airplane", 61}}) {
            auto mesh = testing::labeled_psb(category, id);
            ASSERT_TRUE(mesh.has_value());
            expect_gpu_matches_cpu(context(), *mesh, every_nth_view(7), category, contours::ViewBatching::Compute);
        }
}

TEST_F(ContourGpu, MatchesCpuReferenceOnLabeledPsbModels) {
    if (!testing::datasets_dir()) GTEST_SKIP() << "datasets not present";
    for (auto [category, id] : {std::pair{"Chair", 101}, {"Airplane", 61}, {"Vase", 367}}) {
        auto mesh = testing::labeled_psb(category, id);
        ASSERT_TRUE(mesh.has_value());
        expect_gpu_matches_cpu(context(), *mesh, every_nth_view(7), category);
    }
}

TEST_F(ContourGpu, BatchEqualsSingleRenders) {
    ContourParams params;
    params.image_size = 96;
    ContourMesh a = contours::prepare_contour_mesh(geometry::make_torus(1.0f, 0.3f, 48, 24));
    ContourMesh b = contours::prepare_contour_mesh(wavy_vase());
    std::vector<ViewFrame> views = every_nth_view(13);
    contours::ContourRenderer renderer(context(), params);
    std::vector<contours::LineImages> batch = renderer.render_all({&a, &b}, views);
    ASSERT_EQ(batch.size(), 2u);
    EXPECT_EQ(batch[0].pixels, renderer.render(a, views).pixels);
    EXPECT_EQ(batch[1].pixels, renderer.render(b, views).pixels);
}

TEST_F(ContourGpu, RejectsBadParameters) {
    ContourParams params;
    params.image_size = 2;
    EXPECT_THROW(contours::ContourRenderer(context(), params), std::invalid_argument);
    contours::ContourRenderer renderer(context(), ContourParams{});
    ContourMesh sphere = contours::prepare_contour_mesh(geometry::make_icosphere(1.0f, 1));
    EXPECT_THROW(renderer.render(sphere, {}), std::invalid_argument);
    EXPECT_THROW(contours::prepare_contour_mesh(geometry::Mesh{}), std::invalid_argument);
}

}  // namespace
}  // namespace s2d

namespace s2d {
namespace {

TEST_F(ContourGpu, AutomaticBackendPicksTheCpuPathOnCpuDevices) {
    bool cpu_device = context().device_info().type == "cpu";
    EXPECT_EQ(gpu::resolve_unmeasured(gpu::Backend::Automatic, &context()),
              cpu_device ? gpu::Backend::Cpu : gpu::Backend::Vulkan);
    EXPECT_EQ(gpu::resolve_unmeasured(gpu::Backend::Vulkan, &context()), gpu::Backend::Vulkan);
    EXPECT_EQ(gpu::resolve_unmeasured(gpu::Backend::Cpu, &context()), gpu::Backend::Cpu);
    EXPECT_EQ(gpu::resolve_unmeasured(gpu::Backend::Automatic, nullptr), gpu::Backend::Cpu);
    EXPECT_EQ(gpu::parse_backend("vulkan"), gpu::Backend::Vulkan);
    EXPECT_EQ(testing::error_of([] { gpu::parse_backend("metal", "--renderer"); }),
              "--renderer: unknown backend 'metal' (auto, vulkan, cpu)");
}

}  // namespace
}  // namespace s2d
