#pragma once
// Line drawings on the sketching canvas: a mesh's silhouettes and suggestive contours drawn
// with the canvas's fixed framing (assembly/canvas.h), so they line up with the strokes; and
// strokes traced from such a drawing, the way a person draws over a part (the simulated user
// of the demo scripts and the evaluation).
#include <cstdint>

#include "engine/assembly/canvas.h"
#include "engine/features/line_image.h"
#include "engine/features/strokes.h"
#include "engine/geometry/mesh.h"

namespace s2d::session {

// The mesh's contours as the canvas shows them (canvas.size square, 255 on a line).
features::LineImage canvas_line_drawing(const geometry::Mesh& mesh, const assembly::CanvasView& canvas);

struct TraceParams {
    float sample_px = 4.0f;      // spacing of stroke points
    float wobble_px = 1.2f;      // hand tremor, a smooth random offset
    size_t min_chain_px = 10;    // shorter line pieces are not drawn
    float drop_fraction = 0.1f;  // share of the shorter pieces a person leaves out
    uint64_t seed = 1;
};

// Strokes that follow the drawing's lines: the thinned lines are walked as pixel chains, each
// chain one stroke, sampled, with a little wobble; canvas-sized.
features::Sketch trace_strokes(const features::LineImage& drawing, const TraceParams& params = {});

}  // namespace s2d::session
