// Line-image features: strokes, normalisation, centre window, Zhang-Suen thinning (CPU and
// GPU), and GALF descriptors.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "engine/contours/contour_cpu.h"
#include "engine/features/describe.h"
#include "engine/features/feature_pass_gpu.h"
#include "engine/features/galf.h"
#include "engine/features/galf_gpu.h"
#include "engine/features/normalize.h"
#include "engine/features/skeleton.h"
#include "engine/features/skeleton_gpu.h"
#include "engine/features/strokes.h"
#include "engine/features/svg_sketch.h"
#include "engine/geometry/primitives.h"
#include "engine/index/assign_gpu.h"
#include "tests/support/gpu_test.h"
#include "tests/support/test_meshes.h"

namespace s2d {
namespace {

using features::LineImage;

LineImage from_rows(const std::vector<std::string>& rows) {
    LineImage im(int(rows[0].size()), int(rows.size()));
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) im.at(x, y) = rows[size_t(y)][size_t(x)] == '#' ? 255 : 0;
    return im;
}

std::vector<std::string> to_rows(const LineImage& im) {
    std::vector<std::string> rows;
    for (int y = 0; y < im.height; ++y) {
        std::string r;
        for (int x = 0; x < im.width; ++x) r += im.at(x, y) ? '#' : '.';
        rows.push_back(r);
    }
    return rows;
}

// A hand-drawn-looking sketch: a wobbly rectangle with a cross bar, deterministic from a seed.
features::Sketch wobbly_chair_back(uint32_t seed, glm::vec2 offset = {0, 0}, float scale = 1.0f) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> wobble(0.0f, 1.2f);
    features::Sketch s;
    s.canvas_width = 640;
    s.canvas_height = 480;
    auto line = [&](glm::vec2 a, glm::vec2 b) {
        features::Stroke st;
        for (int i = 0; i <= 40; ++i) {
            glm::vec2 p = a + (b - a) * (float(i) / 40.0f) + glm::vec2(wobble(rng), wobble(rng));
            st.points.push_back(p * scale + offset);
        }
        s.strokes.push_back(st);
    };
    line({200, 100}, {420, 105});
    line({420, 105}, {415, 380});
    line({415, 380}, {205, 375});
    line({205, 375}, {200, 100});
    line({210, 240}, {410, 238});
    line({310, 110}, {308, 370});
    return s;
}

LineImage contour_view(int view) {
    contours::ContourMesh torus = contours::prepare_contour_mesh(geometry::make_torus(1.0f, 0.4f, 96, 48));
    contours::ViewSphere sphere(169);
    contours::LineImages li = contours::render_contours_cpu(torus, {sphere[view]}, contours::ContourParams{});
    return LineImage(li.size, li.size, li.view(0));
}

TEST(Skeleton, KnownPatternsGiveKnownSkeletons) {
    // A 3-pixel-thick horizontal bar thins to its middle row.
    LineImage bar = from_rows({"..........", ".########.", ".########.", ".########.", ".........."});
    EXPECT_EQ(to_rows(features::skeletonize(bar)),
              (std::vector<std::string>{"..........", "..........", "..#####...", "..........", ".........."}));
    // (Worked by hand: the first sub-iteration strips the bottom row and right column, the
    // second the top row, left column and the pixel at (7, 2), whose only neighbours are N, W
    // and NW; what is left is one row with both ends eroded unevenly, as Zhang-Suen does.)
    // A one-pixel line and an isolated pixel are already skeletons.
    LineImage thin = from_rows({".......", ".#####.", ".......", "...#..."});
    EXPECT_EQ(to_rows(features::skeletonize(thin)), to_rows(thin));
    // A filled 5x5 square thins to its centre.
    LineImage square = from_rows({".......", ".#####.", ".#####.", ".#####.", ".#####.", ".#####.", "......."});
    LineImage s = features::skeletonize(square);
    EXPECT_EQ(s.line_pixels(), 1u);
    EXPECT_TRUE(s.at(3, 3));
}

