#include "engine/evaluation/simulated_sketch.h"

#include <cmath>
#include <random>
#include <vector>

namespace s2d::evaluation {

features::LineImage simulate_sketch(const features::LineImage& drawing, const SketchModel& model, uint64_t seed) {
    const int w = drawing.width, h = drawing.height;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    // Outline: line pixels with background within 4 pixels on the image's outer side are kept
    // as "outline"; the rest count as interior lines. A pixel is outline when a straight run to
    // the image border in one of the 4 directions meets no other line pixel.
    auto is_outline = [&](int x, int y) {
        const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
        for (int d = 0; d < 4; ++d) {
            bool clear = true;
            for (int k = 3;; ++k) {
                int xx = x + dx[d] * k, yy = y + dy[d] * k;
                if (xx < 0 || yy < 0 || xx >= w || yy >= h) break;
                if (drawing.at(xx, yy)) {
                    clear = false;
                    break;
                }
            }
            if (clear) return true;
        }
        return false;
    };
    // Smooth random field: a few random sinusoids.
    float fx[3], fy[3], px[3], py[3];
    for (int i = 0; i < 3; ++i) {
        fx[i] = 0.01f + 0.03f * u(rng);
        fy[i] = 0.01f + 0.03f * u(rng);
        px[i] = 6.28f * u(rng);
        py[i] = 6.28f * u(rng);
    }
    float scale = 1.0f + model.scale_error * (2.0f * u(rng) - 1.0f);
    float ox = model.offset_error * float(w) * (2.0f * u(rng) - 1.0f), oy = model.offset_error * float(h) * (2.0f * u(rng) - 1.0f);
    int pen = 1 + int(u(rng) * 2.99f);
    features::LineImage out(w, h);
    int gap_left = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (!drawing.at(x, y)) continue;
            if (gap_left > 0) {
                --gap_left;
                continue;
            }
            if (u(rng) < model.gap_probability / float(model.gap_length_px)) {
                gap_left = model.gap_length_px;
                continue;
            }
            if (u(rng) < model.drop_interior && !is_outline(x, y)) continue;
            float dxw = 0.0f, dyw = 0.0f;
            for (int i = 0; i < 3; ++i) {
                dxw += std::sin(fy[i] * float(y) + px[i]);
                dyw += std::sin(fx[i] * float(x) + py[i]);
            }
            float cx = float(w) * 0.5f, cy = float(h) * 0.5f;
            float sx = cx + (float(x) - cx) * scale + ox + model.wobble_px * dxw / 3.0f;
            float sy = cy + (float(y) - cy) * scale + oy + model.wobble_px * dyw / 3.0f;
            for (int a = 0; a < pen; ++a)
                for (int b = 0; b < pen; ++b) {
                    int xx = int(sx) + a, yy = int(sy) + b;
                    if (xx >= 0 && yy >= 0 && xx < w && yy < h) out.at(xx, yy) = 255;
                }
        }
    return out;
}

}  // namespace s2d::evaluation
