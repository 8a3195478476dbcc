// Checks the screenshots the scripted studio session (tests/fixtures/studio_input.json, run
// by the CTest test studio_session under Xvfb) took of its real window: the canvas has
// strokes, the gallery has thumbnails, the design panel shows geometry, and orbiting changed
// it. The panels' places follow from the 1280x800 window's fixed layout (ui/studio/studio.cpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "engine/image/png.h"

namespace s2d {
namespace {

struct Box {
    int x0, y0, x1, y1;
};
const Box kCanvas{14, 97, 488, 572}, kDesign{514, 97, 988, 572}, kGallery{1012, 97, 1268, 572};

std::filesystem::path shots() {
    const char* dir = std::getenv("S2D_STUDIO_OUT");
    return dir ? dir : "";
}

image::Image8 shot(const std::string& name) {
    std::filesystem::path p = shots() / (name + ".png");
    if (!std::filesystem::exists(p)) ADD_FAILURE() << p << " was not taken";
    return std::filesystem::exists(p) ? image::read_image(p, 3) : image::Image8(1280, 800, 3, 255);
}

template <class Test>
int count(const image::Image8& img, Box b, Test test) {
    int n = 0;
    for (int y = b.y0; y < b.y1 && y < img.height; ++y)
        for (int x = b.x0; x < b.x1 && x < img.width; ++x) n += test(img.at(x, y));
    return n;
}

bool stroke_blue(const uint8_t* p) { return p[0] < 80 && p[1] < 110 && p[2] > 160; }
bool coloured(const uint8_t* p) { return std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 40; }

// A coloured pixel's hue in 10-degree bins: parts are drawn in their label's colour, so a new
// part shows as a hue the design did not have.
int hue_bin(const uint8_t* p) {
    float r = p[0] / 255.0f, g = p[1] / 255.0f, b = p[2] / 255.0f;
    float hi = std::max({r, g, b}), lo = std::min({r, g, b}), c = hi - lo;
    float h = hi == r ? std::fmod((g - b) / c, 6.0f) : hi == g ? (b - r) / c + 2.0f : (r - g) / c + 4.0f;
    return (int(std::floor(60.0f * h + 360.0f)) % 360) / 10;
}

// Coloured pixels of `after` in `b` whose hue takes under 2% of `before`'s coloured pixels.
int new_hue_pixels(const image::Image8& before, const image::Image8& after, Box b) {
    std::array<int, 36> bins{};
    int total = 0;
    for (int y = b.y0; y < b.y1; ++y)
        for (int x = b.x0; x < b.x1; ++x)
            if (coloured(before.at(x, y))) ++bins[size_t(hue_bin(before.at(x, y)))], ++total;
    return count(after, b, [&](const uint8_t* p) { return coloured(p) && bins[size_t(hue_bin(p))] * 50 < total; });
}

TEST(StudioScreenshots, EveryStageShowsWhatItShould) {
    if (shots().empty()) GTEST_SKIP() << "S2D_STUDIO_OUT is not set (run through CTest)";
    image::Image8 start = shot("00-start"), sketched = shot("01-sketched-seat"), placed = shot("02-placed-seat");
    image::Image8 back = shot("03-placed-back"), rotated = shot("04-rotated"), final_shot = shot("05-final");
    EXPECT_EQ(start.width, 1280);
    EXPECT_EQ(start.height, 800);
    EXPECT_EQ(count(start, kCanvas, stroke_blue), 0) << "no strokes before drawing";
    EXPECT_GT(count(start, kCanvas, [](const uint8_t* p) { return p[0] < 230; }), 300)
        << "the reference model's shadow";
    EXPECT_GT(count(sketched, kCanvas, stroke_blue), 200) << "the sketched seat";
    EXPECT_GT(count(sketched, kGallery, coloured), 2000) << "candidate thumbnails";
    EXPECT_EQ(count(sketched, kDesign, coloured), 0) << "nothing placed yet";
    EXPECT_GT(count(placed, kDesign, coloured), 2000) << "the placed seat";
    EXPECT_GT(count(back, kDesign, coloured), count(placed, kDesign, coloured)) << "seat and back";
    int changed = 0;
    for (int y = kDesign.y0; y < kDesign.y1; ++y)
        for (int x = kDesign.x0; x < kDesign.x1; ++x)
            changed += std::abs(int(back.at(x, y)[0]) - int(rotated.at(x, y)[0])) > 30;
    EXPECT_GT(changed, 1000) << "orbiting turned the design";
    // The suggestion adds a part of another label, in a colour the design did not show. (Its
    // pixel count is no test: the view frames the grown design smaller.)
    EXPECT_GT(new_hue_pixels(rotated, final_shot, kDesign), 300) << "the suggestion was added";
    EXPECT_LT(new_hue_pixels(back, rotated, kDesign), 100) << "orbiting adds no colour";
}

}  // namespace
}  // namespace s2d
