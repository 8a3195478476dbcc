#pragma once
// Pixels and lines on RGB pictures (plots): what every plot s2d writes draws with.
#include <cstdint>

#include "engine/image/png.h"

namespace s2d::image {

// One pixel; outside the picture, nothing.
void put_pixel(Image8& image, int x, int y, const uint8_t rgb[3]);
// A line two pixels thick from (x0, y0) to (x1, y1).
void draw_line(Image8& image, int x0, int y0, int x1, int y1, const uint8_t rgb[3]);
// A filled square of side 2 * radius + 1 around (x, y): a plot's marker.
void draw_marker(Image8& image, int x, int y, int radius, const uint8_t rgb[3]);

}  // namespace s2d::image
