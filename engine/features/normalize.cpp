#include "engine/features/normalize.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace s2d::features {

namespace {

// The source pixels [first, last) under each destination column (or row) along one axis.
// Both axes use the same mapping, so this is computed per axis instead of per pixel.
struct SourceSpans {
    std::vector<int> first, last;
};

SourceSpans source_spans(int size, float scale, float centre, float dst_centre, float region_min, float region_max,
                         int extent) {
    SourceSpans s{std::vector<int>(size_t(size)), std::vector<int>(size_t(size))};
    const int lo = std::max(0, int(std::floor(region_min))), hi = std::min(extent, int(std::ceil(region_max)));
    for (int i = 0; i < size; ++i) {
        // The source interval under destination pixel i.
        float a = (float(i) - dst_centre) / scale + centre;
        float b = (float(i + 1) - dst_centre) / scale + centre;
        int s0 = int(std::floor(a));
        int s1 = std::max(s0 + 1, int(std::ceil(b)));
        if (scale > 1.0f) {  // enlarging: the source pixel under the centre
            s0 = int(std::floor(0.5f * (a + b)));
            s1 = s0 + 1;
        }
        // Only what lies inside the region: the centre window must not show its surroundings.
        s.first[size_t(i)] = std::max(s0, lo);
        s.last[size_t(i)] = std::min(s1, hi);
    }
    return s;
}

}  // namespace

LineImage resample_region(const LineImage& image, const Region& region, const NormalizeParams& params) {
    const int size = params.size;
    LineImage out(size, size);
    glm::vec2 extent = region.size();
    float longest = std::max(extent.x, extent.y);
    if (!(longest > 0.0f)) return out;
    float span = float(size) * (1.0f - 2.0f * params.margin);
    float scale = span / longest;  // destination pixels per source pixel
    glm::vec2 centre = 0.5f * (region.min + region.max);
    const float dst_centre = 0.5f * float(size);
    // Max-pooling is separable: a destination pixel is a line when some source row under it
    // has a line pixel in the columns under it. So each source row is pooled into destination
    // columns once (through its running count of line pixels), then the pooled rows under
    // each destination row are combined: work in proportion to the pixels, not pixels times
    // the pooling window.
    const SourceSpans columns =
        source_spans(size, scale, centre.x, dst_centre, region.min.x, region.max.x, image.width);
    const SourceSpans rows = source_spans(size, scale, centre.y, dst_centre, region.min.y, region.max.y, image.height);
    int row_lo = image.height, row_hi = 0;
    for (int y = 0; y < size; ++y)
        if (rows.first[size_t(y)] < rows.last[size_t(y)]) {
            row_lo = std::min(row_lo, rows.first[size_t(y)]);
            row_hi = std::max(row_hi, rows.last[size_t(y)]);
        }
    if (row_lo >= row_hi) return out;
    std::vector<uint8_t> pooled(size_t(row_hi - row_lo) * size_t(size), 0);
    std::vector<int> count(size_t(image.width) + 1);
    for (int sy = row_lo; sy < row_hi; ++sy) {
        const uint8_t* src = image.pixels.data() + size_t(sy) * size_t(image.width);
        count[0] = 0;
        for (int sx = 0; sx < image.width; ++sx) count[size_t(sx) + 1] = count[size_t(sx)] + (src[sx] != 0);
        if (count[size_t(image.width)] == 0) continue;
        uint8_t* dst = pooled.data() + size_t(sy - row_lo) * size_t(size);
        for (int x = 0; x < size; ++x) {
            const int a = columns.first[size_t(x)], b = columns.last[size_t(x)];
            dst[x] = a < b && count[size_t(b)] > count[size_t(a)];
        }
    }
    for (int y = 0; y < size; ++y) {
        uint8_t* dst = &out.at(0, y);
        for (int sy = rows.first[size_t(y)]; sy < rows.last[size_t(y)]; ++sy) {
            const uint8_t* src = pooled.data() + size_t(sy - row_lo) * size_t(size);
            for (int x = 0; x < size; ++x) dst[x] |= src[x];
        }
        for (int x = 0; x < size; ++x) dst[x] = dst[x] ? 255 : 0;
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