// 8-connected components of the line pixels.
int components(const LineImage& im) {
    std::vector<int> label(im.pixels.size(), -1);
    int n = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) {
            if (!im.at(x, y) || label[size_t(y) * im.width + x] >= 0) continue;
            std::vector<std::pair<int, int>> stack{{x, y}};
            label[size_t(y) * im.width + x] = n;
            while (!stack.empty()) {
                auto [cx, cy] = stack.back();
                stack.pop_back();
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        int nx = cx + dx, ny = cy + dy;
                        if (nx < 0 || ny < 0 || nx >= im.width || ny >= im.height || !im.at(nx, ny)) continue;
                        int& l = label[size_t(ny) * im.width + nx];
                        if (l < 0) {
                            l = n;
                            stack.push_back({nx, ny});
                        }
                    }
            }
            ++n;
        }
    return n;
}

TEST(Skeleton, IsOnePixelWideAndKeepsConnectivity) {
    LineImage thick = features::normalize_sketch(wobbly_chair_back(3), {.size = 320, .stroke_width_px = 6.0f});
    features::SkeletonReport report;
    LineImage skel = features::skeletonize(thick, &report);
    EXPECT_GT(report.iterations, 1);
    EXPECT_EQ(components(skel), components(thick));
    // One pixel wide: no 2x2 block of line pixels survives, except in the ring thinning keeps
    // around a hole of the thick lines (a background pixel they enclose: the topology is kept,
    // and a ring around a one-pixel hole is 3x3). Holes: background not reached from the border.
    // (The clang build's rasterisation leaves such a hole where GCC's does not.)
    std::vector<uint8_t> outside(size_t(thick.width) * thick.height, 0);
    std::vector<std::pair<int, int>> stack;
    for (int x = 0; x < thick.width; ++x) stack.insert(stack.end(), {{x, 0}, {x, thick.height - 1}});
    for (int y = 0; y < thick.height; ++y) stack.insert(stack.end(), {{0, y}, {thick.width - 1, y}});
    while (!stack.empty()) {
        auto [x, y] = stack.back();
        stack.pop_back();
        if (x < 0 || y < 0 || x >= thick.width || y >= thick.height || thick.at(x, y) ||
            outside[size_t(y) * thick.width + x])
            continue;
        outside[size_t(y) * thick.width + x] = 1;
        stack.insert(stack.end(), {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}});
    }
    auto near_hole = [&](int x, int y) {
        for (int dy = -2; dy <= 3; ++dy)
            for (int dx = -2; dx <= 3; ++dx) {
                const int hx = x + dx, hy = y + dy;
                if (hx >= 0 && hy >= 0 && hx < thick.width && hy < thick.height && !thick.at(hx, hy) &&
                    !outside[size_t(hy) * thick.width + hx])
                    return true;
            }
        return false;
    };
    int blocks = 0;
    for (int y = 0; y + 1 < skel.height; ++y)
        for (int x = 0; x + 1 < skel.width; ++x)
            blocks +=
                skel.at(x, y) && skel.at(x + 1, y) && skel.at(x, y + 1) && skel.at(x + 1, y + 1) && !near_hole(x, y);
    EXPECT_EQ(blocks, 0);
    EXPECT_LT(skel.line_pixels(), thick.line_pixels() / 3);
}

class FeaturesGpu : public testing::GpuTest {};

// Thins `batch` on the GPU and checks every image and the iteration count (the most any image
// took) against the CPU; returns the count.
int expect_gpu_thinning_equals_cpu(gpu::Context& context, const std::vector<LineImage>& batch) {
    features::SkeletonGpu gpu(context);
    int iterations = 0;
    std::vector<LineImage> out = gpu.skeletonize(batch, &iterations);
    EXPECT_EQ(out.size(), batch.size());
    int cpu_iterations = 0;
    for (size_t i = 0; i < std::min(batch.size(), out.size()); ++i) {
        features::SkeletonReport report;
        EXPECT_EQ(out[i].pixels, features::skeletonize(batch[i], &report).pixels) << "image " << i;
        cpu_iterations = std::max(cpu_iterations, report.iterations);
    }
    EXPECT_EQ(iterations, cpu_iterations);
    return iterations;
}

TEST_F(FeaturesGpu, SkeletonGpuEqualsCpuBitForBit) {
    std::vector<LineImage> batch;
    for (uint32_t seed = 0; seed < 4; ++seed)
        batch.push_back(features::normalize_sketch(wobbly_chair_back(seed),
                                                   {.size = 320, .stroke_width_px = 2.0f + float(seed) * 2.0f}));
    for (int v : {10, 80, 150}) batch.push_back(contour_view(v));
    EXPECT_GE(expect_gpu_thinning_equals_cpu(context(), batch), 2);
}

