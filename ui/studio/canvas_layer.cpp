#include "ui/studio/canvas_layer.h"

#include "engine/session/canvas_picture.h"

namespace s2d::studio {

CanvasLayer::CanvasLayer(TextureSet& textures)
    : texture_(std::make_unique<Texture>(textures, session::kCanvasSize, session::kCanvasSize)) {}

void CanvasLayer::redraw(const database::Database& db, const session::SessionState& state) {
    const auto key = std::make_tuple(state.reference_model, state.azimuth, state.elevation);
    if (shadow_key_ != key) shadow_ = session::reference_shadow(db, state), shadow_key_ = key;
    uint8_t* pixels = texture_->pixels();
    session::paint_canvas_layers(pixels, 4, shadow_, session::design_lines(state));
    for (const features::Stroke& stroke : state.sketch.strokes) session::paint_stroke(pixels, 4, stroke);
    texture_->mark_dirty();
}

void CanvasLayer::ink_segment(glm::vec2 a, glm::vec2 b) {
    session::paint_stroke_segment(texture_->pixels(), 4, a, b);
    texture_->mark_dirty();
}

}  // namespace s2d::studio
