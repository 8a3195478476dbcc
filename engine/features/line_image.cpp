#include "engine/features/line_image.h"

#include <algorithm>

namespace s2d::features {

bool LineImage::empty_of_lines() const {
    return std::none_of(pixels.begin(), pixels.end(), [](uint8_t p) { return p != 0; });
}

size_t LineImage::line_pixels() const {
    return size_t(std::count_if(pixels.begin(), pixels.end(), [](uint8_t p) { return p != 0; }));
}

PixelBox line_bounds(const LineImage& image) {
    PixelBox box{image.width, image.height, 0, 0};
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (image.at(x, y)) {
                box.x0 = std::min(box.x0, x);
                box.y0 = std::min(box.y0, y);
                box.x1 = std::max(box.x1, x + 1);
                box.y1 = std::max(box.y1, y + 1);
            }
    if (box.x1 <= box.x0) return {};
    return box;
}

}  // namespace s2d::features