// Widths that are not a multiple of the 32-pixel words, lines touching every border, and a
// blob that takes more iterations than the first submission records.
TEST_F(FeaturesGpu, SkeletonGpuEqualsCpuOnOddSizesAndBorders) {
    std::vector<LineImage> batch;
    for (int k = 0; k < 3; ++k) {
        LineImage im(77, 45);
        for (int y = 0; y < im.height; ++y)
            for (int x = 0; x < im.width; ++x) {
                bool border_band = x < 3 + k || y < 2 || x >= im.width - 4 || y >= im.height - 3 + k;
                bool blob = (x - 38) * (x - 38) + (y - 22) * (y - 22) < 15 * 15;
                bool stripe = (x + y * (k + 1)) % 11 < 4;
                im.at(x, y) = border_band || blob || (stripe && x > 60) ? 255 : 0;
            }
        batch.push_back(im);
    }
    EXPECT_GT(expect_gpu_thinning_equals_cpu(context(), batch), 4);
}

TEST_F(FeaturesGpu, GalfGpuMatchesCpuOnContoursAndSketches) {
    std::vector<LineImage> images;
    for (int v : {5, 60, 120}) images.push_back(features::skeletonize(features::normalize_image(contour_view(v))));
    for (uint32_t seed : {1u, 2u})
        images.push_back(features::skeletonize(features::normalize_sketch(wobbly_chair_back(seed))));
    features::GalfGpu gpu(context(), 320, {}, 4);  // a batch smaller than the input: two submissions
    features::GalfExtractor cpu(320);
    auto gpu_maps = gpu.responses(images);
    ASSERT_EQ(gpu_maps.size(), images.size());
    std::vector<features::GalfFeatures> gpu_features = gpu.extract(images);
    for (size_t i = 0; i < images.size(); ++i) {
        auto cpu_maps = cpu.responses(images[i]);
        double peak = 0.0, worst = 0.0;
        for (size_t o = 0; o < 4; ++o)
            for (size_t p = 0; p < cpu_maps[o].size(); ++p) {
                peak = std::max(peak, double(cpu_maps[o][p]));
                worst = std::max(worst, double(std::abs(cpu_maps[o][p] - gpu_maps[i][o][p])));
            }
        // Tolerance: single-precision FFTs of different factorisations (VkFFT transforms the full
        // complex image, FFTW its real half); 1e-4 of the peak response.
        EXPECT_LT(worst, 1e-4 * peak) << "image " << i << " peak " << peak;
        features::GalfFeatures f = cpu.extract(images[i]);
        ASSERT_EQ(f.keypoints, gpu_features[i].keypoints) << "image " << i;
        double worst_d = 0.0;
        for (size_t k = 0; k < f.values.size(); ++k)
            worst_d = std::max(worst_d, double(std::abs(f.values[k] - gpu_features[i].values[k])));
        EXPECT_LT(worst_d, 1e-3) << "image " << i;  // descriptors are unit vectors
    }
}

TEST(Normalize, FitsLinesIntoTheImageCentredWithAspectKept) {
    features::Sketch s = wobbly_chair_back(1);
    LineImage n = features::normalize_sketch(s);
    features::PixelBox box = features::line_bounds(n);
    // The taller side (the sketch is 275 high, 220 wide) spans 90% of 320.
    EXPECT_NEAR(box.height(), 288, 4);
    EXPECT_NEAR(double(box.width()) / box.height(), 225.0 / 285.0, 0.03);
    EXPECT_NEAR(0.5 * (box.x0 + box.x1), 160.0, 2.0);
    EXPECT_NEAR(0.5 * (box.y0 + box.y1), 160.0, 2.0);
    // The raster path gives the same box as the stroke path.
    LineImage via_raster = features::normalize_image(features::rasterize(s));
    features::PixelBox box2 = features::line_bounds(via_raster);
    EXPECT_NEAR(box2.height(), box.height(), 4);
    EXPECT_NEAR(box2.width(), box.width(), 4);
}

