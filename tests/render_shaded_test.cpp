// The software shaded renderer: what a sphere and a box look like, and label colours.
#include <set>

#include <gtest/gtest.h>

#include "engine/database/labels.h"
#include "engine/geometry/primitives.h"
#include "engine/render/shaded_cpu.h"

namespace s2d {
namespace {

TEST(ShadedRender, ASphereIsAColouredDiscOnWhite) {
    geometry::Mesh sphere = geometry::make_icosphere(1.0f, 3);
    image::Image8 im = render::render_shaded({{&sphere, {1.0f, 0.0f, 0.0f}}}, contours::view_frame({0, 0, 1}), 100);
    ASSERT_EQ(im.channels, 3);
    int inside = 0, outside_white = 0, outside = 0;
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 100; ++x) {
            float r = std::hypot(float(x) + 0.5f - 50.0f, float(y) + 0.5f - 50.0f);
            const uint8_t* p = im.at(x, y);
            // The sphere's radius is half the framed diagonal of its bounding box over 1.05.
            if (r < 25.0f) {
                inside += p[0] > 80 && p[1] == 0 && p[2] == 0;
            } else if (r > 32.0f) {
                ++outside;
                outside_white += p[0] == 255 && p[1] == 255 && p[2] == 255;
            }
        }
    EXPECT_GT(inside, int(3.14f * 25 * 25 * 0.95f));
    EXPECT_EQ(outside_white, outside);
}

TEST(ShadedRender, LabelsOfOneClassHaveDistinctColours) {
    for (database::ObjectClass c : database::kAllClasses) {
        std::set<std::tuple<float, float, float>> colours;
        for (const std::string& label : database::class_labels(c)) {
            glm::vec3 col = render::label_color(label);
            colours.insert({col.x, col.y, col.z});
        }
        EXPECT_EQ(colours.size(), database::class_labels(c).size()) << database::class_name(c);
    }
}

}  // namespace
}  // namespace s2d
