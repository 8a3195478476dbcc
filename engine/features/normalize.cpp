#include "engine/features/normalize.h"

#include <algorithm>
#include <cmath>

namespace s2d::features {

LineImage resample_region(const LineImage& image, const Region& region, const NormalizeParams& params) {
    const int size = params.size;
    LineImage out(size, size);
    glm::vec2 extent = region.size();
    float longest = std::max(extent.x, extent.y);
    if (!(longest > 0.0f)) return out;
    float span = float(size) * (1.0f - 2.0f * params.margin);
    float scale = span / longest;  // destination pixels per source pixel
    glm::vec2 centre = 0.5f * (region.min + region.max);
    glm::vec2 dst_centre(0.5f * float(size));
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            // The source rectangle under destination pixel (x, y).
            glm::vec2 a = (glm::vec2(float(x), float(y)) - dst_centre) / scale + centre;
            glm::vec2 b = (glm::vec2(float(x + 1), float(y + 1)) - dst_centre) / scale + centre;
            int sx0 = int(std::floor(a.x)), sy0 = int(std::floor(a.y));
            int sx1 = std::max(sx0 + 1, int(std::ceil(b.x))), sy1 = std::max(sy0 + 1, int(std::ceil(b.y)));
            if (scale > 1.0f) {  // enlarging: the source pixel under the centre
                sx0 = int(std::floor(0.5f * (a.x + b.x)));
                sy0 = int(std::floor(0.5f * (a.y + b.y)));
                sx1 = sx0 + 1;
                sy1 = sy0 + 1;
            }
            // Only what lies inside the region: the centre window must not show its surroundings.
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

LineImage normalize_image(const LineImage& image, const NormalizeParams& params) {
    PixelBox box = line_bounds(image);
    if (box.empty()) return LineImage(params.size, params.size);
    Region r{{float(box.x0), float(box.y0)}, {float(box.x1), float(box.y1)}};
    return resample_region(image, r, params);
}

LineImage normalize_sketch(const Sketch& sketch, const NormalizeParams& params) {
    check_not_empty(sketch, "sketch");
    glm::vec2 lo(INFINITY), hi(-INFINITY);
    for (const Stroke& s : sketch.strokes)
        for (glm::vec2 p : s.points) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    glm::vec2 extent = hi - lo;
    float longest = std::max(extent.x, extent.y);
    float span = float(params.size) * (1.0f - 2.0f * params.margin) - params.stroke_width_px;
    // A single dot or a perfectly straight axis-aligned tap has no extent: draw it centred.
    float scale = longest > 0.0f ? span / longest : 1.0f;
    glm::vec2 offset = glm::vec2(0.5f * float(params.size)) - 0.5f * (lo + hi) * scale;
    RasterParams raster;
    raster.line_width_px = params.stroke_width_px;
    return rasterize_mapped(sketch, params.size, params.size, scale, offset, raster);
}

Region centre_window(const LineImage& normalized, const NormalizeParams& params) {
    PixelBox box = line_bounds(normalized);
    if (box.empty()) return {};
    glm::vec2 lo(float(box.x0), float(box.y0)), hi(float(box.x1), float(box.y1));
    glm::vec2 centre = 0.5f * (lo + hi);
    glm::vec2 half = 0.5f * (hi - lo) * std::sqrt(params.window_area);
    return {centre - half, centre + half};
}

LineImage centre_window_image(const LineImage& normalized, const NormalizeParams& params) {
    Region window = centre_window(normalized, params);
    if (!(window.size().x > 0.0f)) return LineImage(params.size, params.size);
    return resample_region(normalized, window, params);
}

}  // namespace s2d::features