TEST(Normalize, CentreWindowHasTwoThirdsOfTheBoxArea) {
    LineImage n = features::normalize_sketch(wobbly_chair_back(2));
    features::PixelBox box = features::line_bounds(n);
    features::Region w = features::centre_window(n);
    double ratio = double(w.size().x * w.size().y) / double(box.width() * box.height());
    EXPECT_NEAR(ratio, 2.0 / 3.0, 1e-4);
    LineImage detail = features::centre_window_image(n);
    EXPECT_FALSE(detail.empty_of_lines());  // the cross bars pass through the centre
    // The window holds the cross but not the frame around it: no line pixel in the outer
    // columns, where the frame's sides would land if the window leaked.
    for (int y = 0; y < 320; ++y)
        for (int x : {0, 1, 2, 317, 318, 319}) ASSERT_FALSE(detail.at(x, y)) << x << "," << y;
    EXPECT_EQ(detail.width, 320);
}

// resample_region's definition, pixel by pixel: a destination pixel is a line when a source
// pixel of the region under it is (the nearest source pixel when enlarging).
LineImage resample_per_pixel(const LineImage& image, const features::Region& region,
                             const features::NormalizeParams& params) {
    const int size = params.size;
    LineImage out(size, size);
    float longest = std::max(region.size().x, region.size().y);
    if (!(longest > 0.0f)) return out;
    float scale = float(size) * (1.0f - 2.0f * params.margin) / longest;
    glm::vec2 centre = 0.5f * (region.min + region.max), dst_centre(0.5f * float(size));
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            glm::vec2 a = (glm::vec2(float(x), float(y)) - dst_centre) / scale + centre;
            glm::vec2 b = (glm::vec2(float(x + 1), float(y + 1)) - dst_centre) / scale + centre;
            int sx0 = int(std::floor(a.x)), sy0 = int(std::floor(a.y));
            int sx1 = std::max(sx0 + 1, int(std::ceil(b.x))), sy1 = std::max(sy0 + 1, int(std::ceil(b.y)));
            if (scale > 1.0f) {
                sx0 = int(std::floor(0.5f * (a.x + b.x)));
                sy0 = int(std::floor(0.5f * (a.y + b.y)));
                sx1 = sx0 + 1;
                sy1 = sy0 + 1;
            }
            sx0 = std::max({sx0, 0, int(std::floor(region.min.x))});
            sy0 = std::max({sy0, 0, int(std::floor(region.min.y))});
            sx1 = std::min({sx1, image.width, int(std::ceil(region.max.x))});
            sy1 = std::min({sy1, image.height, int(std::ceil(region.max.y))});
            bool line = false;
            for (int sy = sy0; sy < sy1 && !line; ++sy)
                for (int sx = sx0; sx < sx1 && !line; ++sx) line = image.at(sx, sy) != 0;
            if (line) out.at(x, y) = 255;
        }
    return out;
}

TEST(Normalize, SeparablePoolingEqualsThePerPixelDefinition) {
    // Contour views of the torus (enlarged, shrunk, both centre windows), a sketch raster, and
    // regions reaching past the image's border.
    std::vector<LineImage> pictures;
    for (int view : {0, 40, 84, 120, 168}) pictures.push_back(contour_view(view));
    pictures.push_back(features::rasterize(wobbly_chair_back(3)));
    int compared = 0;
    for (const LineImage& p : pictures) {
        features::PixelBox box = features::line_bounds(p);
        ASSERT_FALSE(box.empty());
        std::vector<features::Region> regions = {
            {{float(box.x0), float(box.y0)}, {float(box.x1), float(box.y1)}},
            {{0.0f, 0.0f}, {float(p.width), float(p.height)}},
            {{-20.5f, 10.25f}, {float(p.width) + 7.0f, float(p.height) * 0.5f}},
            {{float(box.x0) + 3.3f, float(box.y0) + 1.7f}, {float(box.x0) + 40.9f, float(box.y0) + 22.1f}},
        };
        for (const features::Region& r : regions)
            for (int size : {320, 64, 500}) {
                features::NormalizeParams params;
                params.size = size;
                EXPECT_EQ(features::resample_region(p, r, params).pixels, resample_per_pixel(p, r, params).pixels)
                    << "picture " << compared / 12 << ", region " << r.min.x << "," << r.min.y << " - " << r.max.x
                    << "," << r.max.y << ", size " << size;
                ++compared;
            }
        LineImage n = features::normalize_image(p);
        EXPECT_EQ(features::centre_window_image(n).pixels,
                  resample_per_pixel(n, features::centre_window(n), {}).pixels);
    }
    EXPECT_EQ(compared, 72);
}

