// The Vulkan shaded renderer (engine/render/shaded_gpu) against its CPU reference
// (render/shaded_cpu) on generated models, parts coloured by label, from several views and
// sizes: the pictures agree pixel for pixel within 2 levels (rounding of the colour) except
// where a triangle's edge crosses a pixel (the rasterisation rules differ there), which must
// stay under 0.5% of the object's pixels or 3 pixels (measured: at most 0.28%, and 2 of 393 on
// a thin airliner at 112 px). Under the validation layer (support/gpu_test.h).
#include <algorithm>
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
    size_t object = 0;  // pixels that are not background in either picture
    size_t differ = 0;  // pixels more than 2 levels apart in a channel
    int worst = 0;      // the largest difference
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
        for (const database::Part& p : collection.models[m].parts)
            meshes.push_back({&p.mesh, render::label_color(p.label)});
        for (int view : {0, 5, 9})
            for (int size : {112, 480}) {
                image::Image8 cpu = render::render_shaded(meshes, sphere[view], size);
                image::Image8 vk = gpu.render(meshes, sphere[view], size);
                Agreement a = compare(cpu, vk);
                ASSERT_GT(a.object, size_t(size));  // the model is in the picture
                const double share = double(a.differ) / double(a.object);
                // Under 0.5% of the object's pixels, or 3 pixels for an object so thin that it
                // is nearly all edge (an airliner seen edge-on at 112 px covers 393 pixels).
                EXPECT_LE(a.differ, std::max<size_t>(3, size_t(0.005 * double(a.object))))
                    << collection.models[m].name << " view " << view << " size " << size << ": " << a.differ << " of "
                    << a.object << " pixels differ (worst by " << a.worst << ")";
                if (m == 0 && view == 5 && size == 480) {
                    image::write_png(testing::scratch_dir() / "shaded-cpu.png", cpu);
                    image::write_png(testing::scratch_dir() / "shaded-vulkan.png", vk);
                }
                std::printf("%s view %d size %d: %.2f%% of %zu pixels differ, worst by %d\n",
                            collection.models[m].name.c_str(), view, size, 100.0 * share, a.object, a.worst);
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
    EXPECT_NE(gpu.render_framed({{&a, {0.2f, 0.4f, 0.9f}}}, view, 96, glm::vec3(0.0f), 1.2f).pixels,
              first.pixels);  // recoloured
}

// Multisampled (4 samples) against the reference drawn at twice the size and averaged: the two
// sample patterns differ (Vulkan's standard rotated grid, the reference's ordered 2 x 2), so
// an edge pixel may be a few coverage steps apart; inside the faces they agree. Bounds: the
// mean difference over the object's pixels under 8 levels (measured: 2.3 to 5.5) and under 1% of them more than a
// quarter of the range (64 levels) apart (measured: at most 0.08%).
TEST_F(ShadedGpu, MultisampledAgreesWithTheSupersampledReference) {
    database::GeneratorParams g;
    g.count = 6;
    database::GeneratedCollection collection = database::analyse_generated_collection(g);
    render::ShadedRendererGpu gpu(context(), VK_SAMPLE_COUNT_4_BIT);
    render::ShadedRendererGpu aliased(context());
    contours::ViewSphere sphere(12);
    for (size_t m = 0; m < collection.models.size(); m += 2) {
        std::vector<render::ColoredMesh> meshes;
        for (const database::Part& p : collection.models[m].parts)
            meshes.push_back({&p.mesh, render::label_color(p.label)});
        for (int view : {2, 7}) {
            const render::ShadedPicture framing = render::shaded_framing(meshes, sphere[view]);
            const int size = 240;
            image::Image8 cpu =
                render::render_shaded_framed_antialiased(meshes, sphere[view], size, framing.centre, framing.radius);
            image::Image8 vk = gpu.render(meshes, sphere[view], size);
            image::Image8 jagged = aliased.render(meshes, sphere[view], size);
            size_t object = 0, far_apart = 0, partial = 0;
            double sum = 0.0;
            for (int y = 0; y < size; ++y)
                for (int x = 0; x < size; ++x) {
                    const uint8_t *p = cpu.at(x, y), *q = vk.at(x, y), *j = jagged.at(x, y);
                    if (p[0] == 255 && p[1] == 255 && p[2] == 255 && q[0] == 255 && q[1] == 255 && q[2] == 255)
                        continue;
                    ++object;
                    int d = 0;
                    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(p[c]) - int(q[c])));
                    sum += d;
                    far_apart += d > 64;
                    // An edge pixel of the multisampled picture is a blend the single-sampled one never has.
                    int blend = 0;
                    for (int c = 0; c < 3; ++c) blend = std::max(blend, std::abs(int(q[c]) - int(j[c])));
                    partial += blend > 8;
                }
            ASSERT_GT(object, size_t(size));
            const double mean = sum / double(object), share = double(far_apart) / double(object);
            EXPECT_LT(mean, 8.0) << collection.models[m].name << " view " << view;
            EXPECT_LT(share, 0.01) << collection.models[m].name << " view " << view;
            EXPECT_GT(partial, size_t(size) / 4) << "the multisampled picture has no blended edge pixels";
            std::printf(
                "%s view %d: mean difference %.2f levels, %.2f%% of %zu pixels more than 64 apart, %zu edge pixels "
                "blended\n",
                collection.models[m].name.c_str(), view, mean, 100.0 * share, object, partial);
            if (m == 0 && view == 2) {
                image::write_png(testing::scratch_dir() / "shaded-msaa-cpu.png", cpu);
                image::write_png(testing::scratch_dir() / "shaded-msaa-vulkan.png", vk);
            }
        }
    }
}

