#include "engine/image/draw.h"

#include <algorithm>
#include <cstdlib>

namespace s2d::image {

void put_pixel(Image8& im, int x, int y, const uint8_t rgb[3]) {
    if (x >= 0 && y >= 0 && x < im.width && y < im.height) std::copy(rgb, rgb + 3, im.at(x, y));
}

void draw_line(Image8& im, int x0, int y0, int x1, int y1, const uint8_t rgb[3]) {
    const int steps = std::max({std::abs(x1 - x0), std::abs(y1 - y0), 1});
    for (int i = 0; i <= steps; ++i) {
        const int x = x0 + (x1 - x0) * i / steps, y = y0 + (y1 - y0) * i / steps;
        put_pixel(im, x, y, rgb);
        put_pixel(im, x, y + 1, rgb);
    }
}

void draw_marker(Image8& im, int x, int y, int radius, const uint8_t rgb[3]) {
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) put_pixel(im, x + dx, y + dy, rgb);
}

}  // namespace s2d::image
