#pragma once
// The sketching canvas as the studio shows it and step pictures draw it, in layers: the
// reference model's line drawing as a light shadow (as in ShadowDraw), the design placed so far
// a little darker (the next part is drawn against it), and the strokes in ink on top.
#include <cstdint>

#include "engine/database/store.h"
#include "engine/features/line_image.h"
#include "engine/session/session_state.h"

namespace s2d::session {

inline constexpr uint8_t kPaperGrey = 255;
inline constexpr uint8_t kShadowGrey = 205;
inline constexpr uint8_t kDesignLineColour[3] = {120, 130, 150};
inline constexpr uint8_t kStrokeInk[3] = {20, 60, 200};
inline constexpr float kStrokeInkRadius = 1.4f;  // pixels, on the kCanvasSize canvas

// The reference model's contours from the session's view (kCanvasSize square).
features::LineImage reference_shadow(const database::Database& db, const SessionState& state);
// The placed parts' contours from the session's view.
features::LineImage design_lines(const SessionState& state);

// Paints paper, shadow and design lines into a kCanvasSize square picture of `channels`
// bytes a pixel (3 or 4; a fourth channel is set opaque).
void paint_canvas_layers(uint8_t* pixels, int channels, const features::LineImage& shadow,
                         const features::LineImage& design);
// Inks one stroke, or one new segment of a stroke being drawn, over such a picture.
void paint_stroke(uint8_t* pixels, int channels, const features::Stroke& stroke);
void paint_stroke_segment(uint8_t* pixels, int channels, glm::vec2 a, glm::vec2 b);

}  // namespace s2d::session
