#include "engine/evaluation/sketch_gallery.h"

#include <algorithm>
#include <cstdio>

#include "engine/assembly/canvas.h"
#include "engine/image/text.h"
#include "engine/features/strokes.h"
#include "engine/session/line_drawing.h"
#include "engine/session/session_state.h"

namespace s2d::evaluation {

image::Image8 sketch_gallery(const database::Database& db, const HumanSketchParams& params,
                             const std::vector<float>& levels, float azimuth, float elevation, uint64_t seed) {
    const assembly::CanvasView canvas = assembly::canvas_view(azimuth, elevation, session::kCanvasSize);
    std::vector<features::LineImage> tiles;
    for (database::ObjectClass c : database::kAllClasses) {
        const database::Model* model = nullptr;
        for (const database::Model& m : db.models)
            if (m.object_class == c && m.parts.size() >= 2) {
                model = &m;
                break;
            }
        if (!model) continue;
        // The largest part (bounding-box diagonal): it shows the most of the sketch model. (The
        // part with the most faces was a bird's small head, its beak adding faces.)
        auto size = [](const database::Part& p) { return glm::length(geometry::bounds(p.mesh).extent()); };
        const database::Part* part = &model->parts[0];
        for (const database::Part& p : model->parts)
            if (size(p) > size(*part)) part = &p;
        tiles.push_back(session::canvas_line_drawing(part->mesh, canvas));
        for (float level : levels) {
            HumanSketchParams at = params;
            at.level = level;
            tiles.push_back(features::rasterize(human_sketch(part->mesh, canvas, at, seed)));
        }
    }
    std::vector<std::span<const uint8_t>> masks;
    for (const features::LineImage& t : tiles) masks.push_back(t.pixels);
    constexpr int kTile = 200, kHeader = 28;
    const image::Image8 sheet = image::contact_sheet(masks, canvas.size, kTile, int(levels.size()) + 1);
    // A header naming the columns above the sheet.
    image::Image8 out(sheet.width, sheet.height + kHeader, 3, 255);
    for (int y = 0; y < sheet.height; ++y)
        for (int x = 0; x < sheet.width; ++x) std::fill_n(out.at(x, y + kHeader), 3, *sheet.at(x, y));
    const uint8_t ink[3] = {40, 40, 40};
    image::draw_text(out, 8, 8, "drawing", 2, ink);
    for (size_t i = 0; i < levels.size(); ++i) {
        char label[32];
        std::snprintf(label, sizeof label, "noise %.1f", double(levels[i]));
        image::draw_text(out, int(i + 1) * kTile + 8, 8, label, 2, ink);
    }
    return out;
}

}  // namespace s2d::evaluation
