#pragma once
// A person's quick sketch of a part over the canvas, for the evaluation's simulated user
// (docs/evaluation.md), at the stroke level. What it models, each scaled by one noise level:
//   - the view a person imagines is a few degrees off the canvas's;
//   - proportions are off per axis, less so because people over-sketch the reference model's
//     shadow (the paper's users did), which pulls them back toward the part's own;
//   - the outline first: strokes along the drawing's outer boundary are drawn, most interior
//     lines are left out;
//   - strokes are simplified (short pieces joined into longer strokes, corners cut), run a
//     little past their ends, and wobble.
// A part whose drawing shows any line gets at least one stroke. Level 0 is an exact trace of
// the part's drawing (session::trace_strokes), the harness's old sketch; level 1 is the
// default rough sketch; above 1 it gets rougher still.
#include <cstdint>

#include "engine/assembly/canvas.h"
#include "engine/features/strokes.h"
#include "engine/geometry/mesh.h"

namespace s2d::evaluation {

struct HumanSketchParams {
    float level = 1.0f;  // the noise knob: 0 a trace, 1 a quick sketch
    // Each at level 1 (they scale linearly with the level):
    float view_error_deg = 4.0f;     // standard deviation of the azimuth and elevation errors
    float proportion_error = 0.12f;  // standard deviation of each axis's relative scale error
    float shadow_pull = 0.5f;        // share of the proportion error the shadow takes back (not scaled)
    float interior_dropped = 0.7f;   // share of interior strokes left out
    float simplify_px = 3.0f;        // a stroke's greatest distance from its drawing line
    float join_px = 8.0f;            // stroke ends this close are drawn as one stroke
    float overshoot_px = 5.0f;       // how far a stroke runs past its ends, at most
    float wobble_px = 1.5f;          // hand tremor added to the trace's own
};

features::Sketch human_sketch(const geometry::Mesh& part, const assembly::CanvasView& canvas,
                              const HumanSketchParams& params, uint64_t seed);

// The outline of a line drawing: its line pixels next to the background that reaches the
// image border (the rest are interior lines). Exposed for tests.
features::LineImage outline_of(const features::LineImage& drawing);

}  // namespace s2d::evaluation