// Several pictures drawn as tiles of one target are the pictures drawn one by one (but for a
// few edge samples, within 0.1% of the values); each mesh
// goes to the device once, however many pictures draw it.
TEST_F(ShadedGpu, TilesOfOnePassAreThePicturesDrawnAlone) {
    database::GeneratorParams g;
    g.count = 4;
    database::GeneratedCollection collection = database::analyse_generated_collection(g);
    render::ShadedRendererGpu gpu(context(), VK_SAMPLE_COUNT_4_BIT);
    contours::ViewSphere sphere(12);
    std::vector<render::ShadedPicture> pictures;
    size_t distinct = 0;
    for (const auto& model : collection.models)
        for (const database::Part& p : model.parts) {
            pictures.push_back(
                render::shaded_framing({{&p.mesh, render::label_color(p.label)}}, sphere[int(pictures.size() % 12)]));
            ++distinct;
        }
    ASSERT_GT(pictures.size(), 8u);
    const std::vector<image::Image8> together = gpu.render_many(pictures, 112);
    EXPECT_EQ(gpu.meshes().uploads(), distinct);
    ASSERT_EQ(together.size(), pictures.size());
    for (size_t i = 0; i < pictures.size(); ++i) {
        const image::Image8 alone =
            gpu.render_framed(pictures[i].meshes, pictures[i].view, 112, pictures[i].centre, pictures[i].radius);
        size_t differ = 0;
        for (size_t k = 0; k < alone.pixels.size(); ++k)
            differ += std::abs(int(alone.pixels[k]) - int(together[i].pixels[k])) > 2;
        // A tile's offset moves where a vertex lands by a rounding step of the rasteriser's
        // sub-pixel grid, so a few edge samples flip (measured: at most 6 of 37,632 values).
        EXPECT_LE(differ, alone.pixels.size() / 1000) << "picture " << i;
    }
    EXPECT_EQ(gpu.meshes().uploads(), distinct);  // drawn again without one more upload
}

// Past the byte budget the least recently drawn meshes leave the device; a picture of them
// later uploads them again and is the same picture.
TEST_F(ShadedGpu, MeshesPastTheBudgetLeaveAndComeBack) {
    std::vector<geometry::Mesh> spheres;
    for (int i = 0; i < 4; ++i) {
        spheres.push_back(geometry::make_icosphere(1.0f, 3));
        for (glm::vec3& p : spheres.back().positions) p += glm::vec3(0.1f * float(i), 0.0f, 0.0f);
    }
    const size_t one = spheres[0].faces.size() * 3 * render::DeviceMeshes::kFloatsPerCorner * sizeof(float);
    render::DeviceMeshes meshes(context(), 2 * one + one / 2);  // room for two
    for (const geometry::Mesh& m : spheres) meshes.acquire({&m});
    EXPECT_EQ(meshes.resident_meshes(), 2u);
    EXPECT_LE(meshes.resident_bytes(), 2 * one + one / 2);
    EXPECT_EQ(meshes.uploads(), 4u);
    meshes.acquire({&spheres[3]});  // still there
    EXPECT_EQ(meshes.uploads(), 4u);
    meshes.acquire({&spheres[0]});  // gone, back again
    EXPECT_EQ(meshes.uploads(), 5u);
    // One picture needing more than the budget keeps all it draws.
    std::vector<render::DeviceMesh> all = meshes.acquire({&spheres[0], &spheres[1], &spheres[2], &spheres[3]});
    for (const render::DeviceMesh& m : all) EXPECT_NE(m.buffer, VK_NULL_HANDLE);
    EXPECT_EQ(meshes.resident_meshes(), 4u);
}

