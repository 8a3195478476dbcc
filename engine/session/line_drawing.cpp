#include "engine/session/line_drawing.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "engine/contours/contour_cpu.h"
#include "engine/contours/contour_mesh.h"
#include "engine/features/skeleton.h"

namespace s2d::session {

features::LineImage canvas_line_drawing(const geometry::Mesh& mesh, const assembly::CanvasView& canvas) {
    if (mesh.faces.empty()) return features::LineImage(canvas.size, canvas.size);
    contours::ContourMesh cm = contours::prepare_contour_mesh(mesh);
    contours::ContourParams params;
    params.image_size = canvas.size;
    // Frame the canvas, not the mesh: the image's half extent is radius * (1 + margin).
    cm.center = glm::vec3(0.0f);
    cm.radius = canvas.half_extent / (1.0f + params.margin);
    contours::LineImages li = contours::render_contours_cpu(cm, {canvas.frame}, params);
    return features::LineImage(li.size, li.size, li.view(0));
}

features::Sketch trace_strokes(const features::LineImage& drawing, const TraceParams& params) {
    features::Sketch sketch;
    sketch.canvas_width = drawing.width;
    sketch.canvas_height = drawing.height;
    features::LineImage thin = features::skeletonize(drawing);
    const int w = thin.width, h = thin.height;
    std::vector<uint8_t> seen(size_t(w) * size_t(h), 0);
    auto on = [&](int x, int y) {
        return x >= 0 && y >= 0 && x < w && y < h && thin.at(x, y) && !seen[size_t(y) * w + x];
    };
    auto degree = [&](int x, int y) {
        int n = 0;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if ((dx || dy) && x + dx >= 0 && y + dy >= 0 && x + dx < w && y + dy < h && thin.at(x + dx, y + dy))
                    ++n;
        return n;
    };
    std::mt19937_64 rng(params.seed);
    std::normal_distribution<float> noise(0.0f, 1.0f);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    // Chain ends first, so open lines are drawn from one end to the other; loops after.
    for (int pass = 0; pass < 2; ++pass)
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                if (!on(x, y) || (pass == 0 && degree(x, y) != 1)) continue;
                std::vector<glm::vec2> chain;
                int cx = x, cy = y;
                while (true) {
                    seen[size_t(cy) * w + cx] = 1;
                    chain.push_back({float(cx) + 0.5f, float(cy) + 0.5f});
                    bool moved = false;
                    // 4-neighbours before diagonals keeps the walk on the line.
                    static const int order[8][2] = {{1, 0}, {0, 1},  {-1, 0},  {0, -1},
                                                    {1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
                    for (const auto& d : order)
                        if (on(cx + d[0], cy + d[1])) {
                            cx += d[0], cy += d[1], moved = true;
                            break;
                        }
                    if (!moved) break;
                }
                if (chain.size() < params.min_chain_px) continue;
                if (chain.size() < 4 * params.min_chain_px && uniform(rng) < params.drop_fraction) continue;
                features::Stroke s;
                // A slowly varying offset: a hand's wobble, not pixel noise.
                glm::vec2 offset(noise(rng), noise(rng));
                float step = std::max(1.0f, params.sample_px);
                for (float t = 0.0f; t < float(chain.size()); t += step) {
                    offset = 0.8f * offset + 0.2f * glm::vec2(noise(rng), noise(rng));
                    s.points.push_back(chain[size_t(t)] + params.wobble_px * offset);
                }
                s.points.push_back(chain.back());
                sketch.strokes.push_back(std::move(s));
            }
    return sketch;
}

}  // namespace s2d::session
