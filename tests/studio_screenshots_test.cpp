// Checks the screenshots the scripted studio session (tests/fixtures/studio_input.json, run
// by the CTest test studio_session under Xvfb) took of its real window: the canvas has
// strokes, the gallery has thumbnails, the design panel shows geometry, and orbiting changed
// it. The panels' places follow from the 1280x800 window's fixed layout (ui/studio/studio.cpp).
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

TEST(StudioScreenshots, EveryStageShowsWhatItShould) {
    if (shots().empty()) GTEST_SKIP() << "S2D_STUDIO_OUT is not set (run through CTest)";
    image::Image8 start = shot("00-start"), sketched = shot("01-sketched-seat"), placed = shot("02-placed-seat");
    image::Image8 back = shot("03-placed-back"), rotated = shot("04-rotated"), final_shot = shot("05-final");
    EXPECT_EQ(start.width, 1280);
    EXPECT_EQ(start.height, 800);
    EXPECT_EQ(count(start, kCanvas, stroke_blue), 0) << "no strokes before drawing";
    EXPECT_GT(count(start, kCanvas, [](const uint8_t* p) { return p[0] < 230; }), 300) << "the reference model's shadow";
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
    EXPECT_GT(count(final_shot, kDesign, coloured), count(back, kDesign, coloured)) << "the suggestion was added";
}

}  // namespace
}  // namespace s2d
