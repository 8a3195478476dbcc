// The Vulkan shaded renderer (engine/render/shaded_gpu) against its CPU reference
// (render/shaded_cpu) on generated models, parts coloured by label, from several views and
// sizes: the pictures agree pixel for pixel within 2 levels (rounding of the colour) except
// where a triangle's edge crosses a pixel (the rasterisation rules differ there), which must
// stay under 0.5% of the object's pixels (measured: at most 0.16%). Under the validation layer (support/gpu_test.h).
#include <cstdio>

#include <gtest/gtest.h>

#include "database/default_database.h"
#include "engine/geometry/primitives.h"
#include "engine/image/png.h"
#include "engine/render/shaded_gpu.h"
#include "tests/support/gpu_test.h"
#include "tests/support/test_meshes.h"

namespace s2d {
namespace {

class ShadedGpu : public testing::GpuTest {};

struct Agreement {
    size_t object = 0;     // pixels that are not background in either picture
    size_t differ = 0;     // pixels more than 2 levels apart in a channel
    int worst = 0;         // the largest difference
};

Agreement compare(const image::Image8& a, const image::Image8& b) {
    Agreement r;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const uint8_t *p = a.at(x, y), *q = b.at(x, y);
            bool background = p[0] == 255 && p[1] == 255 && p[2] == 255 && q[0] == 255 && q[1] == 255 && q[2] == 255;
            if (background) continue;
            ++r.object;
            int d = 0;
            for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(p[c]) - int(q[c])));
            r.worst = std::max(r.worst, d);
            r.differ += d > 2;
        }
    return r;
}

TEST_F(ShadedGpu, AgreesWithTheCpuReferenceOnGeneratedModels) {
    database::GeneratorParams g;
    g.count = 12;
    database::GeneratedCollection collection = database::analyse_generated_collection(g);
    render::ShadedRendererGpu gpu(context());
    contours::ViewSphere sphere(12);
    size_t pictures = 0;
    for (size_t m = 0; m < collection.models.size(); m += 3) {
        std::vector<render::ColoredMesh> meshes;
        for (const database::Part& p : collection.models[m].parts) meshes.push_back({&p.mesh, render::label_color(p.label)});
        for (int view : {0, 5, 9})
            for (int size : {112, 480}) {
                image::Image8 cpu = render::render_shaded(meshes, sphere[view], size);
                image::Image8 vk = gpu.render(meshes, sphere[view], size);
                Agreement a = compare(cpu, vk);
                ASSERT_GT(a.object, size_t(size));  // the model is in the picture
                const double share = double(a.differ) / double(a.object);
                EXPECT_LT(share, 0.005) << collection.models[m].name << " view " << view << " size " << size << ": " << a.differ << " of "
                                       << a.object << " pixels differ (worst by " << a.worst << ")";
                if (m == 0 && view == 5 && size == 480) {
                    image::write_png(testing::scratch_dir() / "shaded-cpu.png", cpu);
                    image::write_png(testing::scratch_dir() / "shaded-vulkan.png", vk);
                }
                std::printf("%s view %d size %d: %.2f%% of %zu pixels differ, worst by %d\n", collection.models[m].name.c_str(), view, size,
                            100.0 * share, a.object, a.worst);
                ++pictures;
            }
    }
    EXPECT_EQ(pictures, 4u * 3u * 2u);
}

TEST_F(ShadedGpu, MeshesKeptOnTheDeviceAreReplacedWhenTheyChange) {
    // The same meshes again draw from the buffer already there; other meshes (or the same
    // ones moved) are uploaded again: a picture never shows the previous design.
    geometry::Mesh a = geometry::make_icosphere(1.0f, 2), b = geometry::make_icosphere(1.0f, 2);
    for (glm::vec3& p : b.positions) p = 0.5f * p + glm::vec3(0.3f, 0.0f, 0.0f);
    const contours::ViewFrame view = contours::ViewSphere(3)[1];
    render::ShadedRendererGpu gpu(context());
    image::Image8 first = gpu.render_framed({{&a, {0.9f, 0.4f, 0.3f}}}, view, 96, glm::vec3(0.0f), 1.2f);
    image::Image8 other = gpu.render_framed({{&b, {0.9f, 0.4f, 0.3f}}}, view, 96, glm::vec3(0.0f), 1.2f);
    EXPECT_NE(first.pixels, other.pixels);
    EXPECT_EQ(gpu.render_framed({{&a, {0.9f, 0.4f, 0.3f}}}, view, 96, glm::vec3(0.0f), 1.2f).pixels, first.pixels);
    for (glm::vec3& p : a.positions) p.x += 0.2f;  // the same mesh object, moved
    EXPECT_NE(gpu.render_framed({{&a, {0.9f, 0.4f, 0.3f}}}, view, 96, glm::vec3(0.0f), 1.2f).pixels, first.pixels);
    EXPECT_NE(gpu.render_framed({{&a, {0.2f, 0.4f, 0.9f}}}, view, 96, glm::vec3(0.0f), 1.2f).pixels, first.pixels);  // recoloured
}

TEST_F(ShadedGpu, AnEmptyDesignIsAWhitePicture) {
    render::ShadedRendererGpu gpu(context());
    image::Image8 picture = gpu.render({}, contours::ViewSphere(1)[0], 64);
    ASSERT_EQ(picture.width, 64);
    for (uint8_t v : picture.pixels) ASSERT_EQ(v, 255);
}

}  // namespace
}  // namespace s2d
