#include "engine/session/canvas_picture.h"

#include "engine/session/line_drawing.h"
#include "engine/session/session.h"

namespace s2d::session {

features::LineImage reference_shadow(const database::Database& db, const SessionState& state) {
    geometry::Mesh reference;
    for (const database::Part& p : db.models[state.reference_model].parts) geometry::append(reference, p.mesh);
    return canvas_line_drawing(reference, canvas_of(state));
}

features::LineImage design_lines(const SessionState& state) {
    geometry::Mesh placed;
    for (const assembly::PlacedPart& p : state.design.parts) geometry::append(placed, p.mesh);
    return canvas_line_drawing(placed, canvas_of(state));
}

void paint_canvas_layers(uint8_t* pixels, int channels, const features::LineImage& shadow,
                         const features::LineImage& design) {
    for (int y = 0; y < kCanvasSize; ++y)
        for (int x = 0; x < kCanvasSize; ++x) {
            uint8_t* p = pixels + (size_t(y) * size_t(kCanvasSize) + size_t(x)) * size_t(channels);
            p[0] = p[1] = p[2] = shadow.at(x, y) ? kShadowGrey : kPaperGrey;
            if (channels == 4) p[3] = 255;
            if (design.at(x, y)) p[0] = kDesignLineColour[0], p[1] = kDesignLineColour[1], p[2] = kDesignLineColour[2];
        }
}

void paint_stroke_segment(uint8_t* pixels, int channels, glm::vec2 a, glm::vec2 b) {
    features::stamp_segment(pixels, kCanvasSize, kCanvasSize, channels, a, b, kStrokeInkRadius, kStrokeInk);
}

void paint_stroke(uint8_t* pixels, int channels, const features::Stroke& stroke) {
    if (stroke.points.size() == 1) paint_stroke_segment(pixels, channels, stroke.points[0], stroke.points[0]);
    for (size_t i = 1; i < stroke.points.size(); ++i)
        paint_stroke_segment(pixels, channels, stroke.points[i - 1], stroke.points[i]);
}

}  // namespace s2d::session