TEST(Strokes, RoundTripAndBadInput) {
    features::Sketch s = wobbly_chair_back(5);
    s.strokes[0].pressure.assign(s.strokes[0].points.size(), 0.5f);
    features::Sketch back = features::parse_sketch(features::sketch_to_json(s), "mem");
    ASSERT_EQ(back.strokes.size(), s.strokes.size());
    EXPECT_EQ(back.strokes[0].pressure.size(), s.strokes[0].points.size());
    EXPECT_NEAR(back.strokes[2].points[7].x, s.strokes[2].points[7].x, 1e-3f);

    auto error = [](const std::string& text) {
        try {
            features::parse_sketch(text, "bad.json");
        } catch (const features::SketchError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(error("{").find("bad.json: not valid JSON"), std::string::npos);
    EXPECT_NE(error(R"({"format":"s2d-strokes","version":1,"strokes":[{"points":[[1,2],[null,3]]}]})")
                  .find("stroke 0: point 1: must be [x, y]"),
              std::string::npos);
    EXPECT_NE(
        error(R"({"format":"s2d-strokes","version":1,"strokes":[{"points":[]}]})").find("stroke 0: has no points"),
        std::string::npos);
    EXPECT_NE(error(R"({"format":"s2d-strokes","version":1,"canvas":[100,100],"strokes":[{"points":[[1e9,2]]}]})")
                  .find("absurdly far"),
              std::string::npos);
    EXPECT_NE(error(R"({"format":"s2d-strokes","version":99,"strokes":[]})").find("newer"), std::string::npos);
    EXPECT_NE(error(R"({"format":"svg","version":1,"strokes":[]})").find("not an s2d stroke file"), std::string::npos);
    features::Sketch empty = features::parse_sketch(R"({"format":"s2d-strokes","version":1,"strokes":[]})", "e.json");
    EXPECT_THROW(features::normalize_sketch(empty), features::SketchError);
    EXPECT_THROW(features::read_sketch("/nonexistent/s.json"), features::SketchError);
}

// SVG stroke paths: relative and absolute commands, implicit repeats, both number spellings
// the TU-Berlin files use, group transforms, and errors that name the place.
TEST(SvgSketch, PathsBecomeStrokesInCanvasPixels) {
    const std::string svg = R"svg(<?xml version="1.0"?>
<svg viewBox="10 20 200 100" xmlns="http://www.w3.org/2000/svg"><title>t</title>
<g transform="translate(10,20)"><g transform="scale(2)">
<path d="M0 0 L10 0 l0,10 H0 v-5 z"/>
<path d="M5,5C5,5 6.5,5.5 7,7Q8 8 9 9"/>
<path d="m1 1 2 0 2 0"/>
</g></g>
<polyline points="0,0 1e1,0 20 0"/>
</svg>)svg";
    features::Sketch s = features::parse_svg_sketch(svg, "t.svg");
    EXPECT_EQ(s.canvas_width, 200);
    EXPECT_EQ(s.canvas_height, 100);
    ASSERT_EQ(s.strokes.size(), 4u);
    // Path 1 in the group: (x, y) -> (10 + 2x, 20 + 2y), then minus the viewBox's origin.
    const std::vector<glm::vec2> square = {{0, 0}, {20, 0}, {20, 20}, {0, 20}, {0, 10}, {0, 0}};
    ASSERT_EQ(s.strokes[0].points.size(), square.size());
    for (size_t i = 0; i < square.size(); ++i) {
        EXPECT_NEAR(s.strokes[0].points[i].x, square[i].x, 1e-4) << i;
        EXPECT_NEAR(s.strokes[0].points[i].y, square[i].y, 1e-4) << i;
    }
    // The curves end where they should: C at (7, 7), Q at (9, 9).
    EXPECT_NEAR(s.strokes[1].points.back().x, 18.0f, 1e-4);
    EXPECT_GT(s.strokes[1].points.size(), 4u);
    // m with implicit relative lines: (1,1), (3,1), (5,1).
    ASSERT_EQ(s.strokes[2].points.size(), 3u);
    EXPECT_NEAR(s.strokes[2].points[2].x, 10.0f, 1e-4);
    // The polyline outside the groups: exponent notation and mixed separators.
    ASSERT_EQ(s.strokes[3].points.size(), 3u);
    EXPECT_NEAR(s.strokes[3].points[1].x, 0.0f, 1e-4);  // 10 - the viewBox's 10
    EXPECT_NEAR(s.strokes[3].points[2].y, -20.0f, 1e-4);

    auto error_of = [](const std::string& text) {
        try {
            features::parse_svg_sketch(text, "bad.svg");
        } catch (const features::SketchError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    const std::string head = R"svg(<svg viewBox="0 0 10 10">)svg";
    EXPECT_NE(
        error_of(head + R"svg(<path d="M0 0 A1 1 0 0 1 5 5"/></svg>)svg").find("path command 'A' is not supported"),
        std::string::npos);
    EXPECT_NE(error_of(head + R"svg(<path d="M0 0 L1"/></svg>)svg").find("a number expected"), std::string::npos);
    EXPECT_NE(error_of(head + R"svg(<path d="5 5"/></svg>)svg").find("starts with a number"), std::string::npos);
    EXPECT_NE(error_of(head + R"svg(<circle r="3"/></svg>)svg").find("<circle> is not a stroke"), std::string::npos);
    // The place: the element's trail from the root and its line.
    EXPECT_NE(error_of(head + "\n<g>\n<path d=\"M0 0\"/>\n<path d=\"M0 0 X\"/></g></svg>")
                  .find("bad.svg: svg > g 1 > path 2 (line 4): "),
              std::string::npos)
        << error_of(head + "\n<g>\n<path d=\"M0 0\"/>\n<path d=\"M0 0 X\"/></g></svg>");
    EXPECT_NE(error_of(head + R"svg(<g transform="skewX(3)"><path d="M0 0"/></g></svg>)svg").find("skewX"),
              std::string::npos);
    EXPECT_NE(error_of(R"svg(<svg><path d="M0 0 L1 1"/></svg>)svg").find("neither a viewBox nor a width"),
              std::string::npos);
    EXPECT_NE(error_of("<svg viewBox=\"0 0 1 1\"><path d=\"M0 0\"></svg>").find("not XML"), std::string::npos);
    EXPECT_NE(error_of(head + R"svg(<path d="M1e30 0"/></svg>)svg").find("out of range"), std::string::npos);
    EXPECT_EQ(error_of(head + R"svg(<path d="M0 0 L1 1"/></svg>)svg").find("bad.svg"), std::string::npos)
        << "a good file has no error";
}

// The TU-Berlin airplanes (when ../shared is present): every stroke of every file, inside the
// 800 x 800 canvas, the drawing's larger side scaled to ~625 as the set's README measures.
TEST(SvgSketch, ReadsTheTuBerlinSketches) {
    const std::filesystem::path dir = std::filesystem::path(S2D_DATASETS_DIR) / "tu-berlin-sketches" / "airplane";
    if (!std::filesystem::exists(dir)) GTEST_SKIP() << dir << " is not here";
    const std::map<std::string, size_t> strokes = {
        {"1.svg", 19}, {"2.svg", 14}, {"3.svg", 10}, {"4.svg", 35}, {"5.svg", 12}};
    for (const auto& [file, count] : strokes) {
        features::Sketch s = features::read_svg_sketch(dir / file);
        EXPECT_EQ(s.strokes.size(), count) << file;
        EXPECT_EQ(s.canvas_width, 800);
        glm::vec2 lo(1e9f), hi(-1e9f);
        for (const features::Stroke& st : s.strokes)
            for (glm::vec2 p : st.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
        EXPECT_GE(lo.x, 80.0f) << file;
        EXPECT_LE(hi.x, 720.0f) << file;
        EXPECT_GE(lo.y, 0.0f) << file;
        EXPECT_LE(hi.y, 800.0f) << file;
        EXPECT_NEAR(std::max(hi.x - lo.x, hi.y - lo.y), 625.0f, 25.0f) << file;
    }
}

TEST(Galf, CoarseResponseGridEqualsFullResolutionAtItsPixels) {
    LineImage im = features::skeletonize(features::normalize_image(contour_view(30)));
    features::GalfParams full;
    full.response_step = 1;
    features::GalfExtractor fine(320, full), coarse(320);
    auto a = fine.responses(im), b = coarse.responses(im);
    ASSERT_EQ(coarse.response_size(), 160);
    double peak = 0.0, worst = 0.0;
    for (int o = 0; o < 4; ++o)
        for (int y = 0; y < 160; ++y)
            for (int x = 0; x < 160; ++x) {
                float va = a[size_t(o)][size_t(2 * y) * 320 + size_t(2 * x)],
                      vb = b[size_t(o)][size_t(y) * 160 + size_t(x)];
                peak = std::max(peak, double(va));
                worst = std::max(worst, double(std::abs(va - vb)));
            }
    // Only the filter's tails beyond 0.25 cycles/pixel (below 4e-6 of its peak) are cut.
    EXPECT_LT(worst, 1e-4 * peak);
}

TEST(Galf, EmptyImageGivesNoFeatures) {
    features::GalfExtractor galf(320);
    features::GalfFeatures f = galf.extract(LineImage(320, 320));
    EXPECT_EQ(f.count(), 0u);
    EXPECT_EQ(f.empty_patches, 1024);
}

TEST(Galf, DescriptorsAreNormalisedAndOrientationSelective) {
    features::GalfExtractor galf(320);
    // Horizontal lines respond to the filter whose frequency axis is vertical (theta = 90 deg).
    LineImage lines(320, 320);
    for (int y = 40; y < 280; y += 20)
        for (int x = 40; x < 280; ++x) lines.at(x, y) = 255;
    auto maps = galf.responses(lines);
    ASSERT_EQ(maps.size(), 4u);
    double energy[4] = {0, 0, 0, 0};
    for (int o = 0; o < 4; ++o)
        for (float v : maps[size_t(o)]) energy[o] += v;
    EXPECT_GT(energy[2], 3.0 * energy[0]);
    EXPECT_GT(energy[2], 3.0 * energy[1]);
    features::GalfFeatures f = galf.extract(lines);
    ASSERT_GT(f.count(), 100u);
    for (size_t i = 0; i < f.count(); ++i) {
        double n2 = 0.0;
        for (int d = 0; d < 64; ++d) n2 += double(f.values[i * 64 + d]) * f.values[i * 64 + d];
        EXPECT_NEAR(n2, 1.0, 1e-4);
    }
    EXPECT_EQ(f.count() + size_t(f.empty_patches), 1024u);
}

// The describe pipeline with every stage on Vulkan against the same pipeline on the CPU, on
// the contour drawings of a real chair (testing::real_chair):
// thinning is bit-identical and the Gabor responses agree within 1e-4, so the words agree but
// where a feature sits on a tie between two words within that tolerance.
TEST_F(FeaturesGpu, DescriberOnVulkanGivesTheCpuWords) {
    const testing::NamedTestMesh chair = testing::real_chair();
    std::printf("drawn: %s\n", chair.name.c_str());
    const geometry::Mesh& mesh = chair.mesh;
    contours::ViewSphere sphere(24);
    features::DescribeParams params;
    features::Vocabularies vocabularies;
    features::Describer cpu(params, &vocabularies);
    std::vector<LineImage> drawings = cpu.draw(mesh, sphere.frames());
    std::vector<float> values;
    for (const LineImage& d : drawings) {
        features::GalfFeatures f = cpu.features(d);
        values.insert(values.end(), f.values.begin(), f.values.end());
    }
    vocabularies[size_t(index::Term::Sketch)] =
        index::train_vocabulary(values, 64, {.words = 200, .max_iterations = 5, .seed = 3});
    const std::vector<features::Words> a = cpu.words(index::Term::Sketch, drawings);
    // Both Vulkan paths: the fused pass (where the device has shaderFloat64) and the stages one
    // by one with every intermediate on the host.
    for (bool fuse : {true, false}) {
        features::DescribeBackends on_gpu{&context(), {}, fuse};
        on_gpu.choice.thin.on_gpu = on_gpu.choice.gabor.on_gpu = on_gpu.choice.assign.on_gpu = true;
        features::Describer gpu(params, &vocabularies, on_gpu);
        std::vector<features::Words> b = gpu.words(index::Term::Sketch, drawings);
        // Which path ran: the Describer fuses only where the device has shaderFloat64.
        const char* path = !fuse                     ? "staged"
                           : context().has_float64() ? "fused"
                                                     : "staged (fused asked; no shaderFloat64)";
        ASSERT_EQ(a.size(), b.size());
        size_t words = 0, differ = 0;
        for (size_t i = 0; i < a.size(); ++i) {
            ASSERT_EQ(a[i].size(), b[i].size()) << "drawing " << i << " (" << path << ")";  // the same keypoints kept
            for (size_t k = 0; k < a[i].size(); ++k) differ += a[i][k] != b[i][k];
            words += a[i].size();
        }
        std::printf("%zu drawings, %zu words: %zu differ between the Vulkan (%s) and CPU paths\n", a.size(), words,
                    differ, path);
        EXPECT_GT(words, 2000u);
        EXPECT_LE(differ, words / 1000);  // at least 99.9% identical
    }
}

// The fused pass (thinning, GALF and assignment without the host between them) against the
// CPU stages one by one, on a real chair's drawings (testing::real_chair), two sketches and an empty drawing, in GALF
// batches of 4 (several transforms per submission, the last one partly empty): the same keypoints, descriptors within
// 1e-6 of the staged Vulkan path's (the CPU's describe() on the same response maps: the same double arithmetic, but for
// a multiply-add the CPU compiler may fuse) and 1e-5 of the CPU's (through the responses' 1e-4 of their peak), and the
// words of at least 99.9% of the features.
TEST_F(FeaturesGpu, FusedPassMatchesTheCpuStages) {
    if (!context().has_float64()) GTEST_SKIP() << "the fused pass needs shaderFloat64";
    const testing::NamedTestMesh chair = testing::real_chair();
    std::printf("drawn: %s\n", chair.name.c_str());
    const geometry::Mesh& mesh = chair.mesh;
    features::DescribeParams params;
    features::Describer cpu(params);
    std::vector<LineImage> drawings = cpu.draw(mesh, contours::ViewSphere(24).frames());
    for (uint32_t seed : {4u, 5u}) drawings.push_back(cpu.normalize_sketch(wobbly_chair_back(seed)));
    drawings.push_back(LineImage(320, 320));
    drawings.erase(drawings.begin() + 17, drawings.end() - 3);  // 17 views: not a multiple of the batch
    std::vector<features::GalfFeatures> expected;
    std::vector<float> values;
    for (const LineImage& d : drawings) {
        expected.push_back(cpu.features(d));
        values.insert(values.end(), expected.back().values.begin(), expected.back().values.end());
    }
    index::Vocabulary vocabulary = index::train_vocabulary(values, 64, {.words = 300, .max_iterations = 5, .seed = 7});
    index::WordAssignerGpu assign(context(), vocabulary);
    features::SkeletonGpu thin(context());
    features::GalfGpu gabor(context(), 320, params.galf, 4);
    features::FeaturePassGpu pass(context(), thin, gabor);
    features::FeaturePassResult got = pass.run(drawings, assign, true);
    std::vector<features::GalfFeatures> staged = gabor.extract(thin.skeletonize(drawings));
    ASSERT_EQ(got.words.size(), drawings.size());
    ASSERT_EQ(got.features.size(), drawings.size());
    size_t words = 0, differ = 0;
    double worst = 0.0, worst_staged = 0.0;
    for (size_t i = 0; i < drawings.size(); ++i) {
        ASSERT_EQ(got.features[i].keypoints, expected[i].keypoints) << "drawing " << i;
        ASSERT_EQ(got.features[i].values.size(), expected[i].values.size());
        ASSERT_EQ(staged[i].values.size(), expected[i].values.size());
        for (size_t v = 0; v < expected[i].values.size(); ++v) {
            worst = std::max(worst, double(std::abs(got.features[i].values[v] - expected[i].values[v])));
            worst_staged = std::max(worst_staged, double(std::abs(got.features[i].values[v] - staged[i].values[v])));
        }
        std::vector<uint32_t> cpu_words = index::assign_words(vocabulary, expected[i].values);
        ASSERT_EQ(got.words[i].size(), cpu_words.size()) << "drawing " << i;
        for (size_t k = 0; k < cpu_words.size(); ++k) differ += got.words[i][k] != cpu_words[k];
        words += cpu_words.size();
    }
    std::printf(
        "%zu drawings, %zu features: descriptors within %.2e of the CPU's, %.2e of the staged Vulkan path's, %zu words "
        "differ\n",
        drawings.size(), words, worst, worst_staged, differ);
    EXPECT_TRUE(got.words.back().empty());  // the empty drawing
    EXPECT_GT(words, 2000u);
    EXPECT_LT(worst, 1e-5);
    EXPECT_LT(worst_staged, 1e-6);
    EXPECT_LE(differ, words / 1000);
}

}  // namespace
}  // namespace s2d
