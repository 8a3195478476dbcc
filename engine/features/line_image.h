#pragma once
// A binary line image: 255 on a line, 0 elsewhere, rows top to bottom. Both contour views and
// rasterised sketches are line images; everything in engine/features works on them.
#include <cstdint>
#include <span>
#include <vector>

namespace s2d::features {

struct LineImage {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> pixels;  // height by width

    LineImage() = default;
    LineImage(int w, int h) : width(w), height(h), pixels(size_t(w) * size_t(h), 0) {}
    LineImage(int w, int h, std::span<const uint8_t> data) : width(w), height(h), pixels(data.begin(), data.end()) {}

    uint8_t& at(int x, int y) { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
    uint8_t at(int x, int y) const { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
    bool empty_of_lines() const;
    size_t line_pixels() const;
};

// Pixel bounding box of the line pixels: [x0, x1) by [y0, y1); empty when there are none.
struct PixelBox {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
};
PixelBox line_bounds(const LineImage& image);

}  // namespace s2d::features
