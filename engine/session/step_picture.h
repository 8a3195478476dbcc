#pragma once
// A picture of a session at one step, as the studio would show it: the canvas (the reference
// model's line drawing as a light shadow, the strokes over it), the design from the same
// view, and the gallery (the candidates for the sketch, or the suggestions after a
// placement), with a caption.
#include <string>

#include "engine/image/png.h"
#include "engine/render/shaded_painter.h"
#include "engine/session/session.h"

namespace s2d::session {

image::Image8 render_step_picture(const Session& session, const std::string& caption,
                                  render::ShadedPainter& painter = render::cpu_painter());

// The canvas alone: shadow and strokes.
image::Image8 render_canvas(const Session& session);

}  // namespace s2d::session
