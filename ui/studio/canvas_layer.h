#pragma once
// The canvas's texture: redrawn from the session when its state changes (engine/session's
// canvas layers), and inked segment by segment while a stroke is drawn, so a stroke costs its
// own pixels. The reference model's shadow is drawn again only when the reference or the view
// changes.
#include <cstdint>
#include <memory>
#include <tuple>

#include "engine/database/store.h"
#include "engine/features/line_image.h"
#include "engine/session/session_state.h"
#include "ui/studio/texture.h"

namespace s2d::studio {

class CanvasLayer {
public:
    explicit CanvasLayer(TextureSet& textures);

    void redraw(const database::Database& db, const session::SessionState& state);
    void ink_segment(glm::vec2 a, glm::vec2 b);
    Texture& texture() { return *texture_; }

private:
    std::unique_ptr<Texture> texture_;
    features::LineImage shadow_;
    std::tuple<uint32_t, float, float> shadow_key_{UINT32_MAX, 0.0f, 0.0f};  // reference model, azimuth, elevation
};

}  // namespace s2d::studio