// Outlines: single-sampled, the Vulkan pass marks the pixels the reference marks (the same rule
// on the same depths; a pixel may flip where two depths differ by about the step, or where
// the faces' edges differ: under 1% of the object's pixels, measured at most 0.18%);
// multisampled against the reference's supersampled outlines (the sample patterns differ
// along every outline): mean difference under 16 levels (measured 3.1 to 11.3). The outline is
// there (dark pixels along the silhouette) and only when asked for.
TEST_F(ShadedGpu, OutlinesAgreeWithTheReference) {
    database::GeneratorParams g;
    g.count = 6;
    database::GeneratedCollection collection = database::analyse_generated_collection(g);
    render::ShadedRendererGpu single(context()), multi(context(), VK_SAMPLE_COUNT_4_BIT);
    contours::ViewSphere sphere(12);
    auto dark = [](const image::Image8& im) {
        size_t n = 0;
        for (int y = 0; y < im.height; ++y)
            for (int x = 0; x < im.width; ++x) n += im.at(x, y)[0] < 60 && im.at(x, y)[1] < 60 && im.at(x, y)[2] < 70;
        return n;
    };
    for (size_t m = 0; m < collection.models.size(); m += 2) {
        std::vector<render::ColoredMesh> meshes;
        for (const database::Part& p : collection.models[m].parts)
            meshes.push_back({&p.mesh, render::label_color(p.label)});
        for (int view : {1, 6}) {
            const int size = 240;
            render::ShadedPicture picture = render::shaded_framing(meshes, sphere[view]);
            const image::Image8 plain = single.paint_one(picture, size);
            picture.outlines = true;
            const image::Image8 vk = single.paint_one(picture, size);
            const image::Image8 cpu =
                render::render_shaded_framed(meshes, sphere[view], size, picture.centre, picture.radius, true);
            const Agreement a = compare(cpu, vk);
            EXPECT_LT(double(a.differ) / double(a.object), 0.01) << collection.models[m].name << " view " << view;
            EXPECT_GT(dark(vk), dark(plain) + size_t(size)) << "no outline drawn";  // faces in shadow may be dark too
            const image::Image8 vk_aa = multi.paint_one(picture, size);
            const image::Image8 cpu_aa = render::render_shaded_framed_antialiased(meshes, sphere[view], size,
                                                                                  picture.centre, picture.radius, true);
            double sum = 0.0;
            size_t object = 0;
            for (int y = 0; y < size; ++y)
                for (int x = 0; x < size; ++x) {
                    const uint8_t *p = cpu_aa.at(x, y), *q = vk_aa.at(x, y);
                    if (p[0] == 255 && p[1] == 255 && p[2] == 255 && q[0] == 255 && q[1] == 255 && q[2] == 255)
                        continue;
                    ++object;
                    int d = 0;
                    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(p[c]) - int(q[c])));
                    sum += d;
                }
            EXPECT_LT(sum / double(object), 16.0) << collection.models[m].name << " view " << view;
            std::printf(
                "%s view %d: single-sampled %.2f%% of %zu pixels differ; multisampled mean difference %.2f levels; %zu "
                "dark pixels\n",
                collection.models[m].name.c_str(), view, 100.0 * double(a.differ) / double(a.object), a.object,
                sum / double(object), dark(vk));
            if (m == 0 && view == 1) {
                image::write_png(testing::scratch_dir() / "outlines-cpu.png", cpu_aa);
                image::write_png(testing::scratch_dir() / "outlines-vulkan.png", vk_aa);
            }
        }
    }
}

TEST_F(ShadedGpu, AnEmptyDesignIsAWhitePicture) {
    render::ShadedRendererGpu gpu(context());
    image::Image8 picture = gpu.render({}, contours::ViewSphere(1)[0], 64);
    ASSERT_EQ(picture.width, 64);
    for (uint8_t v : picture.pixels) ASSERT_EQ(v, 255);
}

}  // namespace
}  // namespace s2d
